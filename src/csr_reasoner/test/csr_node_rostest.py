#!/usr/bin/python3
"""A scripted TLRPS stand-in: it sends updates and reports and checks the commands csr_node issues."""
import math
import queue
import subprocess
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock, Log
from workcell_msgs.msg import Agenda, ObjectChange, TaskCommand, TaskReport, WorkcellState, WorldUpdate

from workcell_description import config

TYPES = config.load_component_types(config.package_config_dir() + '/component_types.yaml')
WORKCELL = config.load_workcell(config.package_config_dir() + '/workcell.yaml', TYPES)
FILLERS = [('box-1', 'compartment-1-2'), ('box-2', 'compartment-1-3'), ('triangle-1', 'compartment-2-1'),
           ('triangle-2', 'compartment-2-2'), ('box-3', 'compartment-3-1'), ('triangle-3', 'compartment-3-2'),
           ('triangle-4', 'compartment-3-3')]


def change(kind, obj, x=0.0, y=0.0, type_name=None):
    return ObjectChange(kind=kind, object=obj, type=type_name if type_name is not None else
                        (obj.rsplit('-', 1)[0] if kind == ObjectChange.ADD else ''), x=x, y=y, theta=0.0)


def add_in(obj, cid):
    c = WORKCELL.compartment(cid)
    return change(ObjectChange.ADD, obj, c.x, c.y)


