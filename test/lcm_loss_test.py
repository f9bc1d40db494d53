#!/usr/bin/python3
"""Lost LCM packets (one in five, and a 2 s burst) between the vision and TLRPS, with the whole live
workcell working (no external agents): TLRPS deletes nothing that is still there and adds nothing twice,
and at the end its world agrees with the ground truth, object by object, while the link dropped what it
should have."""
import math
import time
import unittest

import rospy
import rostest
from std_msgs.msg import String
from workcell_msgs.msg import ObjectChange, SimState, TaskReport, WorldUpdate

MATCH = 0.025
UNTIL = 200.0   # simulated s


class TestLcmLoss(unittest.TestCase):

    def test_the_world_model_stays_right(self):
        rospy.init_node('lcm_loss_test')
        self.world, self.truth, self.stats, self.bad, self.reports = {}, None, '', [], []
        rospy.Subscriber('/sim/objects', SimState, lambda m: setattr(self, 'truth', m))
        rospy.Subscriber('/lcm_relay/stats', String, lambda m: setattr(self, 'stats', m.data))
        rospy.Subscriber('/tlrps/report', TaskReport, self.reports.append)
        rospy.Subscriber('/tlrps/update', WorldUpdate, self.on_update, queue_size=100)
        deadline = time.time() + 240
        while time.time() < deadline and rospy.Time.now().to_sec() < UNTIL:
            time.sleep(0.2)
        self.assertGreaterEqual(rospy.Time.now().to_sec(), UNTIL, 'the run did not get far enough')
        time.sleep(1.0)
        print('link: %s; TLRPS world %d objects; %d reports, %d DONE' % (
            self.stats, len(self.world), len(self.reports), sum(1 for r in self.reports if r.outcome == 0)))
        received, dropped, burst = [int(w) for w in self.stats.split()[1::2]]
        self.assertGreater(received, 500)
        self.assertGreaterEqual(dropped, received // 5)
        self.assertGreater(burst, 5, 'the 2 s burst dropped packets')
        self.assertEqual(self.bad, [], 'a Delete of something still there, or an Add of something known')
        self.assertGreater(sum(1 for r in self.reports if r.outcome == 0), 1, 'the arm worked meanwhile')
        # TLRPS's world against the ground truth, every object not in the hand
        real = [o for o in self.truth.objects if not o.held]
        mine = dict(self.world)
        for o in real:
            near = [k for k, (t, x, y) in mine.items() if t == o.type and math.hypot(x - o.x, y - o.y) < MATCH]
            self.assertTrue(near, '%s at (%.3f, %.3f) is not in TLRPS\'s world %s' % (o.id, o.x, o.y, mine))
            del mine[near[0]]
        held = sum(1 for o in self.truth.objects if o.held)
        self.assertLessEqual(len(mine), held, 'TLRPS has objects that are not there: %s' % mine)

    def near_truth(self, typ, x, y):
        return any(o.type == typ and not o.held and math.hypot(o.x - x, o.y - y) < MATCH
                   for o in (self.truth.objects if self.truth else []))

    def on_update(self, msg):
        if msg.full:
            self.world = {}
        for c in msg.changes:
            if c.object == 'workcell' or c.object.startswith('compartment-'):
                continue
            if c.kind == ObjectChange.ADD:
                if not msg.full and any(t == c.type and math.hypot(x - c.x, y - c.y) < MATCH
                                        for t, x, y in self.world.values()):
                    self.bad.append('Add of %s where %s already is' % (c.object, c.type))
                self.world[c.object] = (c.type, c.x, c.y)
            elif c.kind == ObjectChange.MOVE and c.object in self.world:
                self.world[c.object] = (self.world[c.object][0], c.x, c.y)
            elif c.kind == ObjectChange.DELETE and c.object in self.world:
                t, x, y = self.world.pop(c.object)
                if self.near_truth(t, x, y):
                    self.bad.append('Delete of %s, still at (%.3f, %.3f)' % (c.object, x, y))


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'lcm_loss', TestLcmLoss)
