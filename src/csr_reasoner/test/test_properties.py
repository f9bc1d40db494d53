"""Property tests of the CSR core, no master (python3-hypothesis): random interleavings of updates,
reports and time steps, good and malformed, against a small ground truth of the tabletop; after every
step the reasoner's invariants must hold and no exception may escape.

The invariants (issue #10): no component in two compartments; no spare reserved twice, or by a task
that is gone; every task names live objects; every compartment that is empty, failed or due for
replacement has a task serving it; the agenda in the paper's order; every component accounted for.
"""
import math
import os
import unittest

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from workcell_description import config

from csr_reasoner import agenda as ag
from csr_reasoner import messages as m
from csr_reasoner.objects import FAILED, HELD, OPERATING, TABLE
from csr_reasoner.reasoner import Params, Reasoner

CONFIG = config.package_config_dir()
TYPES = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
WORKCELL = config.load_workcell(os.path.join(CONFIG, 'workcell.yaml'), TYPES)
TYPE_NAMES = sorted(TYPES)
OUTCOMES = (m.DONE, m.DONE, m.DONE, m.FAILED_GRASP, m.COLLISION, m.UNREACHABLE_OBJECT, m.UNREACHABLE_LOCATION,
            m.REJECTED)
EXAMPLES = int(os.environ.get('CSR_PROPERTY_EXAMPLES', '2500'))


