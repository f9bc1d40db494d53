#!/usr/bin/python3
"""csr_markers with the real csr_node: a TLRPS stand-in sends a full update (compartment-2-3 empty, a
spare cylinder on the table) and then a Fail of compartment-1-1; /csr/markers must show
compartment-1-1 failed (red), compartment-2-3 with the spare reserved (yellow) or empty, every other
compartment operating, the spare with its id, and the repair of compartment-1-1 on the agenda."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock
from visualization_msgs.msg import MarkerArray
from workcell_msgs.msg import ObjectChange, TaskCommand, WorldUpdate

from csr_reasoner import markers
from csr_node_rostest import FILLERS, WORKCELL, add_in, change


class TestCsrMarkers(unittest.TestCase):

    def test_the_markers_show_what_csr_believes(self):
        rospy.init_node('csr_markers_test')
        clock = rospy.Publisher('/clock', Clock, queue_size=1, latch=True)
        clock.publish(Clock(clock=rospy.Time.from_sec(1.0)))
        got = {}
        subs = [rospy.Subscriber('/csr/markers', MarkerArray, lambda m: got.__setitem__('m', m)),
                rospy.Subscriber('/tlrps/command', TaskCommand, lambda m: None)]
        upd = rospy.Publisher('/tlrps/update', WorldUpdate, queue_size=10)
        deadline = time.time() + 30.0
        while time.time() < deadline and (upd.get_num_connections() == 0 or any(s.get_num_connections() == 0 for s in subs)):
            time.sleep(0.1)
        changes = [change(ObjectChange.ADD, 'workcell', WORKCELL.x, WORKCELL.y, 'workcell'),
                   add_in('cylinder-1', 'compartment-1-1'), change(ObjectChange.ADD, 'cylinder-3', 0.05, 0.21)]
        changes += [add_in(o, c) for o, c in FILLERS]   # compartment-2-3 left empty
        msg = WorldUpdate(full=True, changes=changes)
        msg.header.stamp = rospy.Time.from_sec(1.0)
        upd.publish(msg)
        time.sleep(0.5)
        clock.publish(Clock(clock=rospy.Time.from_sec(2.0)))
        fail = WorldUpdate(full=False, changes=[change(ObjectChange.FAIL, 'compartment-1-1')])
        fail.header.stamp = rospy.Time.from_sec(2.0)
        upd.publish(fail)

        def state():
            m = got.get('m')
            if m is None:
                return None
            squares = dict((k.id, k) for k in m.markers if k.ns == markers.NS_COMPARTMENTS)
            colours = dict((i, markers.rgb_of(s)) for i, s in squares.items())
            return m, colours

        def failed_shown():
            s = state()
            return s is not None and s[1].get(0) == markers.COMPARTMENT_COLOURS['failed']
        deadline = time.time() + 30.0
        while time.time() < deadline and not failed_shown():
            time.sleep(0.1)
        self.assertTrue(failed_shown(), 'compartment-1-1 shown failed: %s' % (state()[1] if state() else None))
        m, colours = state()
        ids = [c.id for c in WORKCELL.compartments]
        self.assertIn(colours[ids.index('compartment-2-3')],
                      (markers.COMPARTMENT_COLOURS['reserved'], markers.COMPARTMENT_COLOURS['empty']))
        for i, cid in enumerate(ids):
            if cid not in ('compartment-1-1', 'compartment-2-3'):
                self.assertEqual(colours[i], markers.COMPARTMENT_COLOURS['operating'], cid)
        texts = [k.text for k in m.markers if k.ns == markers.NS_COMPONENTS and k.text]
        self.assertTrue(any(t.startswith('cylinder-3 ') for t in texts), texts)
        agenda = [k.text for k in m.markers if k.ns == markers.NS_AGENDA][0]
        self.assertTrue(any(('immediate-repair' in line or 'deinstall-component' in line) and 'compartment-1-1' in line
                            for line in agenda.split('\n')), agenda)


if __name__ == '__main__':
    rostest.rosrun('csr_reasoner', 'csr_markers', TestCsrMarkers)
