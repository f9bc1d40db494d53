#!/usr/bin/python3
"""arm_sim's start gate, with the real arm_sim: while the node it waits for has not subscribed its topic,
the plant's clock stays at t = 0 (and the ground truth is published, so that the others can connect);
once it has, the clock runs at the real-time factor."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Empty
from workcell_msgs.msg import SimState


class TestStartGate(unittest.TestCase):

    def test_the_clock_waits_for_the_node_then_runs(self):
        rospy.init_node('start_gate')
        self.assertEqual(rospy.get_name(), '/start_gate', 'the name start_gate.test waits for')
        clocks, objects = [], []
        rospy.Subscriber('/clock', Clock, lambda m: clocks.append(m.clock.to_sec()))
        rospy.Subscriber('/sim/objects', SimState, lambda m: objects.append(len(m.objects)))
        deadline = time.time() + 30.0
        while not (clocks and objects) and time.time() < deadline:
            time.sleep(0.05)
        self.assertTrue(clocks and objects, 'no /clock or no /sim/objects from the held arm_sim')
        # held: 3 s of wall time, 60 s of plant time at 20 x had the clock run
        time.sleep(3.0)
        self.assertEqual(max(clocks), 0.0, 'the clock ran before the awaited node was up')
        self.assertGreater(objects[-1], 0)
        n = len(clocks)
        rospy.Subscriber('/gate/ready', Empty, lambda m: None)
        deadline = time.time() + 30.0
        while (len(clocks) == n or clocks[-1] < 5.0) and time.time() < deadline:
            time.sleep(0.05)
        self.assertGreaterEqual(clocks[-1], 5.0, 'the clock did not start once the node was up')


if __name__ == '__main__':
    rostest.rosrun('workcell_sim', 'start_gate', TestStartGate)
