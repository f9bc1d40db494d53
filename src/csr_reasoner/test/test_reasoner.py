"""The CSR core, no master: update processing, the agenda manager, exceptions, policies, Figure 3."""
import math
import os
import unittest

from workcell_description import config

from csr_reasoner import agenda as ag
from csr_reasoner import messages as m
from csr_reasoner.reasoner import Params, Reasoner

CONFIG = config.package_config_dir()
TYPES = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
WORKCELL = config.load_workcell(os.path.join(CONFIG, 'workcell.yaml'), TYPES)
# compartment-1-1 [cylinder], compartment-2-3 [cylinder]; the others get boxes and triangles
FILLERS = [('box-1', 'compartment-1-2'), ('box-2', 'compartment-1-3'), ('triangle-1', 'compartment-2-1'),
           ('triangle-2', 'compartment-2-2'), ('box-3', 'compartment-3-1'), ('triangle-3', 'compartment-3-2'),
           ('triangle-4', 'compartment-3-3')]


def at(cid):
    c = WORKCELL.compartment(cid)
    return c.x, c.y


def add(obj, x, y, theta=0.0):
    return m.Change(m.ADD, obj, obj.rsplit('-', 1)[0], x, y, theta)


def add_in(obj, cid):
    return add(obj, *at(cid))


def move(obj, x, y, theta=0.0):
    return m.Change(m.MOVE, obj, '', x, y, theta)


def policies_module():
    from csr_reasoner import policies
    return policies


class Harness(object):
    """A reasoner and a log of what it said."""

    def __init__(self, policy='csr', types=None, **kw):
        self.lines = []
        self.errors = []
        self.csr = Reasoner(types or TYPES, WORKCELL, Params(policy=policy, **kw), loginfo=self.lines.append,
                            logwarn=self.lines.append, logerr=self.errors.append)
        self.t = 0.0

    def update(self, t, changes, full=False):
        self.t = t
        self.csr.process_update(m.Update(t, changes, full=full))
        return self.csr.cycle(t)

    def report(self, t, cmd, outcome=m.DONE, **kw):
        self.t = t
        self.csr.process_report(m.Report(cmd.id, outcome, cmd.object, stamp=t, **kw))
        return self.csr.cycle(t)

    def tick(self, t):
        self.t = t
        return self.csr.cycle(t)

    def initial(self, extra=(), cylinders=(('cylinder-1', 'compartment-1-1'), ('cylinder-2', 'compartment-2-3'))):
        changes = [m.Change(m.ADD, 'workcell', 'workcell', WORKCELL.x, WORKCELL.y, 0.0)]
        changes += [add_in(c, cid) for c, cid in cylinders]
        changes += [add_in(c, cid) for c, cid in FILLERS]
        changes += list(extra)
        return self.update(0.0, changes, full=True)

    def comp(self, cid):
        return self.csr.components[cid]

    def cpt(self, cid):
        return self.csr.compartments[cid]

    def kinds(self):
        return [(t.kind, t.status) for t in self.csr.agenda]


class TestInitialUpdate(unittest.TestCase):

    def test_installs_accepted_components_and_schedules_routine_replace(self):
        h = Harness()
        cmd = h.initial()
        self.assertIsNone(cmd)
        self.assertEqual(h.comp('cylinder-1').status, 'operating')
        self.assertEqual(h.cpt('compartment-1-1').component, 'cylinder-1')
        rr = [t for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE]
        self.assertEqual(len(rr), 9)
        self.assertTrue(all(t.status == ag.PENDING and t.priority == ag.NORMAL for t in rr))
        self.assertEqual(min(t.due for t in rr), TYPES['cylinder'].replace_after)
        self.assertEqual(h.errors, [])

    def test_component_on_table_is_new_and_advertised(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        self.assertEqual(h.comp('cylinder-3').status, 'new')
        holder = [t for t in h.csr.agenda if t.new_component == 'cylinder-3']
        self.assertEqual(len(holder), 1)
        # the most constrained, oldest routine-replace that accepts a cylinder took it
        self.assertEqual(holder[0].compartment, 'compartment-1-1')

    def test_unaccepted_component_is_moved_out_now(self):
        h = Harness()
        cmd = h.initial(cylinders=[('cylinder-1', 'compartment-1-1')],
                        extra=[add_in('box-9', 'compartment-2-3')])
        self.assertIsNotNone(cmd)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'box-9'))
        self.assertTrue(WORKCELL.areas['staging'].contains(cmd.x, cmd.y))
        task = h.csr.commands[cmd.id]
        self.assertEqual((task.kind, task.priority), (ag.MOVE_COMPONENT, ag.NOW))
        h.report(10.0, cmd)
        self.assertEqual(h.comp('box-9').status, 'new')
        self.assertEqual(h.comp('box-9').location, 'table')

    def test_empty_compartment_awaits_then_installs_an_arriving_spare(self):
        h = Harness()
        self.assertIsNone(h.initial(cylinders=[('cylinder-1', 'compartment-1-1')]))
        waits = [t for t in h.csr.agenda if t.kind == ag.AWAIT_COMPONENT]
        self.assertEqual([t.compartment for t in waits], ['compartment-2-3'])
        self.assertEqual(waits[0].priority, ag.ASAP)
        cmd = h.update(5.0, [add('cylinder-7', 0.05, 0.21)])
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-7', 'compartment-2-3'))
        h.report(20.0, cmd)
        self.assertEqual(h.comp('cylinder-7').status, 'operating')
        self.assertEqual(h.cpt('compartment-2-3').component, 'cylinder-7')


class TestFigure3(unittest.TestCase):
    """The paper's Figure 3: cylinder-4 disappears while cylinder-1 is deinstalled; compartment-1's
    await-component usurps cylinder-3 from compartment-2's routine-replace and installs it."""

    def test_figure_3_step_by_step(self):
        h = Harness()
        # compartment-2 (compartment-2-3) is filled by CSR itself at t = 50, so its routine-replace comes later
        cmd = h.initial(cylinders=[('cylinder-1', 'compartment-1-1')], extra=[add('cylinder-2', 0.05, 0.21)])
        self.assertEqual((cmd.object, cmd.compartment), ('cylinder-2', 'compartment-2-3'))
        self.assertIsNone(h.report(50.0, cmd))
        self.assertIsNone(h.update(60.0, [add('cylinder-4', 0.05, 0.21), add('cylinder-3', 0.10, 0.21)]))
        rr = dict((t.compartment, t) for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE)
        self.assertEqual(rr['compartment-1-1'].new_component, 'cylinder-4')
        self.assertEqual(rr['compartment-2-3'].new_component, 'cylinder-3')
        self.assertLess(rr['compartment-1-1'].due, rr['compartment-2-3'].due)

        # (a) deinstall: routine-replace of compartment-1 acts, reserving cylinder-4
        self.assertIsNone(h.tick(479.0))
        cmd = h.tick(480.0)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        self.assertTrue(WORKCELL.areas['scrap'].contains(cmd.x, cmd.y))
        self.assertEqual(h.cpt('compartment-1-1').reserved, 'cylinder-4')
        self.assertEqual(h.csr.agenda_tasks()[0].kind, ag.DEINSTALL_COMPONENT)

        # (b) during the deinstall, cylinder-4 is removed by an external agent
        self.assertIsNone(h.update(490.0, [m.Change(m.DELETE, 'cylinder-4')]))
        self.assertEqual(h.comp('cylinder-4').status, 'removed')

        # the deinstall is done: compartment-1 is empty and has no reserved component, so it awaits;
        # the await-component (asap) usurps cylinder-3 from compartment-2's routine-replace (normal)
        cmd = h.report(500.0, cmd)
        self.assertTrue(any('usurps cylinder-3' in line for line in h.lines), h.lines)
        rr2 = [t for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE and t.compartment == 'compartment-2-3'][0]
        self.assertEqual(rr2.new_component, '')
        self.assertEqual(rr2.status, ag.PENDING)

        # (c) install: put-in cylinder-3 compartment-1
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        h.report(520.0, cmd)
        self.assertEqual(h.cpt('compartment-1-1').component, 'cylinder-3')
        self.assertEqual(h.comp('cylinder-3').status, 'operating')
        self.assertEqual(h.comp('cylinder-1').status, 'removed')
        self.assertEqual(h.errors, [])


