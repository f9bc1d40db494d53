#!/usr/bin/python3
"""The real tlrps_node against the real arm_sim, its world model fed over LCM by truth_vision: each verb
end to end, bad commands refused with nothing moved, unreachable targets, a grasp of a moved object, an
object put into the path during a move, control modes, the full update for a new subscriber, one
report per command under a burst, and a node speaking as CSR that is not it."""
import math
import subprocess
import threading
import time
import unittest

import rospy
import rostest

from workcell_description.ros_testing import Latest
from sensor_msgs.msg import JointState
from visualization_msgs.msg import MarkerArray
from workcell_msgs.msg import ArmStatus, SimState, TaskCommand, TaskReport, WorldUpdate
from workcell_msgs.srv import MoveObject, SetControl, SpawnObject

AXES = ['base_joint', 'shoulder_joint', 'elbow_joint', 'wrist_pitch_joint', 'wrist_roll_joint']


class TlrpsHarness(unittest.TestCase):
    """The real nodes' topics and services, and TLRPS's world model as its updates tell it."""

    @classmethod
    def setUpClass(cls):
        rospy.init_node('tlrps_rostest')
        cls.lock = threading.Lock()
        cls.reports = {}
        cls.updates = []
        cls.model = {}      # TLRPS's objects as its updates tell them: id -> (type, x, y)
        rospy.Subscriber('/tlrps/report', TaskReport, cls.on_report)
        rospy.Subscriber('/tlrps/update', WorldUpdate, cls.on_update)
        cls.cmd = rospy.Publisher('/tlrps/command', TaskCommand, queue_size=5000)  # room for a burst
        cls.objects = Latest('/sim/objects', SimState)
        cls.joints = Latest('/joint_states', JointState)
        cls.status = Latest('/arm/status', ArmStatus)
        cls.markers = Latest('/tlrps/markers', MarkerArray)
        for name in ('/sim/spawn', '/sim/move', '/tlrps/set_control'):
            rospy.wait_for_service(name, timeout=60.0)
        cls.spawn = rospy.ServiceProxy('/sim/spawn', SpawnObject)
        cls.move = rospy.ServiceProxy('/sim/move', MoveObject)
        cls.control = rospy.ServiceProxy('/tlrps/set_control', SetControl)
        deadline = time.time() + 60
        while cls.cmd.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.05)
        cls.next_id = 100
        cls.wait_for(lambda: len(cls.model) >= 10, 'the initial objects in the world model')

    @classmethod
    def on_report(cls, r):
        with cls.lock:
            cls.reports.setdefault(r.command_id, []).append(r)

    @classmethod
    def on_update(cls, u):
        with cls.lock:
            cls.updates.append(u)
            for c in u.changes:
                if c.kind == 0 and c.type != 'workcell':
                    cls.model[c.object] = (c.type, c.x, c.y)
                elif c.kind == 1 and c.object in cls.model:
                    cls.model[c.object] = (cls.model[c.object][0], c.x, c.y)
                elif c.kind == 2:
                    cls.model.pop(c.object, None)

    @classmethod
    def wait_for(cls, predicate, what, timeout=60.0):
        deadline = time.time() + timeout
        while time.time() < deadline:
            with cls.lock:
                if predicate():
                    return
            time.sleep(0.05)
        raise AssertionError('timed out waiting for ' + what)

    def send(self, verb, obj='', compartment='', x=0.0, y=0.0, source='user', wait=True, timeout=150.0,
             during=None):
        type(self).next_id += 1
        m = TaskCommand(id=type(self).next_id, source=source, verb=verb, object=obj, compartment=compartment, x=x, y=y)
        m.header.stamp = rospy.Time.now()
        self.cmd.publish(m)
        if not wait:
            return m.id
        deadline = time.time() + timeout
        while time.time() < deadline:
            if during is not None:
                during()
            with self.lock:
                if m.id in self.reports:
                    break
            time.sleep(0.01)
        with self.lock:
            got = self.reports.get(m.id, [])
        self.assertEqual(len(got), 1, 'exactly one report for command %d' % m.id)
        return got[0]

    def truth(self):
        return dict((o.id, o) for o in self.objects.wait(lambda m: len(m.objects) > 0, what='/sim/objects').objects)

    def model_id_at(self, x, y, kind):
        """TLRPS's id of the object it sees near (x y)."""
        self.wait_for(lambda: any(t == kind and math.hypot(ox - x, oy - y) < 0.01 for t, ox, oy in self.model.values()),
                      '%s at (%.3f, %.3f) in the world model' % (kind, x, y))
        with self.lock:
            return min((math.hypot(ox - x, oy - y), i) for i, (t, ox, oy) in self.model.items() if t == kind)[1]

    def tid(self, plant_id):
        """TLRPS's id of the plant's object: its own ids follow the order it first saw things in."""
        o = self.truth()[plant_id]
        return self.model_id_at(o.x, o.y, o.type)

    def at_home(self):
        home = rospy.get_param('/tlrps/home_joints')
        js = self.joints.wait(lambda m: True, what='joint states')
        q = [js.position[js.name.index(a)] for a in AXES]
        return max(abs(a - b) for a, b in zip(q, home)) < 0.01

    def stack_in_the_way(self, plant_id, stack, where):
        """A `during` for send(): once plant_id is in the hand and its way across planned (TLRPS shows it on
        /tlrps/markers), two boxes stacked under that way, taller than the carried object's bottom."""
        def during():
            if stack or not any(o.id == plant_id and o.held for o in self.objects.msg.objects):
                return
            path = [m for m in (self.markers.msg.markers if self.markers.msg else []) if m.ns == 'planned_path']
            if not path or len(path[0].points) < 10:
                return
            pts = path[0].points
            if math.hypot(pts[-1].x - pts[0].x, pts[-1].y - pts[0].y) < 0.05:
                return  # the lift, not the way across
            # the middle of the way across: the point farthest from both ends (the path may begin with
            # the lift out of the compartment and end with the line down into the other)
            p = max(pts, key=lambda q: min(math.hypot(q.x - pts[0].x, q.y - pts[0].y),
                                           math.hypot(q.x - pts[-1].x, q.y - pts[-1].y)))
            where.append((p.x, p.y))
            for _ in range(2):
                stack.append(self.spawn(type='box', x=p.x, y=p.y, theta=0.0))
        return during