class TestCsrNode(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('tlrps_stand_in')
        cls.clock = rospy.Publisher('/clock', Clock, queue_size=1, latch=True)
        cls.set_clock(1.0)
        cls.commands = queue.Queue()
        cls.workcell = None
        subs = [rospy.Subscriber('/tlrps/command', TaskCommand, cls.commands.put),
                rospy.Subscriber('/csr/workcell', WorkcellState, lambda msg: setattr(cls, 'workcell', msg))]
        cls.log_lines = []
        subs.append(rospy.Subscriber('/rosout', Log, lambda msg: cls.log_lines.append(msg.msg)))
        cls.update_pub = rospy.Publisher('/tlrps/update', WorldUpdate, queue_size=10)
        cls.report_pub = rospy.Publisher('/tlrps/report', TaskReport, queue_size=10)
        # both directions connected before the first message, or it may be lost
        endpoints = subs + [cls.update_pub, cls.report_pub]
        deadline = time.time() + 30.0
        while time.time() < deadline and any(e.get_num_connections() == 0 for e in endpoints):
            time.sleep(0.1)
        cls.seq = 0

    @classmethod
    def set_clock(cls, t):
        cls.now = t
        cls.clock.publish(Clock(clock=rospy.Time.from_sec(t)))
        # /clock and the other topics are not ordered: let the node see the new time first, since
        # it stamps installs (and so replace-times) with its own clock
        time.sleep(0.3)

    def update(self, t, changes, full=False):
        self.set_clock(t)
        msg = WorldUpdate(full=full, changes=changes)
        msg.header.stamp = rospy.Time.from_sec(t)
        msg.header.seq = self.seq
        self.seq += 1
        self.update_pub.publish(msg)

    def report(self, t, cmd, outcome=TaskReport.DONE):
        self.set_clock(t)
        self.report_pub.publish(TaskReport(command_id=cmd.id, outcome=outcome, object=cmd.object))

    def expect_command(self, timeout=10.0):
        try:
            return self.commands.get(timeout=timeout)
        except queue.Empty:
            self.fail('csr_node issued no command within %.0f s' % timeout)

    def expect_no_command(self, wait=1.5):
        try:
            cmd = self.commands.get(timeout=wait)
            self.fail('unexpected command %s %s' % (cmd.verb, cmd.object))
        except queue.Empty:
            pass

    def wait_workcell(self, predicate, timeout=10.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            if self.workcell is not None and predicate(self.workcell):
                return self.workcell
            time.sleep(0.05)
        self.fail('/csr/workcell never showed the expected state')

    def test_figure_3_and_bad_input(self):
        # the initial full update: compartment-2-3 empty, cylinder-2 a spare on the table
        changes = [change(ObjectChange.ADD, 'workcell', WORKCELL.x, WORKCELL.y, 'workcell'),
                   add_in('cylinder-1', 'compartment-1-1'), change(ObjectChange.ADD, 'cylinder-2', 0.05, 0.21)]
        changes += [add_in(c, cid) for c, cid in FILLERS]
        self.update(1.0, changes, full=True)
        cmd = self.expect_command()
        self.assertEqual((cmd.source, cmd.verb, cmd.object, cmd.compartment),
                         ('csr', TaskCommand.PUT_IN, 'cylinder-2', 'compartment-2-3'))
        self.report(50.0, cmd)
        self.update(60.0, [change(ObjectChange.ADD, 'cylinder-4', 0.05, 0.21),
                           change(ObjectChange.ADD, 'cylinder-3', 0.10, 0.21)])
        self.expect_no_command()

        # bad input: logged, ignored, no command, the node keeps running
        self.update(70.0, [change(ObjectChange.MOVE, 'cylinder-99', 0.1, 0.2),
                           ObjectChange(kind=ObjectChange.MOVE, object='cylinder-3', x=float('nan'), y=0.2),
                           change(ObjectChange.ADD, 'cylinder-3', 0.2, 0.2),
                           change(ObjectChange.FAIL, 'cylinder-4')])
        self.report_pub.publish(TaskReport(command_id=999, outcome=TaskReport.DONE, object='box-1'))
        self.expect_no_command()
        state = self.wait_workcell(lambda w: any(c.id == 'cylinder-3' for c in w.components))
        c3 = [c for c in state.components if c.id == 'cylinder-3'][0]
        self.assertTrue(math.isfinite(c3.x))
        self.assertAlmostEqual(c3.x, 0.10)

        # Figure 3 (a): compartment-1-1's routine-replace comes due at 480 s
        self.set_clock(481.0)
        cmd = self.expect_command()
        self.assertEqual((cmd.verb, cmd.object), (TaskCommand.PUT_AT, 'cylinder-1'))
        # (b) cylinder-4, reserved for compartment-1-1, disappears during the deinstall
        self.update(490.0, [change(ObjectChange.DELETE, 'cylinder-4')])
        # topics are not ordered against each other: report only once CSR has seen the Delete
        self.wait_workcell(lambda w: any(c.id == 'cylinder-4' and c.status == 'removed' for c in w.components))
        self.report(500.0, cmd)
        # (c) the await-component usurps cylinder-3 and installs it
        cmd = self.expect_command()
        self.assertEqual((cmd.verb, cmd.object, cmd.compartment),
                         (TaskCommand.PUT_IN, 'cylinder-3', 'compartment-1-1'))
        self.report(520.0, cmd)
        state = self.wait_workcell(lambda w: any(c.id == 'compartment-1-1' and c.component == 'cylinder-3'
                                                 for c in w.compartments))
        self.assertEqual(len(state.components), 11)   # nothing lost: cylinder-4 is kept, as removed
        # the decisions are logged, one line each
        deadline = time.time() + 10.0
        while time.time() < deadline and not any('usurps cylinder-3' in line for line in self.log_lines):
            time.sleep(0.05)
        self.assertTrue(any('usurps cylinder-3' in line for line in self.log_lines))
        self.assertTrue(any('unknown command 999' in line for line in self.log_lines))
        agenda = rospy.wait_for_message('/csr/agenda', Agenda, timeout=10.0)
        self.assertTrue(any(t.kind == 'routine-replace' and t.compartment == 'compartment-2-3'
                            for t in agenda.tasks))

        # an outsider (a node that is not TLRPS) deletes an installed component: refused with a warning,
        # CSR's belief unchanged
        outsider = ('import rospy, time\n'
                    'from workcell_msgs.msg import ObjectChange, WorldUpdate\n'
                    'rospy.init_node("outsider")\n'
                    'p = rospy.Publisher("/tlrps/update", WorldUpdate, queue_size=1, latch=True)\n'
                    'time.sleep(1.5)\n'
                    'm = WorldUpdate(changes=[ObjectChange(kind=ObjectChange.DELETE, object="cylinder-3")])\n'
                    'm.header.stamp = rospy.Time.from_sec(530.0)\n'
                    'p.publish(m)\n'
                    'time.sleep(1.5)\n')
        subprocess.run(['/usr/bin/python3', '-c', outsider], timeout=60, check=True)
        deadline = time.time() + 10.0
        while time.time() < deadline and not any('/outsider refused' in line for line in self.log_lines):
            time.sleep(0.05)
        self.assertTrue(any('/outsider refused' in line for line in self.log_lines), 'no warning of the outsider')
        state = rospy.wait_for_message('/csr/workcell', WorkcellState, timeout=10.0)
        self.assertTrue(any(c.id == 'compartment-1-1' and c.component == 'cylinder-3' for c in state.compartments),
                        'the outsider\'s Delete was believed')


if __name__ == '__main__':
    rostest.rosrun('csr_reasoner', 'csr_node', TestCsrNode)
