#!/usr/bin/python3
"""large.yaml end to end: the 10 x 10 breadboard of small parts reaches every node of the run (the
plant, truth_vision, or the camera and the classifier in large_camera.test, TLRPS, CSR, the agents);
TLRPS and CSR know its 100 compartments and the parts; CSR repairs failed compartments on it (the
fingers close high up the slim parts, above the 5 mm sockets); every command has one report, none
REJECTED, and no component is lost track of."""
import time
import unittest

import rospy
import rostest
from workcell_msgs.msg import TaskCommand, TaskReport, WorkcellHealth, WorkcellMetrics, WorkcellState


class TestLarge(unittest.TestCase):

    def test_the_ten_by_ten_breadboard_runs_end_to_end(self):
        rospy.init_node('large_test')
        state = {'health': None, 'belief': None, 'reports': []}
        rospy.Subscriber('/workcell/health', WorkcellHealth, lambda m: state.__setitem__('health', m))
        rospy.Subscriber('/csr/workcell', WorkcellState, lambda m: state.__setitem__('belief', m))
        rospy.Subscriber('/tlrps/report', TaskReport, state['reports'].append)
        commands = []
        rospy.Subscriber('/tlrps/command', TaskCommand, commands.append)

        def operating():
            h = state['health']
            return sum(1 for ok in h.operating if ok) if h else 0
        deadline = time.time() + 60.0
        while time.time() < deadline and (state['health'] is None or state['belief'] is None
                                          or len(state['belief'].components) < 100):
            time.sleep(0.2)
        self.assertIsNotNone(state['health'])
        self.assertEqual(len(state['health'].compartments), 100, 'the plant runs the 10 x 10 breadboard')
        self.assertIsNotNone(state['belief'], 'CSR publishes its belief')
        self.assertEqual(len(state['belief'].compartments), 100, 'CSR knows the 100 compartments')
        self.assertGreaterEqual(len(state['belief'].components), 100, 'CSR knows the parts TLRPS sees')
        self.assertTrue(set(c.type for c in state['belief'].components) <= {'pin', 'chip', 'wedge'})
        rospy.Subscriber('/metrics', WorkcellMetrics, lambda m: state.__setitem__('metrics', m))
        state['metrics'] = None
        deadline = time.time() + 200.0
        while time.time() < deadline and (state['metrics'] is None or state['metrics'].repairs < 3):
            time.sleep(0.5)
        time.sleep(2.0)
        outcomes = {}
        for r in state['reports']:
            outcomes[r.outcome] = outcomes.get(r.outcome, 0) + 1
        m = state['metrics']
        print('commands %d, reports by outcome %s, operating %d of 100, %s' % (len(commands), outcomes, operating(), m))
        self.assertIsNotNone(m, 'the metrics node publishes')
        self.assertGreaterEqual(m.repairs, 3, 'failed compartments of the breadboard are repaired')
        self.assertEqual(m.lost_track, 0, 'no component lost track of')
        self.assertLessEqual(abs(len(state['reports']) - len(commands)), 1, 'one report per command')
        self.assertNotIn(TaskReport.REJECTED, outcomes, [r.detail for r in state['reports']
                                                        if r.outcome == TaskReport.REJECTED][:5])


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'large', TestLarge)
