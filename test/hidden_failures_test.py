#!/usr/bin/python3
"""Hidden failures with the real nodes: a component fails (component_failures' "fail" event, stamped
at the failure), its flag stays up until the breadboard's next self-test (a multiple of 6 s of plant
time), then the plant breaks it; the metrics count the compartment down from the failure."""
import math
import time
import unittest

import rospy
import rostest
from workcell_msgs.msg import SimEvent, SimState, WorkcellHealth, WorkcellMetrics

SELF_TEST = 6.0


class TestHiddenFailures(unittest.TestCase):

    def test_a_failure_shows_at_the_next_self_test_and_counts_from_when_it_happened(self):
        rospy.init_node('hidden_failures_test')
        events, health, state, metrics = [], [], {}, []
        rospy.Subscriber('/sim/events', SimEvent, events.append)
        rospy.Subscriber('/metrics', WorkcellMetrics, metrics.append)
        rospy.Subscriber('/workcell/health', WorkcellHealth, health.append)
        rospy.Subscriber('/sim/objects', SimState, lambda m: state.__setitem__('objects', m))
        deadline = time.time() + 60.0
        while time.time() < deadline:
            fails = [e for e in events if e.action == 'fail']
            broken = set(e.object for e in events if e.action == 'break' and e.ok)
            if len(fails) >= 3 and all(e.object in broken for e in fails):
                break
            time.sleep(0.1)
        fails = [e for e in events if e.source == 'failure' and e.action == 'fail']
        breaks = dict((e.object, e) for e in events if e.source == 'failure' and e.action == 'break' and e.ok)
        self.assertGreaterEqual(len(fails), 3, [(e.action, e.object) for e in events])
        self.assertEqual(len(set(e.object for e in fails)), len(fails))   # each is announced once
        for e in fails:
            t_fail = e.header.stamp.to_sec()
            self.assertIn(e.object, breaks, 'never shown: %s' % e.object)
            t_show = breaks[e.object].header.stamp.to_sec()
            due = math.ceil(t_fail / SELF_TEST - 1e-9) * SELF_TEST
            # the break at the next self-test (within a few checks of the agent's period), not before
            self.assertGreaterEqual(t_show, due - 0.05, (e.object, t_fail, t_show))
            self.assertLess(t_show, due + 1.0, (e.object, t_fail, t_show))
            self.assertIn('self-test', e.detail)
        # while hidden the breadboard still shows the compartment operating; after, it does not
        hidden = [e for e in fails if breaks[e.object].header.stamp.to_sec() - e.header.stamp.to_sec() > 1.0]
        self.assertTrue(hidden, 'no failure stayed hidden for a second')
        objects = dict((o.id, o) for o in state['objects'].objects)
        for e in fails:
            self.assertTrue(objects[e.object].failed)
        # the metrics count each failure once
        deadline = time.time() + 10.0
        while (not metrics or metrics[-1].failures < len(fails)) and time.time() < deadline:
            time.sleep(0.1)
        self.assertEqual(metrics[-1].failures, len(fails))
        # and count a compartment down from its failure: while failures are hidden, the metrics' count
        # of operating compartments is the breadboard's (which still shows them) less the hidden ones
        windows = [(e.header.stamp.to_sec(), breaks[e.object].header.stamp.to_sec()) for e in fails]
        checked = 0
        for m in metrics:
            t = m.header.stamp.to_sec()
            if any(abs(t - a) < 0.5 or abs(t - b) < 0.5 for a, b in windows):
                continue   # near a failure or a break the two samples may straddle it
            near = min(health, key=lambda h: abs(h.header.stamp.to_sec() - t))
            if abs(near.header.stamp.to_sec() - t) > 0.2:
                continue
            hidden_now = sum(1 for a, b in windows if a < t < b)
            if hidden_now:
                checked += 1
                self.assertEqual(m.operating, sum(near.operating) - hidden_now, (t, windows))
        self.assertGreater(checked, 0, 'no metrics sample while a failure was hidden')

if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'hidden_failures', TestHiddenFailures)
