#!/usr/bin/python3
"""The paper's protocol after a COLLISION, end to end: TLRPS (~recovery:=hold) keeps the object in the
hand and reports COLLISION with `held`; CSR then issues put-down of the held object (or puts it
where it was going) and carries on. box-2 breaks in compartment-1-3 at 20 s; once the arm carries an
object across, two boxes are stacked under its way; the repair must still end with the spare box-4
operating in compartment-1-3, every command answered once, none REJECTED, nothing lost."""
import math
import time
import unittest

import rospy
import rostest
from visualization_msgs.msg import MarkerArray
from workcell_msgs.msg import SimState, TaskCommand, TaskReport, WorkcellHealth
from workcell_msgs.srv import SpawnObject


class TestHold(unittest.TestCase):

    def test_a_collision_with_the_object_held_is_followed_by_put_down(self):
        rospy.init_node('hold_test')
        reports, commands, state, stack = [], [], {}, []
        rospy.Subscriber('/tlrps/report', TaskReport, reports.append)
        rospy.Subscriber('/tlrps/command', TaskCommand, commands.append)
        rospy.Subscriber('/sim/objects', SimState, lambda m: state.__setitem__('objects', m))
        rospy.Subscriber('/workcell/health', WorkcellHealth, lambda m: state.__setitem__('health', m))
        rospy.Subscriber('/tlrps/markers', MarkerArray, lambda m: state.__setitem__('markers', m))
        rospy.wait_for_service('/sim/spawn', timeout=60.0)
        spawn = rospy.ServiceProxy('/sim/spawn', SpawnObject)

        def stack_in_the_way():
            """Once an object is in the hand and its way across is planned, two boxes under that way."""
            objs = state.get('objects')
            if stack or objs is None or not any(o.held for o in objs.objects):
                return
            path = [m for m in (state['markers'].markers if state.get('markers') else []) if m.ns == 'planned_path']
            if not path or len(path[0].points) < 10:
                return
            pts = path[0].points
            if math.hypot(pts[-1].x - pts[0].x, pts[-1].y - pts[0].y) < 0.05:
                return  # the lift, not the way across
            p = pts[int(len(pts) * 0.6)]
            for _ in range(2):
                res = spawn(type='box', x=p.x, y=p.y, theta=0.0)
                self.assertTrue(res.ok, res.detail)
                stack.append(res.id)

        def repaired():
            objs, h = state.get('objects'), state.get('health')
            if objs is None or h is None:
                return False
            inside = [o for o in objs.objects if o.compartment == 'compartment-1-3' and not o.held]
            return (len(inside) == 1 and inside[0].id == 'box-4' and not inside[0].failed
                    and h.operating[list(h.compartments).index('compartment-1-3')])

        deadline = time.time() + 200.0
        while time.time() < deadline and not (stack and repaired()):
            stack_in_the_way()
            time.sleep(0.05)
        story = 'commands %s; reports %s' % ([(c.id, c.verb, c.object, c.compartment) for c in commands],
                                              [(r.command_id, r.outcome, r.held, r.detail) for r in reports])
        self.assertEqual(len(stack), 2, 'two boxes stacked in the way: ' + story)
        held = [r for r in reports if r.outcome == TaskReport.COLLISION and r.held]
        self.assertTrue(held, 'a COLLISION with the object kept in the hand: ' + story)
        first = held[0]
        after = [c for c in commands if c.id > first.command_id]
        self.assertTrue(after, 'CSR went on after the COLLISION: ' + story)
        nxt = after[0]
        self.assertTrue(nxt.verb == TaskCommand.PUT_DOWN or nxt.object == first.held,
                        'the next command puts the held %s down: %s' % (first.held, story))
        self.assertTrue(repaired(), 'compartment-1-3 repaired with box-4 after all: ' + story)
        time.sleep(2.0)  # a report in flight arrives
        for c in commands:
            n = len([r for r in reports if r.command_id == c.id])
            self.assertTrue(n == 1 or (c is commands[-1] and n == 0), 'one report for command %d: %d' % (c.id, n))
        self.assertNotIn(TaskReport.REJECTED, [r.outcome for r in reports], story)
        objs = state['objects'].objects
        self.assertEqual(len(objs), 12, 'nothing lost, the two boxes added: %s' % [o.id for o in objs])
        self.assertFalse(any(o.held for o in objs), 'nothing left in the hand')


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'hold', TestHold)