def staging_spot(k):
    a = WORKCELL.areas['staging']
    cols = 4
    return (a.x - a.size_x / 2 + (k % cols + 0.5) * a.size_x / cols,
            a.y - a.size_y / 2 + ((k // cols) % 2 + 0.5) * a.size_y / 2)


class Truth(object):
    """What is on the table (the test's TLRPS): id -> [type, x, y]."""

    def __init__(self):
        self.objects = {}
        self.counters = dict((t, 0) for t in TYPE_NAMES)

    def new_id(self, type_name):
        self.counters[type_name] += 1
        return '%s-%d' % (type_name, self.counters[type_name])

    def in_compartment(self, cid):
        c = WORKCELL.compartment(cid)
        for oid, (_, x, y) in self.objects.items():
            if math.hypot(x - c.x, y - c.y) < 1e-6:
                return oid
        return None


class Run(object):
    def __init__(self, policy):
        self.errors = []
        self.csr = Reasoner(TYPES, WORKCELL, Params(policy=policy), logerr=self.errors.append)
        self.truth = Truth()
        self.t = 0.0
        self.in_flight = None
        self.first = None    # the command TLRPS is executing when in_flight is a reissue of it
        # the initial scene: every other compartment filled with an accepted type, three spares
        changes = [m.Change(m.ADD, 'workcell', 'workcell', WORKCELL.x, WORKCELL.y, 0.0)]
        for i, c in enumerate(WORKCELL.compartments):
            if i % 3 != 2:
                oid = self.truth.new_id(c.accepts[0])
                self.truth.objects[oid] = [c.accepts[0], c.x, c.y]
                changes.append(m.Change(m.ADD, oid, c.accepts[0], c.x, c.y, 0.0))
        for k, t in enumerate(TYPE_NAMES):
            self.spare(t, k)
            changes.append(m.Change(m.ADD, *self.last_spare))
        self.update(changes, full=True)

    def spare(self, type_name, k):
        oid = self.truth.new_id(type_name)
        x, y = staging_spot(k)
        self.truth.objects[oid] = [type_name, x, y]
        self.last_spare = (oid, type_name, x, y, 0.0)

    def update(self, changes, full=False):
        self.csr.process_update(m.Update(self.t, changes, full=full))
        self.cycle()

    def cycle(self):
        cmd = self.csr.cycle(self.t)
        if cmd is not None:
            assert self.csr.in_control, 'a command while a user controls TLRPS: %r' % cmd
            # one at a time; the same one again is a reissue after TLRPS was silent (command_timeout)
            assert self.in_flight is None or (cmd.verb, cmd.object) == (self.in_flight.verb, self.in_flight.object), (
                'a second command while %r is in flight' % self.in_flight)
            if self.in_flight is None:
                self.first = cmd
            self.in_flight = cmd

    def full(self):
        changes = [m.Change(m.ADD, 'workcell', 'workcell', WORKCELL.x, WORKCELL.y, 0.0)]
        changes += [m.Change(m.ADD, oid, t, x, y, 0.0) for oid, (t, x, y) in sorted(self.truth.objects.items())]
        self.update(changes, full=True)

    def pick(self, k):
        ids = sorted(self.truth.objects)
        return ids[k % len(ids)] if ids else None

    # ---- steps
    def step(self, s):
        kind = s[0]
        if kind == 'time':
            self.t += s[1]
            self.cycle()
        elif kind == 'spare':
            self.spare(TYPE_NAMES[s[1] % len(TYPE_NAMES)], s[2])
            self.update([m.Change(m.ADD, *self.last_spare)])
        elif kind == 'remove':
            oid = self.pick(s[1])
            if oid is not None and (self.in_flight is None or self.in_flight.object != oid):
                del self.truth.objects[oid]
                self.update([m.Change(m.DELETE, oid)])
        elif kind == 'move':
            oid = self.pick(s[1])
            if oid is not None and (self.in_flight is None or self.in_flight.object != oid):
                x, y = staging_spot(s[2] + 3)
                self.truth.objects[oid][1:] = [x, y]
                self.update([m.Change(m.MOVE, oid, '', x, y, 0.0)])
        elif kind == 'fail':
            c = WORKCELL.compartments[s[1] % len(WORKCELL.compartments)]
            oid = self.truth.in_compartment(c.id)
            if oid is not None and (self.in_flight is None or self.in_flight.object != oid):
                self.update([m.Change(m.FAIL, c.id)])
        elif kind == 'report':
            self.report(OUTCOMES[s[1] % len(OUTCOMES)], s[2])
        elif kind == 'full':
            self.full()
        elif kind == 'hold':
            self.report(m.COLLISION, s[1], held=True)
        elif kind == 'transient':
            self.report(m.REJECTED, 0, rejection=m.TRANSIENT_REJECTIONS[s[1] % len(m.TRANSIENT_REJECTIONS)])
        elif kind == 'control':
            self.csr.set_control(s[1])
            self.cycle()
            if s[1] == 'csr':
                self.full()   # TLRPS sends a full update when control changes hands
        elif kind == 'bad':
            self.bad(s[1])

    def report(self, outcome, k, held=False, rejection=m.REJECTED_WRONG):
        cmd = self.in_flight
        if cmd is None:
            return
        self.t += 5.0
        if outcome == m.REJECTED and rejection == m.REJECTED_BUSY and cmd is not self.first:
            # TLRPS is still at the first command; it refuses the reissue and goes on with the first
            self.in_flight = self.first
            self.csr.process_report(m.Report(cmd.id, outcome, cmd.object, stamp=self.t, rejection=rejection))
            self.cycle()
            return
        self.in_flight = None
        blocker = ''
        if outcome == m.COLLISION:
            blocker = self.pick(k) or ''
        x, y = cmd.x, cmd.y
        if outcome == m.DONE and cmd.object in self.truth.objects:
            if cmd.verb == m.PUT_IN:
                c = WORKCELL.compartment(cmd.compartment)
                x, y = c.x, c.y
            self.truth.objects[cmd.object][1:] = [x, y]
        held_id = cmd.object if held and cmd.object in self.truth.objects else ''
        self.csr.process_report(m.Report(cmd.id, outcome, cmd.object, object_in_path=blocker, x=x, y=y,
                                         stamp=self.t, rejection=rejection, held=held_id))
        self.cycle()
        if outcome == m.DONE and cmd.object in self.truth.objects:
            self.update([m.Change(m.MOVE, cmd.object, '', x, y, 0.0)])

    def bad(self, k):
        k %= 7
        if k == 0:
            self.update([m.Change(9, 'box-1')])
        elif k == 1:
            self.update([m.Change(m.MOVE, self.pick(0) or 'box-1', '', float('nan'), 0.0, 0.0)])
        elif k == 2:
            self.update([m.Change(m.ADD, 'Not An Id', 'box', 0.1, 0.2, 0.0)])
        elif k == 3:
            self.update([m.Change(m.MOVE, 'box-999', '', 0.1, 0.2, 0.0)])
        elif k == 4:
            self.csr.process_report(m.Report(99999, m.DONE, 'box-1', stamp=self.t))
            self.cycle()
        elif k == 5:
            oid = self.pick(1)
            if oid is not None:
                t, x, y = self.truth.objects[oid]
                self.update([m.Change(m.ADD, oid, t, x, y, 0.0)])
        else:
            self.update([m.Change(m.FAIL, 'compartment-9-9')])


def check_invariants(run):
    csr = run.csr
    live = dict((t.id, t) for t in csr.agenda)
    # no component in two compartments, and each installed component knows where it is
    installed = [c.component for c in csr.compartments.values() if c.component]
    assert len(installed) == len(set(installed)), 'a component in two compartments: %r' % installed
    for cpt in csr.compartments.values():
        if cpt.component:
            comp = csr.components[cpt.component]
            assert comp.present, '%s holds %s, which is gone' % (cpt.id, comp.id)
            assert comp.location == cpt.id or comp.status == HELD, '%s holds %s at %s' % (
                cpt.id, comp.id, comp.location)
    # no spare reserved twice, or by a task that is gone
    reserved = [c.reserved for c in csr.compartments.values() if c.reserved]
    allocated = [t.new_component for t in live.values() if t.new_component]
    assert len(reserved) == len(set(reserved)), 'a spare reserved by two compartments: %r' % reserved
    assert len(allocated) == len(set(allocated)), 'a spare allocated to two tasks: %r' % allocated
    assert not set(reserved) & set(allocated), 'a spare reserved and allocated: %r' % (set(reserved) & set(allocated))
    for comp in csr.components.values():
        if comp.task:
            assert comp.task in live, '%s is held by task %d, which is gone' % (comp.id, comp.task)
        if comp.reserved_for:
            assert csr.compartments[comp.reserved_for].reserved == comp.id, '%s reserved for %s, which does not know' % (
                comp.id, comp.reserved_for)
    for cpt in csr.compartments.values():
        if cpt.reserved:
            spare = csr.components.get(cpt.reserved)
            assert spare is not None and spare.reserved_for == cpt.id, '%s reserves %s, which does not know' % (
                cpt.id, cpt.reserved)
        if cpt.task:
            assert cpt.task in live, '%s is served by task %d, which is gone' % (cpt.id, cpt.task)
    # every task names live objects
    for t in live.values():
        for cid in (t.component, t.new_component):
            if cid:
                assert cid in csr.components and csr.components[cid].present, '%r names %s, which is gone' % (t, cid)
        if t.compartment:
            assert t.compartment in csr.compartments, '%r names an unknown compartment' % t
    # every compartment that is empty, failed or due has a task serving it
    for cpt in csr.compartments.values():
        served = bool(cpt.task) or bool(csr._primitives(cpt.id))
        comp = csr.components.get(cpt.component)
        if comp is not None:
            served = served or bool(csr._primitives(comp.id))
            if comp.status == HELD:
                continue
        if comp is None:
            assert served, '%s is empty and nothing serves it' % cpt.id
        elif comp.status == FAILED:
            assert served, '%s holds failed %s and nothing repairs it' % (cpt.id, comp.id)
        elif comp.status == OPERATING and csr.policy.routine_due(csr.now, csr.types[comp.type]) is not None:
            assert served, '%s operates %s with no routine-replace' % (cpt.id, comp.id)
    # the agenda in the paper's order
    keys = [csr.policy.agenda_key(t) for t in csr.agenda]
    assert keys == sorted(keys), 'the agenda is out of order'
    # nothing lost: every component heard of is accounted for, in one place
    for cid, status, location in csr.accounted():
        assert location == TABLE or location in csr.compartments, '%s is nowhere (%s)' % (cid, location)
    # one command at a time
    assert (csr.active is None) == (run.in_flight is None) or csr.active is not None


STEP = st.one_of(
    st.tuples(st.just('time'), st.sampled_from([0.5, 5.0, 60.0, 400.0, 2000.0])),
    st.tuples(st.just('spare'), st.integers(0, 5), st.integers(0, 7)),
    st.tuples(st.just('remove'), st.integers(0, 50)),
    st.tuples(st.just('move'), st.integers(0, 50), st.integers(0, 7)),
    st.tuples(st.just('fail'), st.integers(0, 8)),
    st.tuples(st.just('report'), st.integers(0, len(OUTCOMES) - 1), st.integers(0, 50)),
    st.tuples(st.just('report'), st.just(0), st.just(0)),
    st.tuples(st.just('full')),
    st.tuples(st.just('bad'), st.integers(0, 6)),
    st.tuples(st.just('hold'), st.integers(0, 50)),
    st.tuples(st.just('transient'), st.integers(0, 2)),
    st.tuples(st.just('control'), st.sampled_from(['user', 'csr'])),
)


class TestInvariants(unittest.TestCase):

    def run_steps(self, policy, steps):
        run = Run(policy)
        check_invariants(run)
        for s in steps:
            run.step(s)
            check_invariants(run)
        # and it still works: done reports drive it to a quiet state without breaking anything
        run.csr.set_control('csr')
        run.full()
        for _ in range(40):
            if run.in_flight is not None:
                run.report(m.DONE, 0)
            else:
                run.t += 500.0
                run.cycle()
            check_invariants(run)

    def test_busy_reissue_then_delete(self):
        # found by hypothesis (session 5): a command silent for 400 s is reissued, TLRPS refuses the
        # reissue as busy (it is still at the first), and a component is then deleted
        self.run_steps('csr', [('time', 400.0), ('fail', 0), ('transient', 0), ('remove', 1)])

    def test_delete_of_the_object_in_flight(self):
        # someone takes the object of the command in flight out of the domain: CSR waits for TLRPS's
        # report and then drops the task, keeping every other invariant meanwhile
        run = Run('csr')
        run.step(('time', 5.0))
        cmd = run.in_flight
        self.assertIsNotNone(cmd)
        del run.truth.objects[cmd.object]
        run.update([m.Change(m.DELETE, cmd.object)])
        run.report(m.FAILED_GRASP, 0)
        check_invariants(run)
        self.assertFalse([t for t in run.csr.agenda if cmd.object in (t.component, t.new_component)])

    @settings(max_examples=EXAMPLES, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.lists(STEP, max_size=60))
    def test_csr_policy(self, steps):
        self.run_steps('csr', steps)

    @settings(max_examples=max(EXAMPLES // 5, 50), deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.lists(STEP, max_size=60), st.sampled_from(['reactive', 'fifo', 'predictive']))
    def test_other_policies(self, steps, policy):
        self.run_steps(policy, steps)


if __name__ == '__main__':
    unittest.main()
