#!/usr/bin/python3
"""The seams between CSR and TLRPS, end to end with the real nodes (arm_sim, truth_vision over LCM,
tlrps_node, the agents; csr_node started by this test, so that it can kill it):

  A. three routine replacements due at once with one spare: exactly one working box is taken out,
     with exactly that spare, no Fail and no immediate-repair; the other two keep working;
  B. a person takes a working triangle away: no Fail, the compartment is refilled with the spare;
  C. a user takes control of TLRPS: CSR issues nothing (a break meanwhile waits), the user's command
     is carried out; control back, CSR repairs the break;
  D. csr_node killed (SIGKILL) and started again: it resynchronises from TLRPS's full update and
     repairs the next break.
Every command gets exactly one report, and no component is lost."""
import os
import signal
import subprocess
import time
import unittest

import rospy
import rostest
from std_msgs.msg import String
from workcell_msgs.msg import Agenda, ObjectChange, SimState, TaskCommand, TaskReport, WorkcellState, WorldUpdate
from workcell_msgs.srv import ObjectCommand, SetControl, SpawnObject

SCENARIO = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'config', 'seams.yaml')


class Seen(object):
    def __init__(self):
        self.commands, self.reports, self.fails, self.repairs, self.fulls = [], [], [], [], 0
        self.objects = None
        rospy.Subscriber('/tlrps/command', TaskCommand, self.commands.append)
        rospy.Subscriber('/tlrps/report', TaskReport, self.reports.append)
        rospy.Subscriber('/tlrps/update', WorldUpdate, self.on_update)
        rospy.Subscriber('/csr/agenda', Agenda, self.on_agenda)
        rospy.Subscriber('/sim/objects', SimState, lambda m: setattr(self, 'objects', m))
        self.control = None
        rospy.Subscriber('/tlrps/control', String, lambda m: setattr(self, 'control', m.data))

    def on_update(self, msg):
        if msg.full:
            self.fulls += 1
            return
        self.fails += [c.object for c in msg.changes if c.kind == ObjectChange.FAIL]

    def on_agenda(self, msg):
        self.repairs += [t.compartment for t in msg.tasks if t.kind == 'immediate-repair']

    def truth(self, oid):
        for o in (self.objects.objects if self.objects else []):
            if o.id == oid:
                return o
        return None

    def installed(self, cpt):
        """The operating component the ground truth has in that compartment, or None."""
        for o in (self.objects.objects if self.objects else []):
            if o.compartment == cpt and not o.failed and not o.held:
                return o.id
        return None

    def idle(self):
        """Every command CSR or the user sent has its report."""
        answered = set(r.command_id for r in self.reports)
        return all(c.id in answered for c in self.commands)


def wait(predicate, timeout, what):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.2)
    raise AssertionError('timed out (%.0f s) waiting for %s' % (timeout, what))


def start_csr():
    # its output is kept (ROS_HOME/seams_csr.log, appended to by the restarted one): a failure here is a
    # decision of CSR's, and its log says which
    log = open(os.path.join(os.environ.get('ROS_HOME', '/tmp'), 'seams_csr.log'), 'a')
    return subprocess.Popen(['rosrun', 'csr_reasoner', 'csr_node', '__name:=csr', '_scenario_file:=' + SCENARIO],
                            stdout=log, stderr=subprocess.STDOUT)