class TestTlrps(TlrpsHarness):

    def test_1_put_at_then_put_in(self):
        box = self.tid('box-2')
        r = self.send(TaskCommand.PUT_AT, box, x=0.10, y=-0.22)
        self.assertEqual(r.outcome, TaskReport.DONE, r.detail)
        self.objects.wait(lambda m: any(o.id == 'box-2' and not o.compartment and math.hypot(o.x - 0.10, o.y + 0.22) < 0.005
                                        for o in m.objects), what='box-2 on the table at (0.10, -0.22)')
        r = self.send(TaskCommand.PUT_IN, box, compartment='compartment-1-3')
        self.assertEqual(r.outcome, TaskReport.DONE, r.detail)
        self.objects.wait(lambda m: any(o.id == 'box-2' and o.compartment == 'compartment-1-3' for o in m.objects),
                          what='box-2 installed again')

    def test_2_bad_commands_are_rejected_and_nothing_moves(self):
        before = sorted((o.id, round(o.x, 4), round(o.y, 4), o.compartment) for o in self.truth().values())
        cyl, tri = self.tid('cylinder-3'), self.tid('triangle-3')
        cases = [
            (dict(verb=TaskCommand.PUT_IN, obj='cylinder-99', compartment='compartment-2-2'), 'unknown object'),
            (dict(verb=TaskCommand.PUT_IN, obj=cyl, compartment='compartment-7-1'), 'unknown compartment'),
            (dict(verb=TaskCommand.PUT_IN, obj=cyl, compartment='compartment-1-1'), 'occupied'),
            (dict(verb=TaskCommand.PUT_IN, obj=cyl, compartment='compartment-1-3'), 'does not accept'),
            (dict(verb=TaskCommand.PUT_AT, obj=cyl, x=float('nan'), y=0.1), 'not finite'),
            (dict(verb=TaskCommand.PUT_AT, obj=cyl, x=2.0, y=0.1), 'off the table'),
            (dict(verb=TaskCommand.PUT_DOWN, x=0.1, y=0.2), 'nothing held'),
            (dict(verb=9, obj=cyl), 'unknown verb'),
            (dict(verb=TaskCommand.PUT_AT, obj=cyl, x=0.1, y=-0.2, source='csr'), 'under user control'),
        ]
        for kw, says in cases:
            r = self.send(**kw)
            self.assertEqual(r.outcome, TaskReport.REJECTED, says)
            self.assertIn(says, r.detail)
        # busy: the second of two commands sent at once
        first = self.send(TaskCommand.PUT_AT, tri, x=0.05, y=-0.25, wait=False)
        second = self.send(TaskCommand.PUT_AT, cyl, x=0.0, y=-0.25)
        self.assertEqual(second.outcome, TaskReport.REJECTED)
        self.assertIn('busy with command %d' % first, second.detail)
        after = sorted((o.id, round(o.x, 4), round(o.y, 4), o.compartment) for o in self.truth().values()
                       if o.id != 'triangle-3')
        self.assertEqual([b for b in before if b[0] != 'triangle-3'], after, 'nothing else moved')
        self.wait_for(lambda: first in self.reports, 'the first command\'s report', timeout=150)
        self.assertEqual(self.reports[first][0].outcome, TaskReport.DONE, self.reports[first][0].detail)

    def test_3_unreachable_targets_are_reported_before_any_motion(self):
        res = self.spawn(type='cylinder', x=0.45, y=0.05, theta=0.0)
        self.assertTrue(res.ok, res.detail)
        far = self.model_id_at(0.45, 0.05, 'cylinder')
        moves = self.status.wait(lambda m: True, what='arm status').trajectories
        r = self.send(TaskCommand.PUT_IN, far, compartment='compartment-2-2')
        self.assertEqual(r.outcome, TaskReport.UNREACHABLE_OBJECT, r.detail)
        r = self.send(TaskCommand.PUT_AT, self.tid('cylinder-3'), x=0.45, y=0.30)
        self.assertEqual(r.outcome, TaskReport.UNREACHABLE_LOCATION, r.detail)
        self.assertAlmostEqual(r.x, 0.45)
        self.assertAlmostEqual(r.y, 0.30)
        time.sleep(0.5)
        self.assertEqual(self.status.msg.trajectories, moves, 'no motion')

    def test_4_a_grasp_of_an_object_that_was_moved_fails(self):
        cyl = self.tid('cylinder-3')
        moved = []

        def during():
            # once TLRPS has chosen its grasp, the cylinder is taken away (while the hand is far: nobody
            # reaches into a working gripper, and arm_sim refuses that)
            if not moved:
                res = self.move(id='cylinder-3', x=0.02, y=0.26, theta=0.0)
                moved.append(res.ok)
        r = self.send(TaskCommand.PUT_IN, cyl, compartment='compartment-2-2', during=during)
        self.assertEqual(moved, [True])
        self.assertEqual(r.outcome, TaskReport.FAILED_GRASP, r.detail)
        self.assertFalse(self.truth()['cylinder-3'].held)
        self.assertFalse(self.status.msg.force_switch)

    def test_5_an_object_put_into_the_path_is_a_collision_and_the_arm_goes_home(self):
        truth = self.truth()
        src = truth['box-4']
        stack, where = [], []
        during = self.stack_in_the_way('box-4', stack, where)
        box = self.tid('box-4')
        r = self.send(TaskCommand.PUT_IN, box, compartment='compartment-2-2', during=during)
        self.assertEqual(len(stack), 2)
        self.assertTrue(all(s.ok for s in stack), [s.detail for s in stack])
        self.assertEqual(r.outcome, TaskReport.COLLISION, r.detail)
        self.assertEqual(r.object, box)
        with self.lock:
            in_path = self.model.get(r.object_in_path)
        self.assertIsNotNone(in_path, 'object_in_path %r is one TLRPS knows' % r.object_in_path)
        self.assertLess(math.hypot(in_path[1] - where[0][0], in_path[2] - where[0][1]), 0.01, 'one of the stacked boxes')
        self.assertTrue(self.at_home(), 'the arm ends in the safe pose: ' + r.detail)
        box = self.truth()['box-4']
        self.assertFalse(box.held)
        self.assertLess(math.hypot(box.x - src.x, box.y - src.y), 0.005, 'put back where it was picked up')

    def test_6_control_modes(self):
        res = self.control('csr')
        self.assertTrue(res.ok, res.detail)
        tri = self.tid('triangle-3')
        r = self.send(TaskCommand.PUT_AT, tri, x=0.1, y=-0.2, source='user')
        self.assertEqual(r.outcome, TaskReport.REJECTED)
        self.assertIn('under csr control', r.detail)
        self.assertFalse(self.control('robot').ok)
        r = self.send(TaskCommand.PUT_AT, tri, x=0.12, y=-0.26, source='csr')
        self.assertEqual(r.outcome, TaskReport.DONE, r.detail)
        self.assertTrue(self.control('user').ok)

    def test_7_a_new_subscriber_gets_a_full_update(self):
        # a node of its own: a second subscription in this process would share the first's connection
        probe = ('import rospy, sys\n'
                 'from workcell_msgs.msg import WorldUpdate\n'
                 'rospy.init_node("update_probe", anonymous=True)\n'
                 'm = rospy.wait_for_message("/tlrps/update", WorldUpdate, timeout=30)\n'
                 'print(int(m.full), " ".join(c.object for c in m.changes))\n')
        out = subprocess.run(['/usr/bin/python3', '-c', probe], capture_output=True, text=True, timeout=60).stdout
        full, _, names = out.strip().partition(' ')
        self.assertEqual(full, '1', 'the first update a new subscriber gets is full: %r' % out)
        self.assertIn('workcell', names.split())
        with self.lock:
            known = set(self.model)
        self.assertEqual(set(names.split()) - {'workcell'}, known, 'every object TLRPS has told of')
        with self.lock:
            seqs = [u.header.seq for u in self.updates]
        self.assertEqual(seqs, list(range(seqs[0], seqs[0] + len(seqs))), 'seq increases by one per update')

    def burst(self, n, first_id):
        ids = list(range(first_id, first_id + n))
        for i in ids:
            self.cmd.publish(TaskCommand(id=i, source='user', verb=TaskCommand.PUT_IN, object='cylinder-99',
                                         compartment='compartment-2-2'))
        return ids

    def test_8_a_burst_of_commands_gets_one_report_each(self):
        # idle: 1000 bad commands as fast as they go out
        ids = self.burst(1000, 20000)
        self.wait_for(lambda: all(i in self.reports for i in ids), 'a report for each of 1000 commands', timeout=120)
        # busy: a real command under way, then 1000 more
        tri = self.tid('triangle-3')
        under_way = self.send(TaskCommand.PUT_AT, tri, x=0.15, y=-0.25, wait=False)
        self.wait_for(lambda: any(o.held for o in self.objects.msg.objects), 'the arm at work', timeout=120)
        busy = self.burst(1000, 30000)
        self.wait_for(lambda: all(i in self.reports for i in busy), 'a report for each of 1000 more', timeout=120)
        self.wait_for(lambda: under_way in self.reports, 'the report of the command under way', timeout=150)
        with self.lock:
            for i in ids + busy:
                self.assertEqual(len(self.reports[i]), 1, 'exactly one report for command %d' % i)
                self.assertEqual(self.reports[i][0].outcome, TaskReport.REJECTED)
                self.assertEqual(self.reports[i][0].source, 'user')
                self.assertEqual(self.reports[i][0].object, 'cylinder-99')
            # one report for the command under way too (how it ends depends on what earlier tests left)
            self.assertEqual(len(self.reports[under_way]), 1)
            self.assertEqual(self.reports[under_way][0].source, 'user')

    def test_9_a_node_that_is_not_csr_cannot_speak_as_csr(self):
        self.assertTrue(self.control('csr').ok)
        try:
            impostor = ('import rospy, time\n'
                        'from workcell_msgs.msg import TaskCommand\n'
                        'rospy.init_node("impostor")\n'
                        'p = rospy.Publisher("/tlrps/command", TaskCommand, queue_size=1, latch=True)\n'
                        'p.publish(TaskCommand(id=777, source="csr", verb=TaskCommand.PUT_AT, object="%s", x=0.1, y=-0.2))\n'
                        'time.sleep(3.0)\n' % self.tid('cylinder-3'))
            before = sorted((o.id, round(o.x, 4), round(o.y, 4)) for o in self.truth().values())
            subprocess.run(['/usr/bin/python3', '-c', impostor], timeout=60, check=True)
            self.wait_for(lambda: 777 in self.reports, 'the report of the impostor\'s command')
            r = self.reports[777][0]
            self.assertEqual(r.outcome, TaskReport.REJECTED)
            self.assertIn('only /tlrps_against_arm_sim sends', r.detail)
            self.assertEqual(r.source, 'csr')
            self.assertEqual(before, sorted((o.id, round(o.x, 4), round(o.y, 4)) for o in self.truth().values()))
        finally:
            self.assertTrue(self.control('user').ok)


if __name__ == '__main__':
    rostest.rosrun('tlrps_control', 'tlrps_against_arm_sim', TestTlrps)
