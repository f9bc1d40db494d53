#!/usr/bin/python3
"""display.launch (workcell_bringup) on a bag, with rviz off. The test writes a real bag: the arm's
/joint_states at 25 Hz for 4 s, CSR's belief (/csr/workcell, /csr/agenda) with every compartment
operating at 1 s, then compartment-1-1 failed and compartment-2-3 empty with a spare reserved for it
(and the repair on the agenda) at 2.5 s. It starts `roslaunch workcell_bringup display.launch bag:=...
rviz:=false` under this test's master and checks what rviz would draw: /csr/markers as of the bag's
last belief (compartment-1-1 red, compartment-2-3 yellow, the others green, the spare's id, the repair
in the agenda text) and the arm's tool in tf, from the bag's joints, on the bag's clock."""
import os
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
import tf2_ros
from sensor_msgs.msg import JointState
from visualization_msgs.msg import MarkerArray
from workcell_msgs.msg import Agenda, AgendaTask, CompartmentState, ComponentState, WorkcellState

from csr_reasoner import markers
from workcell_description import config

TYPES = config.load_component_types(config.package_config_dir() + '/component_types.yaml')
WORKCELL = config.load_workcell(config.package_config_dir() + '/workcell.yaml', TYPES)
JOINTS = ['base_joint', 'shoulder_joint', 'elbow_joint', 'wrist_pitch_joint', 'wrist_roll_joint',
          'finger_left_joint']


def belief(t, failed):
    """CSR's belief at bag time t: every compartment filled and operating, or (failed) compartment-1-1's
    component failed and compartment-2-3 empty with the spare cylinder-99 reserved for it."""
    msg = WorkcellState()
    msg.header.stamp = rospy.Time.from_sec(t)
    for i, c in enumerate(WORKCELL.compartments):
        comp = '%s-%d' % (sorted(c.accepts)[0], i + 1)
        status = 'failed' if failed and c.id == 'compartment-1-1' else 'operating'
        if failed and c.id == 'compartment-2-3':
            msg.compartments.append(CompartmentState(id=c.id, x=c.x, y=c.y, accepts=sorted(c.accepts),
                                                     reserved_component='cylinder-99'))
            continue
        msg.compartments.append(CompartmentState(id=c.id, x=c.x, y=c.y, accepts=sorted(c.accepts),
                                                 component=comp, component_status=status))
        msg.components.append(ComponentState(id=comp, type=comp.rsplit('-', 1)[0], status=status,
                                             x=c.x, y=c.y, location=c.id))
    if failed:
        msg.components.append(ComponentState(id='cylinder-99', type='cylinder', status='new', x=0.05, y=0.21,
                                             location='table', task=1))
    return msg


def agenda(t):
    msg = Agenda()
    msg.header.stamp = rospy.Time.from_sec(t)
    msg.tasks.append(AgendaTask(id=1, kind='immediate-repair', status='executable', priority='now',
                                compartment='compartment-1-1', component='%s-1' % sorted(WORKCELL.compartments[0].accepts)[0],
                                new_component='cylinder-99', timestamp=rospy.Time.from_sec(t)))
    return msg


class TestDisplayBag(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('display_bag_test')
        cls.tmp = tempfile.mkdtemp(prefix='display_bag_')
        cls.bag = os.path.join(cls.tmp, 'run.bag')
        with rosbag.Bag(cls.bag, 'w') as bag:
            for k in range(100):
                t = 0.5 + 0.04 * k
                js = JointState(name=JOINTS, position=[0.3, 0.2, -0.4, 0.1, 0.0, 0.01])
                js.header.stamp = rospy.Time.from_sec(t)
                bag.write('/joint_states', js, js.header.stamp)
            for t, failed in ((1.0, False), (2.5, True)):
                bag.write('/csr/workcell', belief(t, failed), rospy.Time.from_sec(t))
            bag.write('/csr/agenda', agenda(2.5), rospy.Time.from_sec(2.5))
        cls.launch = subprocess.Popen(['roslaunch', 'workcell_bringup', 'display.launch', 'bag:=%s' % cls.bag,
                                       'rviz:=false'], stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT)

    @classmethod
    def tearDownClass(cls):
        cls.launch.send_signal(signal.SIGINT)
        try:
            cls.launch.wait(timeout=20)
        except subprocess.TimeoutExpired:
            cls.launch.kill()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_csr_belief_and_the_arm_as_of_the_bag(self):
        got = {}
        sub = rospy.Subscriber('/csr/markers', MarkerArray, lambda m: got.__setitem__('m', m))
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        ids = [c.id for c in WORKCELL.compartments]

        def colours():
            m = got.get('m')
            if m is None:
                return {}
            return dict((k.id, markers.rgb_of(k)) for k in m.markers if k.ns == markers.NS_COMPARTMENTS)

        def agenda_text():
            m = got.get('m')
            texts = [k.text for k in m.markers if k.ns == markers.NS_AGENDA] if m is not None else []
            return texts[0] if texts else ''

        # the bag's last belief and agenda come at the same time, in either order: csr_markers draws
        # each as it comes, so wait for the drawing of both
        deadline = time.time() + 60.0
        while time.time() < deadline and (colours().get(0) != markers.COMPARTMENT_COLOURS['failed']
                                          or 'immediate-repair' not in agenda_text()):
            self.assertIsNone(self.launch.poll(), 'display.launch stopped (exit %s)' % self.launch.returncode)
            time.sleep(0.1)
        shown = colours()
        self.assertEqual(shown.get(0), markers.COMPARTMENT_COLOURS['failed'], 'compartment-1-1: %s' % shown)
        self.assertEqual(shown[ids.index('compartment-2-3')], markers.COMPARTMENT_COLOURS['reserved'])
        for i, cid in enumerate(ids):
            if cid not in ('compartment-1-1', 'compartment-2-3'):
                self.assertEqual(shown[i], markers.COMPARTMENT_COLOURS['operating'], cid)
        m = got['m']
        texts = [k.text for k in m.markers if k.ns == markers.NS_COMPONENTS and k.text]
        self.assertTrue(any(t.startswith('cylinder-99 ') for t in texts), texts)
        agenda_text = [k.text for k in m.markers if k.ns == markers.NS_AGENDA][0]
        self.assertIn('immediate-repair', agenda_text)
        self.assertIn('compartment-1-1', agenda_text)
        # the arm, from the bag's joints, on the bag's clock (robot_state_publisher and the static frames)
        deadline = time.time() + 30.0
        while time.time() < deadline and not buf.can_transform('table', 'tool_link', rospy.Time(0)):
            time.sleep(0.1)
        self.assertTrue(buf.can_transform('table', 'tool_link', rospy.Time(0)), 'no tf from table to tool_link')
        stamp = buf.lookup_transform('table', 'tool_link', rospy.Time(0)).header.stamp.to_sec()
        self.assertTrue(0.4 <= stamp <= 4.6, 'the arm\'s tf is stamped %.2f s, not on the bag\'s clock' % stamp)
        sub.unregister()


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'display_bag', TestDisplayBag)
