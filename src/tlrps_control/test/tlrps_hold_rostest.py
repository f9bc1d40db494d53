#!/usr/bin/python3
"""TLRPS with recovery:=hold, against the real arm_sim: after a COLLISION the carried box stays in the
hand and the arm goes home; another object is refused while it is held; put-down puts it on the table
where asked (the verb end to end)."""
import math
import os
import sys

import rostest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from tlrps_rostest import TlrpsHarness  # noqa: E402
from workcell_msgs.msg import TaskCommand, TaskReport  # noqa: E402


class TestHold(TlrpsHarness):

    def test_collision_holds_then_put_down(self):
        stack, where = [], []
        box = self.tid('box-4')
        r = self.send(TaskCommand.PUT_IN, box, compartment='compartment-2-2',
                      during=self.stack_in_the_way('box-4', stack, where))
        self.assertEqual(len(stack), 2)
        self.assertEqual(r.outcome, TaskReport.COLLISION, r.detail)
        self.assertIn('holds', r.detail)
        self.assertTrue(self.truth()['box-4'].held, 'still in the hand')
        self.assertTrue(self.at_home(), r.detail)
        r = self.send(TaskCommand.PUT_AT, self.tid('cylinder-3'), x=0.10, y=-0.22)
        self.assertEqual(r.outcome, TaskReport.REJECTED)
        r = self.send(TaskCommand.PUT_DOWN, x=0.05, y=-0.24)
        self.assertEqual(r.outcome, TaskReport.DONE, r.detail)
        self.objects.wait(lambda m: any(o.id == 'box-4' and not o.held and math.hypot(o.x - 0.05, o.y + 0.24) < 0.005
                                        for o in m.objects), what='box-4 on the table at (0.05, -0.24)')


if __name__ == '__main__':
    rostest.rosrun('tlrps_control', 'tlrps_hold_then_put_down', TestHold)