class TestSeams(unittest.TestCase):

    def test_the_loop_keeps_compartments_operating(self):
        rospy.init_node('seams_test')
        seen = Seen()
        rospy.wait_for_service('/tlrps/set_control', timeout=60.0)
        set_control = rospy.ServiceProxy('/tlrps/set_control', SetControl)
        brk = rospy.ServiceProxy('/sim/break', ObjectCommand)
        spawn = rospy.ServiceProxy('/sim/spawn', SpawnObject)
        user = rospy.Publisher('/tlrps/command', TaskCommand, queue_size=10)
        csr = start_csr()
        try:
            # A: one spare for three boxes due at 40 s
            wait(lambda: seen.installed('compartment-1-2') and rospy.Time.now().to_sec() > 30.0, 60.0, 'the start')
            boxes = {'compartment-1-2': 'box-1', 'compartment-1-3': 'box-2', 'compartment-3-1': 'box-3'}
            wait(lambda: any(seen.installed(c) == 'box-4' for c in boxes), 120.0, 'box-4 installed')
            wait(lambda: rospy.Time.now().to_sec() > 100.0 and seen.idle(), 60.0, 'quiet after the replacement')
            # TLRPS names what it sees in its own order (its ids are not the plant's): count CSR's
            # deinstalls (a put-at of an installed component), not the plant's names
            taken = [c.object for c in seen.commands if c.verb == TaskCommand.PUT_AT]
            self.assertEqual(len(taken), 1, 'exactly one working box taken out: %s' % taken)
            self.assertEqual([c.verb for c in seen.commands], [TaskCommand.PUT_AT, TaskCommand.PUT_IN],
                             'one deinstall and one install: %s' % [(c.verb, c.object, c.compartment)
                                                                    for c in seen.commands])
            kept = [c for c in boxes if seen.installed(c) == boxes[c]]
            self.assertEqual(len(kept), 2, 'the other two keep working: %s' % [(c, seen.installed(c)) for c in boxes])
            self.assertEqual(seen.fails, [], 'no Fail for a routine replacement')
            self.assertEqual(seen.repairs, [], 'no immediate-repair')

            # B: a person takes triangle-1 (working) out of compartment-2-1 at 120 s
            wait(lambda: seen.truth('triangle-1') is None, 120.0, 'triangle-1 taken away')
            wait(lambda: seen.installed('compartment-2-1') == 'triangle-4', 120.0, 'compartment-2-1 refilled')
            self.assertEqual(seen.fails, [], 'taking a working component away is no Fail')
            self.assertEqual(seen.repairs, [])

            # C: handover to a user and back
            wait(seen.idle, 60.0, 'TLRPS idle')
            self.assertTrue(set_control('user').ok)
            wait(lambda: seen.control == 'user', 10.0, '/tlrps/control says user')
            csr_before = len([c for c in seen.commands if c.source == 'csr'])
            self.assertTrue(brk('cylinder-1').ok)
            cylinder4 = seen.truth('cylinder-4')
            cmd = TaskCommand(id=1000, source='user', verb=TaskCommand.PUT_AT, object='', x=0.17, y=0.24)
            # the user's command names TLRPS's id of cylinder-4: the object TLRPS has nearest to it
            wait(lambda: seen.idle(), 10.0, 'idle')
            cmd.object = self.tlrps_id_near(cylinder4.x, cylinder4.y, 'cylinder')
            user.publish(cmd)
            wait(lambda: any(r.command_id == 1000 for r in seen.reports), 120.0, "the user's report")
            report = [r for r in seen.reports if r.command_id == 1000][0]
            self.assertEqual(report.outcome, TaskReport.DONE, report.detail)
            time.sleep(3.0)
            self.assertEqual(len([c for c in seen.commands if c.source == 'csr']), csr_before,
                             'CSR issued nothing while the user was in control')
            self.assertTrue(set_control('csr').ok)
            wait(lambda: seen.installed('compartment-1-1') == 'cylinder-4', 180.0, 'compartment-1-1 repaired after')

            # D: kill -9 of csr_node, started again: it resynchronises and repairs the next break
            wait(seen.idle, 60.0, 'TLRPS idle')
            fulls = seen.fulls
            csr.send_signal(signal.SIGKILL)
            csr.wait()
            res = spawn(type='cylinder', x=0.05, y=0.24, theta=0.0)
            self.assertTrue(res.ok, res.detail)
            self.assertTrue(brk('cylinder-2').ok)
            csr = start_csr()
            wait(lambda: seen.fulls > fulls, 60.0, 'a full update for the new csr_node')
            wait(lambda: seen.installed('compartment-2-2') == res.id, 180.0, 'compartment-2-2 repaired by the new CSR')
        finally:
            csr.send_signal(signal.SIGINT)
            csr.wait()

        # every command one report (the new csr_node numbers its commands afresh: count, not match); nothing lost
        wait(lambda: len(seen.reports) >= len(seen.commands), 30.0, 'the last report')
        self.assertEqual(len(seen.reports), len(seen.commands), 'one report per command')
        rejected = [(r.command_id, r.detail) for r in seen.reports if r.outcome == TaskReport.REJECTED]
        self.assertEqual(rejected, [], 'no command refused')
        ids = sorted(o.id for o in seen.objects.objects)
        self.assertEqual(len(ids), 12, 'twelve components, the spawned one in, triangle-1 out: %s' % ids)

    def tlrps_id_near(self, x, y, type_name):
        msg = rospy.wait_for_message('/csr/workcell', WorkcellState, timeout=20.0)
        best = min((c for c in msg.components if c.type == type_name and c.status != 'removed'),
                   key=lambda c: (c.x - x) ** 2 + (c.y - y) ** 2)
        return best.id


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'seams', TestSeams)
