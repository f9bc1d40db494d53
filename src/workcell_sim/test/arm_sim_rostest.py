#!/usr/bin/python3
"""The real arm_sim: spawn, move, break and remove through /sim/ services; health and ground truth
follow; bad calls are refused with a reason and change nothing; the arm follows a trajectory."""
import math
import time
import unittest

import rospy
import rostest

from workcell_description.ros_testing import Latest
from sensor_msgs.msg import JointState
from std_msgs.msg import Float64
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
from workcell_msgs.msg import ArmStatus, SimState, WorkcellHealth
from workcell_msgs.srv import MoveObject, ObjectCommand, SpawnObject

AXES = ['base_joint', 'shoulder_joint', 'elbow_joint', 'wrist_pitch_joint', 'wrist_roll_joint']


class TestArmSim(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('arm_sim_rostest')
        for name in ('/sim/spawn', '/sim/move', '/sim/remove', '/sim/break'):
            rospy.wait_for_service(name, timeout=30.0)
        cls.spawn = rospy.ServiceProxy('/sim/spawn', SpawnObject)
        cls.move = rospy.ServiceProxy('/sim/move', MoveObject)
        cls.remove = rospy.ServiceProxy('/sim/remove', ObjectCommand)
        cls.brk = rospy.ServiceProxy('/sim/break', ObjectCommand)
        cls.objects = Latest('/sim/objects', SimState)
        cls.health = Latest('/workcell/health', WorkcellHealth)
        cls.joints = Latest('/joint_states', JointState)
        cls.status = Latest('/arm/status', ArmStatus)
        cls.traj = rospy.Publisher('/arm/trajectory', JointTrajectory, queue_size=1)
        cls.gripper = rospy.Publisher('/arm/gripper', Float64, queue_size=1)

    def by_id(self):
        return dict((o.id, o) for o in self.objects.wait(lambda m: len(m.objects) > 0, what='/sim/objects').objects)

    def operating(self, cid):
        h = self.health.msg
        return h is not None and cid in h.compartments and h.operating[list(h.compartments).index(cid)]

    def test_1_initial_scenario(self):
        objs = self.by_id()
        self.assertEqual(len(objs), 10)
        self.assertEqual(objs['cylinder-1'].compartment, 'compartment-1-1')
        self.assertAlmostEqual(objs['cylinder-3'].z, 0.02, places=2)
        h = self.health.wait(lambda m: len(m.compartments) == 9, what='health')
        self.assertEqual(sum(h.operating), 7)
        self.assertFalse(self.operating('compartment-2-2'))

    def test_2_spawn_break_move_remove(self):
        res = self.spawn(type='cylinder', x=0.24, y=0.0, theta=0.0)     # into empty compartment-2-2
        self.assertTrue(res.ok, res.detail)
        self.assertEqual(res.id, 'cylinder-4')
        self.health.wait(lambda m: self.operating('compartment-2-2'), what='compartment-2-2 operating')
        # topics are not ordered against each other: wait for the ground truth too
        self.objects.wait(lambda m: any(o.id == 'cylinder-4' and o.compartment == 'compartment-2-2'
                                        for o in m.objects), what='cylinder-4 installed')
        self.assertTrue(self.brk(id='cylinder-4').ok)
        self.health.wait(lambda m: not self.operating('compartment-2-2'), what='compartment-2-2 failed')
        self.assertTrue(self.objects.wait(lambda m: any(o.id == 'cylinder-4' and o.failed for o in m.objects),
                                          what='cylinder-4 failed'))
        res = self.move(id='box-4', x=0.14, y=0.25, theta=30.0)
        self.assertTrue(res.ok, res.detail)
        self.objects.wait(lambda m: any(o.id == 'box-4' and abs(o.x - 0.14) < 1e-6 and abs(o.theta - 30.0) < 1e-6
                                        for o in m.objects), what='box-4 moved')
        self.assertTrue(self.remove(id='triangle-3').ok)
        self.objects.wait(lambda m: all(o.id != 'triangle-3' for o in m.objects), what='triangle-3 gone')

    def test_3_bad_calls_are_refused_and_change_nothing(self):
        before = sorted((o.id, o.x, o.y, o.failed) for o in self.by_id().values())
        for call, words in ((lambda: self.spawn(type='sphere', x=0.1, y=0.2, theta=0.0), "unknown component type 'sphere'"),
                            (lambda: self.spawn(type='box', x=3.0, y=0.2, theta=0.0), 'off the table'),
                            (lambda: self.spawn(type='box', x=float('nan'), y=0.2, theta=0.0), 'not finite'),
                            (lambda: self.move(id='box-99', x=0.1, y=0.2, theta=0.0), "unknown object 'box-99'"),
                            (lambda: self.move(id='box-1', x=0.1, y=-9.0, theta=0.0), 'off the table'),
                            (lambda: self.remove(id='ghost-1'), "unknown object 'ghost-1'"),
                            (lambda: self.brk(id=''), "unknown object ''")):
            res = call()
            self.assertFalse(res.ok)
            self.assertIn(words, res.detail)
        time.sleep(0.5)
        after = sorted((o.id, o.x, o.y, o.failed) for o in self.by_id().values())
        self.assertEqual(before, after)

    def test_4_arm_follows_a_trajectory_and_ignores_a_bad_one(self):
        js = self.joints.wait(lambda m: len(m.name) >= 5, what='joint states')
        self.assertEqual(list(js.name[:5]), AXES)
        bad = JointTrajectory(joint_names=AXES[:3], points=[JointTrajectoryPoint(positions=[0.3, 0.0, 0.0])])
        self.traj.publish(bad)
        time.sleep(1.0)
        self.assertAlmostEqual(self.joints.msg.position[0], js.position[0], places=6)
        good = JointTrajectory(joint_names=list(reversed(AXES)),
                               points=[JointTrajectoryPoint(positions=[0.0, 0.0, 0.0, 0.0, -0.5],
                                                            time_from_start=rospy.Duration(1.0))])
        self.traj.publish(good)
        self.joints.wait(lambda m: abs(m.position[0] + 0.5) < 1e-6, what='base at -0.5')
        self.status.wait(lambda m: not m.moving, what='arm stopped')
        self.assertEqual(self.status.msg.stopped_by, '')
        # the stamps follow the plant's own clock, which runs faster than the wall
        self.assertGreater(self.joints.msg.header.stamp.to_sec(), 1.0)


if __name__ == '__main__':
    rostest.rosrun('workcell_sim', 'arm_sim_services', TestArmSim)