class TestTidy(unittest.TestCase):

    def test_a_failed_component_left_in_the_staging_area_goes_to_scrap_once_there_is_room(self):
        # the scrap area full (a part on each of its spots): the failed cylinder goes to the staging
        # area; once the scrap area is emptied it is moved there, and a spare may arrive in its place
        h = Harness()
        h.initial()
        junk = ['box-%d' % (20 + i) for i in range(len(h.csr.scrap.spots))]
        h.update(1.0, [add(j, x, y) for j, (x, y) in zip(junk, h.csr.scrap.spots)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        self.assertTrue(WORKCELL.areas['staging'].contains(cmd.x, cmd.y), 'no room in the scrap area')
        self.assertIsNone(h.report(110.0, cmd))
        self.assertIsNone(h.tick(120.0), 'the scrap area still full: it stays')
        cmd = h.update(300.0, [m.Change(m.DELETE, j) for j in junk])   # whoever brings spares empties it
        self.assertIsNotNone(cmd)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        self.assertTrue(WORKCELL.areas['scrap'].contains(cmd.x, cmd.y))
        self.assertTrue(any('lies in the staging area (failed)' in line for line in h.lines), h.lines)
        self.assertIsNone(h.report(310.0, cmd))
        self.assertEqual(h.comp('cylinder-1').status, 'failed')
        self.assertIsNone(h.tick(320.0), 'nothing more to tidy')
        self.assertEqual(h.errors, [])


class TestFailures(unittest.TestCase):

    def test_fail_generates_immediate_repair_with_the_routine_spare(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        self.assertTrue(WORKCELL.areas['scrap'].contains(cmd.x, cmd.y))
        self.assertEqual(h.comp('cylinder-1').status, 'held')
        self.assertEqual(h.cpt('compartment-1-1').reserved, 'cylinder-3')
        cmd = h.report(120.0, cmd)
        self.assertEqual(h.comp('cylinder-1').status, 'failed')
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        self.assertEqual(h.csr.commands[cmd.id].priority, ag.ASAP)
        h.report(140.0, cmd)
        self.assertEqual(h.comp('cylinder-3').status, 'operating')

    def test_fail_by_component_id_and_spare_failing_at_once(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('cylinder-5', 0.10, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'cylinder-1')])
        cmd = h.report(110.0, cmd)
        h.report(120.0, cmd)
        spare = h.cpt('compartment-1-1').component
        cmd = h.update(121.0, [m.Change(m.FAIL, spare)])
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, spare))

    def test_fifo_serves_the_first_failure_first(self):
        h = Harness(policy='fifo')
        h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('box-5', 0.10, 0.21)])
        first = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual(first.object, 'cylinder-1')
        h.csr.process_update(m.Update(101.0, [m.Change(m.FAIL, 'compartment-1-3')]))
        cmd = h.report(110.0, first)
        # the install for the first failure comes before the deinstall for the second
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        cmd = h.report(120.0, cmd)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'box-2'))
        self.assertTrue(all(t.priority == ag.NORMAL for t in h.csr.agenda))

    def test_reactive_has_no_routine_replacement(self):
        h = Harness(policy='reactive')
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        self.assertFalse(any(t.kind == ag.ROUTINE_REPLACE for t in h.csr.agenda))
        self.assertIsNone(h.tick(10000.0))

    def test_predictive_replaces_only_what_wears_out_at_the_interval_that_pays(self):
        from csr_reasoner import policies
        # an exponential component is as good as new at any age: never replaced before it fails
        self.assertIsNone(policies.age_replacement_interval(TYPES['box'], 30.0, 90.0))
        # a wearing one is, when a failure costs more than a planned replacement, not when it costs the same
        t0 = policies.age_replacement_interval(TYPES['triangle'], 30.0, 90.0)
        self.assertIsNotNone(t0)
        self.assertLess(t0, 2.0 * TYPES['triangle'].mttf)
        self.assertIsNone(policies.age_replacement_interval(TYPES['triangle'], 30.0, 30.0))
        h = Harness(policy='predictive')
        h.initial(cylinders=())
        rr = dict((t.compartment, t) for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE)
        self.assertNotIn('compartment-1-3', rr, 'no routine-replace for the exponential box-2')
        self.assertIn('compartment-2-1', rr)
        self.assertAlmostEqual(rr['compartment-2-1'].due, h.csr.policy.interval(TYPES['triangle']), places=3)

    def test_predictive_replaces_a_type_that_fails_hidden_sooner(self):
        # the same wear-out law, its failures seen only at a self-test every 240 s: a failure costs
        # 120 s more on average, so the planned replacement comes earlier
        import copy
        from csr_reasoner import policies
        seen = TYPES['triangle']
        hidden = copy.copy(seen)
        hidden.name, hidden.self_test = 'hidden_triangle', 240.0
        pol = policies.policy('predictive')
        self.assertLess(pol.interval(hidden), pol.interval(seen))

    def test_predictive_keeps_a_scarce_spare_for_the_failures_expected_soon(self):
        # triangle-1 comes due with one spare triangle in stock; the other triangles are old, so one of
        # them will likely fail within the lookahead: predictive keeps the spare, csr spends it
        cmds = {}
        for policy in ('predictive', 'csr'):
            h = Harness(policy=policy)
            h.initial(cylinders=(), extra=[add('triangle-7', 0.05, 0.21)])
            for tid in ('triangle-2', 'triangle-3', 'triangle-4'):
                h.csr.components[tid].install_time = -2.0 * TYPES['triangle'].mttf
            due = [t for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE and t.compartment == 'compartment-2-1'][0].due
            cmds[policy] = h.tick(due + 1.0)
        self.assertEqual((cmds['csr'].verb, cmds['csr'].object), (m.PUT_AT, 'triangle-1'))
        self.assertIsNone(cmds['predictive'], 'triangle-1 keeps working, the spare is kept')

    def test_predictive_spends_a_spare_only_with_enough_left(self):
        from csr_reasoner import policies
        pol = policies.policy('predictive')
        h = Harness(policy='predictive')
        h.initial(cylinders=(), extra=[add('triangle-7', 0.05, 0.21), add('triangle-8', 0.10, 0.21)])
        deinstall = ag.Task(999, ag.DEINSTALL_COMPONENT, ag.NORMAL, h.t, component='triangle-1',
                            compartment='compartment-2-1')
        # two spares, the other triangles young: one is left for the few failures they may have
        self.assertTrue(pol.spend_spare(h.csr, deinstall))
        # one spare: nothing would be left
        h.csr.components['triangle-8'].present = False
        self.assertFalse(pol.spend_spare(h.csr, deinstall))
        # two spares, but a compartment that takes triangles has failed and has none yet
        h.csr.components['triangle-8'].present = True
        self.assertTrue(pol.spend_spare(h.csr, deinstall))
        h.csr.components['triangle-4'].failed = True
        for c in ('triangle-7', 'triangle-8'):
            h.csr.components[c].reserved_for = ''
        h.csr.compartments['compartment-3-3'].reserved = ''
        self.assertFalse(pol.spend_spare(h.csr, deinstall))

    def test_predictive_counts_the_spares_expected_to_arrive(self):
        # one spare triangle in stock, the other triangles old: with no arrival seen the spare is kept
        # for their failures; once triangles have been arriving often, the next ones will cover them
        from csr_reasoner import policies
        pol = policies.policy('predictive')
        h = Harness(policy='predictive')
        h.initial(cylinders=(), extra=[add('triangle-7', 0.05, 0.21)])
        self.assertEqual(h.csr.arrivals, {}, 'the stock at the start is no arrival')
        for tid in ('triangle-2', 'triangle-3', 'triangle-4'):
            h.csr.components[tid].install_time = -1.0 * TYPES['triangle'].mttf
        deinstall = ag.Task(999, ag.DEINSTALL_COMPONENT, ag.NORMAL, h.t, component='triangle-1',
                            compartment='compartment-2-1')
        h.tick(600.0)
        self.assertFalse(pol.spend_spare(h.csr, deinstall))
        self.assertEqual(pol.arrivals_expected(h.csr, 'triangle'), 0.0)
        # six triangles came onto the table and went (a person took them) over the 600 s
        for k in range(6):
            h.update(100.0 * (k + 1), [add('triangle-%d' % (20 + k), 0.15, 0.21)])
            h.update(100.0 * (k + 1) + 1.0, [m.Change(m.DELETE, 'triangle-%d' % (20 + k), '', 0.0, 0.0, 0.0)])
        self.assertEqual(h.csr.arrivals, {'triangle': 6})
        self.assertAlmostEqual(pol.arrivals_expected(h.csr, 'triangle'), 6 * pol.lookahead / 601.0, places=6)
        self.assertTrue(pol.spend_spare(h.csr, deinstall))
        # the rate is over at least rate_window: one arrival early on is not one every few seconds
        h2 = Harness(policy='predictive')
        h2.initial(cylinders=())
        h2.update(5.0, [add('triangle-9', 0.15, 0.21)])
        self.assertAlmostEqual(pol.arrivals_expected(h2.csr, 'triangle'), pol.lookahead / pol.rate_window, places=6)

    def test_predictive_gives_a_compartment_of_several_types_the_one_with_most_to_spare(self):
        # busy's types (all exponential: no routine-replace holds a spare). compartment-2-2 takes every
        # type; its triangle fails with the oldest spare a box and two cylinders behind it. The boxes'
        # compartments claim about as much as the cylinders', so the two cylinders are the more to
        # spare: predictive reserves one and keeps the box for compartments that take only boxes; the
        # paper's order, the oldest (reactive: csr's routine replacements hold spares of their own).
        # With the stock the other way round, the box.
        busy = config.load_component_types(os.path.join(CONFIG, 'component_types_busy.yaml'))
        for plenty, few in (('cylinder', 'box'), ('box', 'cylinder')):
            reserved = {}
            for policy in ('predictive', 'reactive'):
                h = Harness(policy=policy, types=busy)
                spots = h.csr.staging.spots   # on three of its six places: room for more
                h.initial(extra=[add('%s-7' % few, *spots[0])])
                h.update(1.0, [add('%s-8' % plenty, *spots[1]), add('%s-9' % plenty, *spots[2])])
                cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-2-2')])
                self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'triangle-2'))
                reserved[policy] = h.cpt('compartment-2-2').reserved
                self.assertEqual(h.errors, [])
            self.assertEqual(reserved['predictive'], '%s-8' % plenty, reserved)
            self.assertEqual(reserved['reactive'], '%s-7' % few, reserved)
        # the spares expected to arrive count: two boxes to one cylinder, the box; once cylinders have
        # been arriving one a minute (a person took them away), the cylinder
        h = Harness(policy='predictive', types=busy)
        h.initial(extra=[add('cylinder-7', 0.05, 0.21), add('box-7', 0.10, 0.21), add('box-8', 0.15, 0.21)])
        pol, cpt = h.csr.policy, h.cpt('compartment-2-2')
        spares = [h.comp('cylinder-7'), h.comp('box-7')]
        self.assertEqual(pol.choose_spare(h.csr, cpt, spares).id, 'box-7')
        for k in range(10):
            h.update(60.0 * (k + 1), [add('cylinder-%d' % (20 + k), 0.20, 0.21)])
            h.update(60.0 * (k + 1) + 1.0, [m.Change(m.DELETE, 'cylinder-%d' % (20 + k), '', 0.0, 0.0, 0.0)])
        self.assertEqual(h.csr.arrivals, {'cylinder': 10})
        self.assertEqual(pol.choose_spare(h.csr, cpt, spares).id, 'cylinder-7')
        self.assertEqual(h.errors, [])

    def test_predictive_stows_a_spare_of_the_most_plentiful_type_when_the_staging_area_is_full(self):
        # busy's types; the six places of the staging area hold three cylinders, two boxes and a
        # triangle, and nothing is to be done: predictive moves a cylinder (the most in stock; of them
        # the newest) to the store, so that the next delivery finds room; csr leaves them be. Once there
        # the cylinder is a spare like any other; with room in the staging area, nothing more is stowed.
        busy = config.load_component_types(os.path.join(CONFIG, 'component_types_busy.yaml'))
        store = WORKCELL.areas['store']
        for policy in ('predictive', 'csr'):
            h = Harness(policy=policy, types=busy)
            spots = h.csr.staging.spots
            self.assertEqual(len(spots), 6)
            names = ['cylinder-7', 'box-7', 'cylinder-8', 'triangle-7', 'box-8', 'cylinder-9']
            cmd = h.initial(extra=[add(n, x, y) for n, (x, y) in zip(names, spots)])
            if policy == 'csr':
                self.assertIsNone(cmd, 'csr keeps no store')
                continue
            self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-9'))
            self.assertTrue(store.contains(cmd.x, cmd.y), (cmd.x, cmd.y))
            self.assertIsNone(h.report(12.0, cmd), 'a free place in the staging area now: nothing more')
            self.assertEqual(h.comp('cylinder-9').status, 'new')
            # compartment-2-3 (cylinders only) fails: the oldest cylinder is reserved, then the stowed one
            cmd = h.update(20.0, [m.Change(m.FAIL, 'compartment-2-3')])
            self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-2'))
            self.assertEqual(h.cpt('compartment-2-3').reserved, 'cylinder-7')
            h.csr.components['cylinder-7'].present = False   # (as if a person took the other two)
            h.csr.components['cylinder-8'].present = False
            for c in ('cylinder-7', 'cylinder-8'):
                h.csr._reindex(h.comp(c))
            self.assertEqual(h.csr._free_spare(h.cpt('compartment-1-1')).id, 'cylinder-9')
            self.assertEqual(h.errors, [])

    def test_a_place_of_the_store_tlrps_cannot_reach_is_not_tried_again(self):
        # first tried with a store behind the arm, out of its base joint's limits: CSR sent the same
        # spot again and again, for the UNREACHABLE_LOCATION marked it in the staging and scrap areas only
        busy = config.load_component_types(os.path.join(CONFIG, 'component_types_busy.yaml'))
        h = Harness(policy='predictive', types=busy)
        names = ['cylinder-%d' % (7 + i) for i in range(6)]
        cmd = h.initial(extra=[add(n, x, y) for n, (x, y) in zip(names, h.csr.staging.spots)])
        tried = []
        t = 1.0
        while cmd is not None and len(tried) < 10:
            self.assertEqual(cmd.verb, m.PUT_AT)
            tried.append((cmd.x, cmd.y))
            cmd = h.report(t, cmd, m.UNREACHABLE_LOCATION, x=cmd.x, y=cmd.y)
            t += 1.0
        self.assertEqual(sorted(tried), sorted(h.csr.store.spots), 'each place of the store once')
        self.assertTrue(any('the store has no free place' in line for line in h.lines), h.lines[-5:])
        self.assertEqual(h.comp('cylinder-12').status, 'new')
        self.assertEqual(h.errors, [])

    def test_predictive_discards_a_surplus_spare_to_make_room_for_a_missing_type(self):
        # busy's types; the staging area and the store hold eight cylinders; compartment-2-1 (triangles
        # only) fails. Once its triangle is out it waits for a triangle, and none can come, for there is
        # no room: predictive puts the newest cylinder in the staging area into the scrap area, and it is
        # no spare any more; csr leaves the cylinders be and waits
        busy = config.load_component_types(os.path.join(CONFIG, 'component_types_busy.yaml'))
        for policy in ('predictive', 'csr'):
            h = Harness(policy=policy, types=busy)
            staged = ['cylinder-%d' % (7 + i) for i in range(6)]
            stored = ['cylinder-13', 'cylinder-14']
            cmd = h.initial(extra=[add(n, x, y) for n, (x, y) in zip(staged, h.csr.staging.spots)]
                            + [add(n, x, y) for n, (x, y) in zip(stored, h.csr.store.spots)])
            self.assertIsNone(cmd, 'nothing waits: every spare is kept')
            cmd = h.update(10.0, [m.Change(m.FAIL, 'compartment-2-1')])
            self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'triangle-1'))
            cmd = h.report(20.0, cmd)
            if policy == 'csr':
                self.assertIsNone(cmd)
                continue
            self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-12'))
            self.assertTrue(WORKCELL.areas['scrap'].contains(cmd.x, cmd.y))
            self.assertIsNone(h.report(30.0, cmd), 'the staging area has room now: nothing more')
            self.assertFalse(h.comp('cylinder-12').usable)
            self.assertNotIn('cylinder-12', h.csr.spares['cylinder'])
            self.assertTrue(any('to make room' in line for line in h.lines))
            # a triangle delivered into the room goes to compartment-2-1
            cmd = h.update(40.0, [add('triangle-9', *h.csr.staging.spots[5])])
            self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'triangle-9', 'compartment-2-1'))
            self.assertEqual(h.errors, [])
        # a type with one free spare is no surplus, whatever arrives
        pol = policies_module().policy('predictive')
        h = Harness(policy='predictive', types=busy)
        h.initial(extra=[add('cylinder-7', *h.csr.staging.spots[0]), add('box-7', *h.csr.staging.spots[1])])
        self.assertIsNone(pol.surplus_spare(h.csr, [h.comp('cylinder-7'), h.comp('box-7')],
                                            [h.cpt('compartment-2-1')]))

    def test_stowing_stops_when_the_store_is_full(self):
        busy = config.load_component_types(os.path.join(CONFIG, 'component_types_busy.yaml'))
        h = Harness(policy='predictive', types=busy)
        names = ['cylinder-%d' % (7 + i) for i in range(6)]
        junk = ['box-%d' % (20 + i) for i in range(len(h.csr.store.spots))]
        cmd = h.initial(extra=[add(n, x, y) for n, (x, y) in zip(names, h.csr.staging.spots)]
                        + [add(n, x, y) for n, (x, y) in zip(junk, h.csr.store.spots)])
        self.assertIsNone(cmd, 'the store full: nothing to stow')
        self.assertIsNone(h.tick(5.0))

    def test_unknown_policy_is_refused(self):
        with self.assertRaises(ValueError):
            Params(policy='greedy')


