#!/usr/bin/python3
"""The plant with its agents: scripted events happen at their times, components fail, health follows."""
import time
import unittest

import rospy
import rostest
from workcell_msgs.msg import SimEvent, SimState, WorkcellHealth, WorkcellMetrics


class TestPlantDisturbances(unittest.TestCase):

    def test_events_failures_and_health(self):
        rospy.init_node('plant_disturbances_test')
        events = []
        health = []
        state = {}
        rospy.Subscriber('/sim/events', SimEvent, events.append)
        rospy.Subscriber('/workcell/health', WorkcellHealth, health.append)
        rospy.Subscriber('/sim/objects', SimState, lambda m: state.__setitem__('objects', m))
        deadline = time.time() + 60.0
        while time.time() < deadline:
            failures = [e for e in events if e.source == 'failure' and e.ok]
            if len([e for e in events if e.source == 'scripted']) == 4 and len(failures) >= 3:
                break
            time.sleep(0.1)
        scripted = [e for e in events if e.source == 'scripted']
        # the spare supply came about once a second and found no room: each arrival is an event that
        # says so, nothing was put down, and the agent went on to its scripted events
        spares = [e for e in events if e.source == 'spares' and e.action == 'spawn']
        self.assertGreater(len(spares), 3)
        self.assertTrue(all(not e.ok and e.detail.startswith('no room: the staging area holds') for e in spares),
                        [e.detail for e in spares if e.ok or not e.detail.startswith('no room')])
        self.assertLess(spares[0].header.stamp, scripted[-1].header.stamp)
        self.assertEqual([e.action for e in scripted], ['spawn', 'move', 'remove', 'break'])
        self.assertTrue(all(e.ok for e in scripted), [e.detail for e in scripted])
        self.assertEqual(scripted[0].object, 'box-3')
        # at their scenario times, within a step of the agent's period (plant clock from the start)
        t0 = scripted[0].header.stamp.to_sec() - 1.0
        for e, t in zip(scripted, (1.0, 2.0, 3.0, 4.0)):
            self.assertAlmostEqual(e.header.stamp.to_sec() - t0, t, delta=0.5)
        failures = [e for e in events if e.source == 'failure' and e.ok]
        self.assertGreaterEqual(len(failures), 3, [e.object for e in events])
        self.assertEqual(len(set(e.object for e in failures)), len(failures))   # each fails once
        objects = dict((o.id, o) for o in state['objects'].objects)
        self.assertNotIn('triangle-2', objects)
        self.assertAlmostEqual(objects['cylinder-3'].y, 0.245)
        for e in failures:
            self.assertTrue(objects[e.object].failed)
        # the last health message agrees with the ground truth
        last = health[-1]
        for cid, operating in zip(last.compartments, last.operating):
            installed = [o for o in objects.values() if o.compartment == cid]
            self.assertEqual(operating, bool(installed) and not installed[0].failed, cid)
        self.assertLess(sum(last.operating), 5)
        # the metrics node counts the same failures from the ground truth
        metrics = rospy.wait_for_message('/metrics', WorkcellMetrics, timeout=10.0)
        deadline = time.time() + 10.0
        while metrics.failures < len(failures) and time.time() < deadline:
            metrics = rospy.wait_for_message('/metrics', WorkcellMetrics, timeout=10.0)
        self.assertGreaterEqual(metrics.failures, len(failures))
        self.assertLess(metrics.availability, 1.0)
        self.assertGreater(metrics.elapsed, 4.0)


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'plant_disturbances', TestPlantDisturbances)
