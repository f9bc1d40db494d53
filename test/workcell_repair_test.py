#!/usr/bin/python3
"""The whole workcell repairs itself: box-2 breaks in compartment-1-3; CSR has TLRPS take it out to the
table and put the spare box in; the ground truth shows an operating box there again, every command
was DONE, and no component was lost."""
import time
import unittest

import rospy
import rostest
from workcell_msgs.msg import SimEvent, SimState, TaskCommand, TaskReport, WorkcellHealth


class TestWorkcellRepair(unittest.TestCase):

    def test_a_broken_component_is_replaced_by_the_spare(self):
        rospy.init_node('workcell_repair_test')
        events, reports, commands, state = [], [], [], {}
        rospy.Subscriber('/sim/events', SimEvent, events.append)
        rospy.Subscriber('/tlrps/report', TaskReport, reports.append)
        rospy.Subscriber('/tlrps/command', TaskCommand, commands.append)
        rospy.Subscriber('/sim/objects', SimState, lambda m: state.__setitem__('objects', m))
        rospy.Subscriber('/workcell/health', WorkcellHealth, lambda m: state.__setitem__('health', m))

        def repaired():
            objs = state.get('objects')
            h = state.get('health')
            if objs is None or h is None or not any(e.action == 'break' for e in events):
                return False
            by_id = dict((o.id, o) for o in objs.objects)
            inside = [o for o in objs.objects if o.compartment == 'compartment-1-3']
            ok = h.operating[list(h.compartments).index('compartment-1-3')]
            return (not by_id['box-2'].compartment and not by_id['box-2'].held and len(inside) == 1
                    and inside[0].id == 'box-4' and not inside[0].failed and ok)
        deadline = time.time() + 150.0
        while time.time() < deadline and not repaired():
            time.sleep(0.2)
        self.assertTrue(any(e.action == 'break' and e.object == 'box-2' and e.ok for e in events),
                        [(e.action, e.object) for e in events])
        self.assertTrue(repaired(), 'compartment-1-3 holds the spare, operating; commands: %s; reports: %s' % (
            [(c.verb, c.object, c.compartment) for c in commands], [(r.outcome, r.detail) for r in reports]))
        self.assertGreaterEqual(len(commands), 2)
        time.sleep(2.0)   # a report in flight arrives
        per_command = dict((c.id, [r for r in reports if r.command_id == c.id]) for c in commands)
        for cid, rs in per_command.items():
            in_flight = cid == commands[-1].id and not rs
            self.assertTrue(len(rs) == 1 or in_flight, 'exactly one report for command %d: %d' % (cid, len(rs)))
        self.assertTrue(all(r.outcome == TaskReport.DONE for r in reports), [r.detail for r in reports])
        objs = state['objects'].objects
        self.assertEqual(len(objs), 10, 'nothing lost: %s' % [o.id for o in objs])
        # box-2, broken, lies on the table in the scrap area
        box2 = [o for o in objs if o.id == 'box-2'][0]
        self.assertTrue(box2.failed)
        self.assertLess(box2.y, -0.15, 'in the scrap area (y -0.27 to -0.17)')


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'workcell_repair', TestWorkcellRepair)