class TestSeams(unittest.TestCase):
    """Where CSR meets TLRPS (issue #10): reservations never leak, two routine replacements due at
    once keep both compartments operating, a Fail of a component being taken out is no failure."""

    def two_due(self):
        """compartment-1-1 and compartment-2-3 installed at t = 0 with a spare each: both due at 480."""
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('cylinder-4', 0.10, 0.21)])
        rr = dict((t.compartment, t) for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE)
        self.assertEqual(rr['compartment-1-1'].due, rr['compartment-2-3'].due)
        self.assertTrue(rr['compartment-1-1'].new_component and rr['compartment-2-3'].new_component)
        return h

    def test_two_routine_replacements_due_together_and_a_spare_gone(self):
        h = self.two_due()
        cmd = h.tick(480.0)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        first_spare = h.cpt('compartment-1-1').reserved
        second_spare = h.cpt('compartment-2-3').reserved
        self.assertEqual(sorted([first_spare, second_spare]), ['cylinder-3', 'cylinder-4'])
        # the first compartment's spare vanishes during its deinstall
        self.assertIsNone(h.update(485.0, [m.Change(m.DELETE, first_spare)]))
        cmd = h.report(490.0, cmd)
        # the empty compartment takes the second's spare; the second keeps its working component
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, second_spare, 'compartment-1-1'))
        cmd = h.report(500.0, cmd)
        self.assertIsNone(cmd, 'cylinder-2 must not be deinstalled: no spare is left for it')
        self.assertEqual(h.cpt('compartment-1-1').component, second_spare)
        self.assertEqual(h.cpt('compartment-2-3').component, 'cylinder-2')
        self.assertEqual(h.comp('cylinder-2').status, 'operating')
        self.assertEqual(h.cpt('compartment-2-3').reserved, '')
        rr = [t for t in h.csr.agenda if t.kind == ag.ROUTINE_REPLACE and t.compartment == 'compartment-2-3']
        self.assertEqual(len(rr), 1, 'compartment-2-3 keeps a routine-replace, waiting for a spare')
        self.assertEqual(rr[0].new_component, '')
        # a new spare: compartment-2-3 is replaced after all
        cmd = h.update(510.0, [add('cylinder-5', 0.05, 0.21)])
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-2'))
        self.assertEqual(h.errors, [])

    def test_two_routine_replacements_due_together_go_one_swap_after_the_other(self):
        # the emptied compartment gets its spare before the next working component comes out: each is
        # down one deinstall and one install, not while the other is taken out too (wear-out runs of
        # session 17: four due together were four deinstalls, then four installs, 40 to 47 s down each)
        h = self.two_due()
        cmd = h.tick(480.0)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        cmd = h.report(490.0, cmd)
        self.assertEqual((cmd.verb, cmd.compartment), (m.PUT_IN, 'compartment-1-1'))
        cmd = h.report(500.0, cmd)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-2'))
        cmd = h.report(510.0, cmd)
        self.assertEqual((cmd.verb, cmd.compartment), (m.PUT_IN, 'compartment-2-3'))
        self.assertIsNone(h.report(520.0, cmd))
        self.assertEqual(h.errors, [])

    def test_routine_replacements_due_apart_go_one_swap_after_the_other(self):
        # as in the wear-out runs: due seconds apart (installed at 0 and at 5 s), both due when looked at
        h = Harness()
        cmd = h.initial(cylinders=[('cylinder-1', 'compartment-1-1')],
                        extra=[add('cylinder-2', 0.05, 0.21), add('cylinder-3', 0.10, 0.21),
                               add('cylinder-4', 0.15, 0.21)])
        self.assertEqual((cmd.verb, cmd.compartment), (m.PUT_IN, 'compartment-2-3'))
        self.assertIsNone(h.report(5.0, cmd))
        due = TYPES['cylinder'].replace_after
        verbs = []
        cmd = h.tick(due + 5.0)
        t = due + 5.0
        while cmd is not None and len(verbs) < 6:
            verbs.append((cmd.verb, cmd.compartment if cmd.verb == m.PUT_IN else cmd.object))
            t += 5.0
            cmd = h.report(t, cmd)
        self.assertEqual([v for v, _ in verbs], [m.PUT_AT, m.PUT_IN, m.PUT_AT, m.PUT_IN], verbs)
        self.assertEqual(h.errors, [])

    def test_a_working_component_is_not_deinstalled_once_its_spare_is_gone(self):
        h = self.two_due()
        cmd = h.tick(480.0)
        second_spare = h.cpt('compartment-2-3').reserved
        h.update(481.0, [m.Change(m.DELETE, second_spare)])   # before the second deinstall is issued
        cmd = h.report(490.0, cmd)                          # cylinder-1 out: install the first spare
        self.assertEqual((cmd.verb, cmd.compartment), (m.PUT_IN, 'compartment-1-1'))
        self.assertIsNone(h.report(500.0, cmd))
        self.assertEqual(h.comp('cylinder-2').status, 'operating')
        self.assertTrue(any('no spare is left for compartment-2-3' in line for line in h.lines), h.lines)

    def test_a_dropped_deinstall_releases_its_spare_and_the_compartment_gets_its_task_back(self):
        for outcome in (m.REJECTED, m.UNREACHABLE_OBJECT):
            h = Harness()
            h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
            cmd = h.tick(480.0)
            self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
            self.assertEqual(h.cpt('compartment-1-1').reserved, 'cylinder-3')
            h.report(490.0, cmd, outcome)
            self.assertEqual(h.cpt('compartment-1-1').reserved, '', outcome)
            rr = [t for t in h.csr.agenda if t.compartment == 'compartment-1-1']
            self.assertEqual([t.kind for t in rr], [ag.ROUTINE_REPLACE], outcome)
            # the spare is offered again: compartment-2-3's routine-replace, due and waiting for one, takes it
            self.assertEqual(h.cpt('compartment-2-3').reserved, 'cylinder-3', outcome)
            self.assertEqual(h.comp('cylinder-3').reserved_for, 'compartment-2-3', outcome)
            self.assertGreaterEqual(rr[0].due, 490.0 + h.csr.params.retry_period)

    def test_a_dropped_repair_comes_back_after_the_retry_period(self):
        h = Harness()
        h.initial()
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual(cmd.object, 'cylinder-1')
        self.assertIsNone(h.report(110.0, cmd, m.REJECTED))
        self.assertTrue(any(t.kind == ag.IMMEDIATE_REPAIR or t.kind == ag.DEINSTALL_COMPONENT
                            for t in h.csr.agenda if t.compartment == 'compartment-1-1'))
        self.assertIsNone(h.tick(110.0 + h.csr.params.retry_period - 1.0))
        cmd = h.tick(110.0 + h.csr.params.retry_period + 1.0)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))

    def test_a_fail_of_a_component_in_the_hand_or_being_deinstalled_is_no_failure(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.tick(480.0)          # the routine deinstall of cylinder-1
        self.assertEqual(h.comp('cylinder-1').status, 'held')
        h.update(484.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertFalse(any(t.kind == ag.IMMEDIATE_REPAIR for t in h.csr.agenda))
        self.assertEqual(h.cpt('compartment-1-1').reserved, 'cylinder-3')
        cmd = h.report(490.0, cmd)
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        self.assertNotEqual(h.comp('cylinder-1').status, 'failed')


def full_scene(*extra):
    """TLRPS's full update of the scene Harness.initial() made, with extra changes."""
    return ([m.Change(m.ADD, 'workcell', 'workcell', WORKCELL.x, WORKCELL.y, 0.0),
             add_in('cylinder-1', 'compartment-1-1'), add_in('cylinder-2', 'compartment-2-3')]
            + [add_in(c, cid) for c, cid in FILLERS] + list(extra))


class TestControlAndHold(unittest.TestCase):

    @staticmethod
    def held_after_a_collision():
        """cylinder-1 fails; its deinstall collides with cylinder-1 kept in the hand (~recovery:=hold):
        the harness and CSR's next command."""
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        return h, h.report(110.0, cmd, m.COLLISION, object_in_path='box-9', held='cylinder-1')

    @staticmethod
    def collide_until(h, cmd, t, end, **kw):
        """Every command ends in a COLLISION (kw: the report's fields) until plant time end, a tick a
        second; the (time, command) of each command sent, and the last time."""
        sent = []
        while t < end:
            t += 1.0
            if cmd is not None:
                sent.append((t, cmd))
                cmd = h.report(t, cmd, m.COLLISION, **kw)
            else:
                cmd = h.tick(t)
        return sent, t

    def test_while_a_user_controls_tlrps_csr_issues_nothing_and_carries_on_after_a_full_update(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        h.csr.set_control('user')
        self.assertIsNone(h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')]))
        self.assertTrue(any(t.kind == ag.DEINSTALL_COMPONENT and t.component == 'cylinder-1' for t in h.csr.agenda),
                        'the repair is on the agenda, not issued')
        self.assertIsNone(h.tick(200.0))
        h.csr.set_control('csr')
        self.assertIsNone(h.tick(201.0), 'nothing before the full update')
        cmd = h.update(202.0, full_scene(add('cylinder-3', 0.05, 0.21)), full=True)
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))

    def test_tlrps_busy_holds_every_command_not_only_the_refused_one(self):
        # two repairs due: the first command is refused as busy (TLRPS still at something CSR lost
        # track of); the second must not go in its place at once (a large run under fifo sent 60
        # commands in a row that way, each REJECTED busy)
        for policy in ('csr', 'fifo'):
            h = Harness(policy=policy)
            h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('cylinder-4', 0.10, 0.21)])
            cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1'), m.Change(m.FAIL, 'compartment-2-3')])
            self.assertEqual(cmd.verb, m.PUT_AT)
            self.assertIsNone(h.report(101.0, cmd, m.REJECTED, rejection=m.REJECTED_BUSY), policy)
            self.assertIsNone(h.tick(101.0 + 0.5 * h.csr.params.busy_retry), policy)
            again = h.tick(101.0 + h.csr.params.busy_retry + 0.1)
            self.assertIsNotNone(again, policy)
            self.assertEqual(again.verb, m.PUT_AT)

    def test_a_command_refused_for_a_passing_cause_goes_again(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertIsNone(h.report(101.0, cmd, m.REJECTED, rejection=m.REJECTED_BUSY))
        again = h.tick(101.0 + h.csr.params.busy_retry + 0.1)
        self.assertEqual((again.verb, again.object), (cmd.verb, cmd.object))
        self.assertFalse(h.comp('cylinder-1').refused)
        # refused because a user took control: nothing until control is back
        self.assertIsNone(h.report(110.0, again, m.REJECTED, rejection=m.REJECTED_NOT_IN_CONTROL))
        self.assertFalse(h.csr.in_control)
        self.assertIsNone(h.tick(200.0))
        h.csr.set_control('csr')
        third = h.update(201.0, full_scene(add('cylinder-3', 0.05, 0.21)), full=True)
        self.assertEqual((third.verb, third.object), (cmd.verb, cmd.object))

    def test_with_the_object_held_after_a_collision_csr_puts_it_down_and_carries_on(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual(cmd.object, 'cylinder-1')
        # TLRPS (~recovery:=hold) keeps cylinder-1 in the hand after a COLLISION
        down = h.report(110.0, cmd, m.COLLISION, object_in_path='box-9', held='cylinder-1')
        self.assertEqual((down.verb, down.object), (m.PUT_DOWN, 'cylinder-1'))
        self.assertTrue(WORKCELL.areas['scrap'].contains(down.x, down.y), 'a failed component goes to scrap')
        nxt = h.report(120.0, down)
        self.assertEqual((nxt.verb, nxt.object, nxt.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        h.report(130.0, nxt)
        self.assertEqual(h.cpt('compartment-1-1').component, 'cylinder-3')
        self.assertEqual(h.comp('cylinder-1').location, 'table')
        self.assertEqual(h.errors, [])

    def test_a_put_down_that_collides_too_is_tried_again_later_not_at_once(self):
        h, down = self.held_after_a_collision()
        self.assertEqual(down.verb, m.PUT_DOWN)
        # TLRPS cannot put it down either: CSR does not loop on put-downs
        self.assertIsNone(h.report(111.0, down, m.COLLISION, object_in_path='triangle-1', held='cylinder-1'))
        self.assertIsNone(h.tick(111.0 + h.csr.params.retry_period - 1.0))
        again = h.tick(111.0 + h.csr.params.retry_period + 1.0)
        self.assertEqual((again.verb, again.object), (m.PUT_DOWN, 'cylinder-1'))
        # every attempt collides for 300 s: attempts come once a retry_period, not one after another
        sent, _ = self.collide_until(h, again, 200.0, 500.0, object_in_path='triangle-1', held='cylinder-1')
        self.assertLessEqual(len(sent), 2 * (300 / h.csr.params.retry_period + 1), 'at most two a retry period')

    def test_while_the_hand_holds_an_object_only_its_put_down_goes(self):
        # seen at 100 x: a put-down timed out, the hand still held the box, and CSR sent four commands
        # on other objects that TLRPS refused ("the hand holds ..."), dropping their tasks for good
        h, down = self.held_after_a_collision()
        self.assertIsNone(h.report(111.0, down, m.COLLISION, held='cylinder-1'))
        # another compartment fails meanwhile: its repair waits for the hand to be free
        self.assertIsNone(h.update(112.0, [m.Change(m.FAIL, 'compartment-2-3')]))
        self.assertIsNone(h.tick(110.0 + h.csr.params.retry_period))
        again = h.tick(112.0 + h.csr.params.retry_period + 1.0)
        self.assertEqual((again.verb, again.object), (m.PUT_DOWN, 'cylinder-1'))
        nxt = h.report(200.0, again)
        self.assertEqual((nxt.verb, nxt.object), (m.PUT_IN, 'cylinder-3'), 'the hand is free: the repair goes on')
        nxt = h.report(210.0, nxt)
        self.assertEqual((nxt.verb, nxt.object), (m.PUT_AT, 'cylinder-2'), 'and then the other repair')
        self.assertEqual(h.errors, [])

    def test_an_object_in_the_hand_that_no_task_moves_is_put_down_first(self):
        # a restarted TLRPS adopted the spare cylinder-3 in its hand and refuses a command on another
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual(cmd.object, 'cylinder-1')
        down = h.report(110.0, cmd, m.REJECTED, held='cylinder-3', rejection=m.REJECTED_NOT_READY)
        self.assertEqual((down.verb, down.object), (m.PUT_DOWN, 'cylinder-3'))
        self.assertTrue(any('no task moves it: put it down' in line for line in h.lines))
        nxt = h.report(120.0, down)
        self.assertEqual(nxt.object, 'cylinder-1', 'then the repair goes on')
        nxt = h.report(130.0, nxt)
        self.assertEqual((nxt.verb, nxt.object, nxt.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        self.assertEqual(h.errors, [])

    def test_a_held_object_whose_tasks_keep_failing_is_tried_once_a_retry_period(self):
        h, down = self.held_after_a_collision()
        # every command on it collides: after max_retries CSR drops the task, yet the hand still holds it
        sent, _ = self.collide_until(h, down, 110.0, 110.0 + (h.csr.params.max_retries + 4) * h.csr.params.retry_period,
                                     held='cylinder-1')
        self.assertEqual(set(c.object for _, c in sent), {'cylinder-1'}, 'nothing else while it is held')
        puts = [t for t, _ in sent]
        self.assertGreater(len(puts), h.csr.params.max_retries + 1, 'a put-down again after the dropped one')
        span = puts[-1] - puts[0]
        self.assertLessEqual(len(puts), 2 * (span / h.csr.params.retry_period + 1), 'no loop: %r' % puts)
        self.assertEqual(h.errors, [])


    def test_when_every_command_collides_csr_waits_between_commands(self):
        # the arm stuck against something the world model lacks: every command, on whatever object, ends
        # in a COLLISION (at 100 x, 808 of them in 900 s); the same when the report names a blocker CSR
        # knows, whose move out of the way collides in turn (at 300 x, 146 in a row)
        for blocker in ('', 'box-9'):
            h = Harness()
            h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('box-9', 0.10, 0.21)])
            cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
            h.update(100.0, [m.Change(m.FAIL, 'compartment-2-3')])
            sent, t = self.collide_until(h, cmd, 100.0, 400.0, object_in_path=blocker)
            streak = h.csr.params.collision_streak
            gaps = [b[0] - a[0] for a, b in zip(sent, sent[1:])]
            self.assertTrue(all(g >= h.csr.params.retry_period - 1.0 for g in gaps[streak:]),
                            'blocker %r: after %d in a row, one command a retry period: %r' % (blocker, streak, gaps))
            self.assertTrue(any('COLLISIONs in a row' in line for line in h.lines))
            # a DONE ends the wait
            cmd = h.tick(t + h.csr.params.retry_period)
            self.assertIsNotNone(cmd)
            h.report(t + 31.0, cmd)
            self.assertIsNone(h.csr.hold_until)


class TestNoPingPong(unittest.TestCase):

    def test_two_objects_in_each_others_way_are_not_moved_round_each_other(self):
        h = Harness()
        cmd = h.initial(cylinders=[('cylinder-1', 'compartment-1-1')], extra=[add('cylinder-2', 0.05, 0.21),
                                                                              add('box-9', 0.07, 0.21)])
        self.assertEqual((cmd.object, cmd.compartment), ('cylinder-2', 'compartment-2-3'))
        move = h.report(10.0, cmd, m.COLLISION, object_in_path='box-9')
        self.assertEqual((move.verb, move.object), (m.PUT_AT, 'box-9'))
        # box-9 cannot go because cylinder-2 is in its way: no move of cylinder-2 for it
        nxt = h.report(20.0, move, m.COLLISION, object_in_path='cylinder-2')
        self.assertFalse(nxt is not None and nxt.object == 'cylinder-2' and nxt.verb == m.PUT_AT)
        moves = [t for t in h.csr.agenda if t.kind == ag.MOVE_COMPONENT]
        self.assertEqual(len(moves), 1, moves)


class TestExceptions(unittest.TestCase):

    def repair(self):
        h = Harness(grasp_retry_timeout=30.0)
        h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('cylinder-5', 0.10, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        return h, h.report(110.0, cmd)

    def test_failed_grasp_waits_for_news_and_gives_up_after_three(self):
        h, cmd = self.repair()
        self.assertEqual(cmd.object, 'cylinder-3')
        self.assertIsNone(h.report(111.0, cmd, m.FAILED_GRASP))
        again = h.update(112.0, [move('cylinder-3', 0.051, 0.211)])
        self.assertEqual(again.object, 'cylinder-3')
        self.assertIsNone(h.report(113.0, again, m.FAILED_GRASP))
        third = h.tick(113.0 + 30.0)        # no news, but the retry timeout passed
        self.assertEqual(third.object, 'cylinder-3')
        other = h.report(150.0, third, m.FAILED_GRASP)
        self.assertEqual(h.comp('cylinder-3').status, 'unreachable')
        self.assertEqual((other.object, other.compartment), ('cylinder-5', 'compartment-1-1'))
        # it is offered again once it moves
        h.update(151.0, [move('cylinder-3', 0.06, 0.23)])
        self.assertEqual(h.comp('cylinder-3').status, 'new')

    def test_a_spare_the_arm_keeps_running_into_something_near_is_not_offered_until_it_moves(self):
        # at 100 x (seed 2) an agent dropped a box onto the spare cylinder: the world model took the box
        # for the cylinder, and every install of the cylinder stopped at contact with the box, which
        # TLRPS did not know; each new task on the cylinder collided max_retries times again
        h, cmd = self.repair()
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        t, tries = 110.0, 0
        while cmd is not None and cmd.object == 'cylinder-3':
            tries += 1
            t += 1.0
            cmd = h.report(t, cmd, m.COLLISION)
            while cmd is None and t < 1000.0:
                t += 1.0
                cmd = h.tick(t)
        self.assertEqual(tries, h.csr.params.max_retries + 1)
        self.assertEqual(h.comp('cylinder-3').status, 'unreachable')
        self.assertTrue(any('not offered until it moves' in line for line in h.lines), h.lines[-5:])
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment), (m.PUT_IN, 'cylinder-5', 'compartment-1-1'),
                         'the other spare serves')
        h.report(t + 10.0, cmd)
        h.update(t + 11.0, [move('cylinder-3', 0.06, 0.24)])
        self.assertEqual(h.comp('cylinder-3').status, 'new', 'offered again once it moved')
        # a COLLISION that names a blocker CSR cannot move leaves the part offered
        h2, cmd2 = self.repair()
        t = 110.0
        for _ in range(h2.csr.params.max_retries + 1):
            t += 1.0
            self.assertEqual(cmd2.object, 'cylinder-3')
            cmd2 = h2.report(t, cmd2, m.COLLISION, object_in_path='compartment-1-1')
            while cmd2 is None and t < 1000.0:
                t += 1.0
                cmd2 = h2.tick(t)
        self.assertNotEqual(h2.comp('cylinder-3').status, 'unreachable')

    def test_collision_moves_the_object_in_path_now_then_retries(self):
        h, cmd = self.repair()
        move_cmd = h.report(111.0, cmd, m.COLLISION, object_in_path='cylinder-5')
        self.assertEqual((move_cmd.verb, move_cmd.object), (m.PUT_AT, 'cylinder-5'))
        self.assertEqual(h.csr.commands[move_cmd.id].priority, ag.NOW)
        self.assertTrue(WORKCELL.areas['staging'].contains(move_cmd.x, move_cmd.y))
        retry = h.report(120.0, move_cmd)
        self.assertEqual((retry.verb, retry.object, retry.compartment), (m.PUT_IN, 'cylinder-3', 'compartment-1-1'))

    def test_a_move_takes_a_part_elsewhere_not_to_the_spot_it_lies_on(self):
        # evaluations of session 26: a part moved out of the way went onto its own spot (clear of all
        # else), a whole pick and place for nothing
        h, cmd = self.repair()
        lies = (h.comp('cylinder-5').x, h.comp('cylinder-5').y)
        move_cmd = h.report(111.0, cmd, m.COLLISION, object_in_path='cylinder-5')
        self.assertEqual((move_cmd.verb, move_cmd.object), (m.PUT_AT, 'cylinder-5'))
        self.assertGreaterEqual(math.hypot(move_cmd.x - lies[0], move_cmd.y - lies[1]), h.csr.clearance,
                                'moved to (%.3f, %.3f), where it lies' % (move_cmd.x, move_cmd.y))

    def test_a_part_lying_where_a_put_at_was_to_go_sends_it_to_another_place_now(self):
        # busy (session 26): a spare came onto the place CSR had just chosen for a failed part, before
        # CSR heard of it; TLRPS refused the release there (COLLISION, the spare in the way). The spare
        # was moved onto its own spot and the deinstall sent again; now the deinstall goes elsewhere
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertEqual((cmd.verb, cmd.object), (m.PUT_AT, 'cylinder-1'))
        spot = (cmd.x, cmd.y)
        self.assertIsNone(h.update(101.0, [add('box-9', cmd.x + 0.002, cmd.y - 0.001)]))
        again = h.report(105.0, cmd, m.COLLISION, object_in_path='box-9')
        self.assertIsNotNone(again, 'at once, not after a retry_period')
        self.assertEqual((again.verb, again.object), (m.PUT_AT, 'cylinder-1'), 'box-9 is not moved')
        self.assertGreaterEqual(math.hypot(again.x - spot[0], again.y - spot[1]), h.csr.clearance)
        self.assertTrue(any('lies where' in line for line in h.lines), h.lines[-3:])
        # taken places each time: at most max_retries more, then the deinstall is dropped
        t = 105.0
        for _ in range(h.csr.params.max_retries + 2):
            if again is None or again.object != 'cylinder-1':
                break
            t += 1.0
            blocker = 'box-%d' % (10 + int(t))
            h.update(t, [add(blocker, again.x, again.y)])
            again = h.report(t + 0.5, again, m.COLLISION, object_in_path=blocker)
            while again is None and t < 2000.0:   # three COLLISIONs in a row: CSR waits for the arm
                t += 1.0
                again = h.tick(t)
        self.assertTrue(any('every place chosen was taken' in line for line in h.lines + h.errors),
                        (h.lines + h.errors)[-3:])

    def test_a_blocker_that_cannot_be_reached_is_not_moved_again_at_once(self):
        # busy, reactive, seed 10 (session 16): box-5 blocked every grasp of box-3, and box-5 itself was
        # UNREACHABLE_OBJECT; each COLLISION made a new move of box-5, which failed at once: 107
        # COLLISIONs and 108 UNREACHABLE_OBJECTs, 200 commands in 0.2 s of plant time. A blocker CSR
        # knows it cannot reach where it is is not moved: the task waits a retry_period instead
        h, cmd = self.repair()
        move_cmd = h.report(111.0, cmd, m.COLLISION, object_in_path='cylinder-5')
        self.assertEqual((move_cmd.verb, move_cmd.object), (m.PUT_AT, 'cylinder-5'))
        retry = h.report(112.0, move_cmd, m.UNREACHABLE_OBJECT)
        self.assertEqual(h.comp('cylinder-5').status, 'unreachable')
        self.assertEqual((retry.verb, retry.object), (m.PUT_IN, 'cylinder-3'))
        after = h.report(113.0, retry, m.COLLISION, object_in_path='cylinder-5')
        self.assertIsNone(after, 'no move of a blocker that cannot be reached, no command at once')
        self.assertIsNone(h.tick(113.0 + h.csr.params.retry_period - 1.0))
        again = h.tick(113.0 + h.csr.params.retry_period + 1.0)
        self.assertEqual((again.verb, again.object), (m.PUT_IN, 'cylinder-3'), 'after a retry_period')

    def test_unreachable_object_is_not_offered_until_it_moves(self):
        h, cmd = self.repair()
        nxt = h.report(111.0, cmd, m.UNREACHABLE_OBJECT)
        self.assertEqual(h.comp('cylinder-3').status, 'unreachable')
        self.assertEqual(nxt.object, 'cylinder-5')

    def test_unreachable_location_is_not_used_again(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        spot = (cmd.x, cmd.y)
        again = h.report(101.0, cmd, m.UNREACHABLE_LOCATION, x=cmd.x, y=cmd.y)
        self.assertEqual(again.object, 'cylinder-1')
        self.assertNotEqual((again.x, again.y), spot)

    def test_an_unreachable_compartment_waits_longer_each_time(self):
        # an install whose compartment TLRPS cannot reach (in a camera run: an obstacle it marked where
        # the arm ran into something unseen, kept 600 s) is not sent again at once: a retry_period
        # first, twice that after the next refusal, and so on (a loop of 16 refusals in 120 s before)
        h, cmd = self.repair()
        self.assertEqual((cmd.verb, cmd.compartment), (m.PUT_IN, 'compartment-1-1'))
        self.assertIsNone(h.report(111.0, cmd, m.UNREACHABLE_LOCATION, x=cmd.x, y=cmd.y))
        self.assertIsNone(h.tick(140.0), 'not before a retry_period (30 s)')
        again = h.tick(141.5)
        self.assertEqual((again.verb, again.compartment), (m.PUT_IN, 'compartment-1-1'))
        self.assertIsNone(h.report(142.0, again, m.UNREACHABLE_LOCATION, x=again.x, y=again.y))
        self.assertIsNone(h.tick(201.0), 'the second time twice as long')
        third = h.tick(202.5)
        self.assertEqual((third.verb, third.compartment), (m.PUT_IN, 'compartment-1-1'))
        self.assertIsNone(h.report(210.0, third))
        self.assertEqual(h.cpt('compartment-1-1').component, third.object)
        self.assertEqual(h.cpt('compartment-1-1').unreachable, 0, 'an install done: the count starts afresh')
        self.assertEqual(h.errors, [])

    def test_rejected_is_dropped_and_never_loops(self):
        h, cmd = self.repair()
        nxt = h.report(111.0, cmd, m.REJECTED, detail='cylinder-3 is not on the table')
        self.assertEqual(nxt.object, 'cylinder-5')
        self.assertTrue(h.comp('cylinder-3').refused)
        nxt2 = h.report(112.0, nxt, m.REJECTED)
        self.assertIsNone(nxt2)
        self.assertIsNone(h.tick(200.0))

    def test_timeout_warns_and_reissues_once_tlrps_answers(self):
        h = Harness(command_timeout=30.0)
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertIsNone(h.tick(140.0))
        self.assertTrue(any('no report for command %d' % cmd.id in line for line in h.lines))
        self.assertIsNone(h.tick(150.0))
        again = h.update(160.0, [])
        self.assertEqual(again.object, cmd.object)
        self.assertNotEqual(again.id, cmd.id)
        self.assertIsNone(h.tick(161.0))

    def test_a_late_report_clears_the_reissue_and_the_next_command_goes_once(self):
        h = Harness(command_timeout=30.0)
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertIsNone(h.tick(140.0))             # silent: warned
        nxt = h.report(145.0, cmd)                   # but the report comes, late: the deinstall is done
        self.assertEqual(nxt.object, 'cylinder-3')   # the install goes
        self.assertIsNone(h.update(146.0, []))       # an update is no reason to issue it again
        self.assertIsNone(h.tick(147.0))
        self.assertIsNone(h.report(160.0, nxt))
        self.assertEqual(h.csr.compartments['compartment-1-1'].component, 'cylinder-3')

    def test_a_reissue_refused_as_busy_waits_for_the_first_command(self):
        h = Harness(command_timeout=30.0)
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertIsNone(h.tick(140.0))
        again = h.update(141.0, [])                  # TLRPS answers: the command goes again
        self.assertEqual((again.object, again.verb), (cmd.object, cmd.verb))
        # TLRPS is still at the first (a long motion): the second is refused as busy, nothing goes again
        self.assertIsNone(h.report(141.5, again, m.REJECTED, rejection=m.REJECTED_BUSY))
        self.assertIsNone(h.tick(150.0))
        self.assertIsNone(h.update(151.0, []))
        nxt = h.report(155.0, cmd)                   # the first ends: the task is done
        self.assertEqual(nxt.object, 'cylinder-3')
        self.assertEqual(h.errors, [])

    def test_a_reissue_that_is_carried_out_ends_the_task_and_the_first_report_is_ignored(self):
        h = Harness(command_timeout=30.0)
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertIsNone(h.tick(140.0))
        again = h.update(141.0, [])                  # the first was lost: the second is carried out
        nxt = h.report(150.0, again)
        self.assertEqual(nxt.object, 'cylinder-3')
        self.assertIsNone(h.report(151.0, cmd, m.REJECTED, rejection=m.REJECTED_BUSY))  # stale: ignored
        self.assertTrue(any('superseded' in line for line in h.lines))
        self.assertEqual(h.errors, [])
        done = h.report(160.0, nxt)
        self.assertIsNone(done)
        self.assertEqual(h.csr.compartments['compartment-1-1'].component, 'cylinder-3')


class TestBadInput(unittest.TestCase):

    def snapshot(self, h):
        return ([(c.id, c.status, c.location, c.x, c.y, c.task) for c in h.csr.components.values()],
                [(t.id, t.kind, t.status, t.new_component) for t in h.csr.agenda],
                [(c.id, c.component, c.reserved) for c in h.csr.compartments.values()])

    def test_each_bad_change_is_logged_and_changes_nothing(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        before = self.snapshot(h)
        bad = [
            (m.Change(m.MOVE, 'cylinder-99', '', 0.1, 0.2, 0.0), 'unknown object cylinder-99'),
            (m.Change(m.DELETE, 'box-42'), 'unknown object box-42'),
            (add('cylinder-3', 0.07, 0.21), 'duplicate Add of cylinder-3'),
            (m.Change(m.ADD, 'sphere-1', 'sphere', 0.1, 0.2, 0.0), "Add of 'sphere-1'"),
            (m.Change(m.MOVE, 'cylinder-3', '', float('nan'), 0.2, 0.0), 'non-finite pose'),
            (m.Change(m.MOVE, 'cylinder-3', '', 0.1, float('inf'), 0.0), 'non-finite pose'),
            (m.Change(m.FAIL, 'cylinder-3'), 'Fail of cylinder-3'),
            (m.Change(m.FAIL, 'compartment-9-9'), 'Fail of compartment-9-9'),
            (m.Change(7, 'cylinder-3'), 'unknown change kind'),
        ]
        for change, words in bad:
            del h.errors[:]
            self.assertIsNone(h.update(h.t + 1.0, [change]))
            self.assertEqual(len(h.errors), 1, (change, h.errors))
            self.assertIn(words, h.errors[0])
            self.assertEqual(self.snapshot(h), before, change)

    def test_report_for_unknown_command(self):
        h = Harness()
        h.initial()
        before = self.snapshot(h)
        h.csr.process_report(m.Report(4242, m.DONE, 'cylinder-1'))
        self.assertIn('unknown command 4242', h.errors[0])
        self.assertEqual(self.snapshot(h), before)

    def test_a_report_that_names_another_object_is_not_the_report_of_csrs_command(self):
        # a user's command reusing the id of CSR's command in flight: its report (REJECTED, busy) names
        # the user's object; CSR keeps waiting for its own, and takes it when it comes
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1')])
        self.assertIsNotNone(cmd)
        before = self.snapshot(h)
        h.csr.process_report(m.Report(cmd.id, m.REJECTED, 'box-3', stamp=101.0, rejection=m.REJECTED_BUSY))
        self.assertIn('not its report', h.errors[-1])
        self.assertEqual(self.snapshot(h), before)
        self.assertIn(cmd.id, h.csr.commands)
        h.report(120.0, cmd)
        self.assertNotIn(cmd.id, h.csr.commands)
        self.assertEqual(len(h.errors), 1, h.errors)

    def test_nothing_is_lost(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        cmd = h.update(100.0, [m.Change(m.FAIL, 'compartment-1-1'), m.Change(m.DELETE, 'box-3')])
        h.report(101.0, cmd)
        ids = [c for c, _, _ in h.csr.accounted()]
        self.assertEqual(len(ids), 10)   # 9 installed and one spare, none forgotten
        self.assertIn(('box-3', 'removed', 'table'), h.csr.accounted())


class TestDeterminismAndFullUpdates(unittest.TestCase):

    def run_once(self):
        h = Harness()
        out = [h.initial(extra=[add('cylinder-3', 0.05, 0.21), add('box-5', 0.10, 0.21)])]
        out.append(h.update(100.0, [m.Change(m.FAIL, 'compartment-1-2'), m.Change(m.FAIL, 'compartment-2-3')]))
        for t in range(101, 110):
            if out[-1] is not None:
                out.append(h.report(float(t), out[-1]))
        return [(c.id, c.verb, c.object, c.compartment, c.x, c.y) if c else None for c in out], h.lines

    def test_same_inputs_same_commands(self):
        a, lines_a = self.run_once()
        b, lines_b = self.run_once()
        self.assertEqual(a, b)
        self.assertEqual(lines_a, lines_b)
        self.assertGreater(len([c for c in a if c]), 3)

    def test_full_update_deletes_what_it_does_not_list_and_moves_what_it_does(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        changes = [m.Change(m.ADD, 'workcell', 'workcell', WORKCELL.x, WORKCELL.y, 0.0),
                   add_in('cylinder-1', 'compartment-1-1'), add('cylinder-3', 0.06, 0.22)]
        changes += [add_in(c, cid) for c, cid in FILLERS]
        h.update(10.0, changes, full=True)
        self.assertEqual(h.errors, [])
        self.assertEqual(h.comp('cylinder-2').status, 'removed')
        self.assertAlmostEqual(h.comp('cylinder-3').x, 0.06)
        self.assertTrue(any(t.kind == ag.AWAIT_COMPONENT and t.compartment == 'compartment-2-3'
                            for t in h.csr.agenda) or h.csr.active is not None)

    def test_a_periodic_full_update_that_changes_nothing_changes_nothing(self):
        # TLRPS's full update every ~full_update_period: the same objects where CSR has them
        h = Harness()
        extra = [add('cylinder-3', 0.05, 0.21)]
        h.initial(extra=extra)
        before = TestBadInput.snapshot(None, h)
        for t in (60.0, 120.0, 180.0):
            changes = [m.Change(m.ADD, 'workcell', 'workcell', WORKCELL.x, WORKCELL.y, 0.0)]
            changes += [add_in(c, cid) for c, cid in (('cylinder-1', 'compartment-1-1'), ('cylinder-2', 'compartment-2-3'))]
            changes += [add_in(c, cid) for c, cid in FILLERS] + extra
            self.assertIsNone(h.update(t, changes, full=True))
        self.assertEqual(h.errors, [])
        self.assertEqual(TestBadInput.snapshot(None, h), before)


class TestRevision(unittest.TestCase):

    def test_revision_moves_with_inputs_and_decisions_only(self):
        h = Harness()
        h.initial()
        r = h.csr.revision
        h.tick(1.0)
        self.assertEqual(h.csr.revision, r)          # nothing happened
        h.update(2.0, [move('cylinder-1', *at('compartment-1-1'))])
        self.assertGreater(h.csr.revision, r)
        r = h.csr.revision
        h.tick(TYPES['cylinder'].replace_after + 1.0)   # a routine-replace test came due
        self.assertGreater(h.csr.revision, r)


class TestAgenda(unittest.TestCase):

    def test_pairwise_order(self):
        a = ag.Agenda()
        t1 = ag.Task(1, ag.ROUTINE_REPLACE, ag.NORMAL, 5.0, resource_measure=0.5)
        t2 = ag.Task(2, ag.AWAIT_COMPONENT, ag.ASAP, 9.0, resource_measure=0.5)
        t3 = ag.Task(3, ag.AWAIT_COMPONENT, ag.ASAP, 9.0, resource_measure=1.0)
        t4 = ag.Task(4, ag.AWAIT_COMPONENT, ag.ASAP, 1.0, resource_measure=0.5)
        t5 = ag.Task(5, ag.MOVE_COMPONENT, ag.NOW, 20.0)
        t6 = ag.Task(6, ag.INSTALL_COMPONENT, ag.NORMAL, 30.0)
        t6.status = ag.EXECUTABLE
        for t in (t1, t2, t3, t4, t5, t6):
            a.add(t)
        self.assertEqual([t.id for t in a], [6, 5, 3, 4, 2, 1])
        a.set_status(t1, ag.EXECUTABLE)
        self.assertEqual([t.id for t in a], [1, 6, 5, 3, 4, 2])   # both executable: the older first
        a.remove(t1)
        self.assertEqual([t.id for t in a][0], 6)

    def test_timers_pop_in_due_order(self):
        a = ag.Agenda()
        for i, due in enumerate((50.0, 10.0, 30.0), 1):
            a.add(ag.Task(i, ag.ROUTINE_REPLACE, ag.NORMAL, 0.0, due=due))
        self.assertEqual([t.id for t in a.due(35.0)], [2, 3])
        self.assertEqual([t.id for t in a.due(100.0)], [1])


if __name__ == '__main__':
    unittest.main()
