"""The whole-state message (/csr/workcell) built with the node's cache of components no longer in the
domain says what a build from scratch says, while components come and go and after one of those
changes again."""
import os
import sys
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import rospy  # noqa: E402
from csr_reasoner import messages as m  # noqa: E402
from csr_reasoner.ros_interface import workcell_to_msg  # noqa: E402
from test_reasoner import Harness, add  # noqa: E402


class TestWorkcellMessage(unittest.TestCase):

    def test_the_cached_entries_say_what_a_fresh_build_says(self):
        h = Harness()
        h.initial(extra=[add('cylinder-3', 0.05, 0.21)])
        gone = {}
        for k in range(20):
            h.update(10.0 + k, [add('box-%d' % (100 + k), 0.15, 0.21)])
            h.update(10.5 + k, [m.Change(m.DELETE, 'box-%d' % (100 + k), '', 0.0, 0.0, 0.0)])
            self.assertEqual(workcell_to_msg(h.csr, rospy.Time(k), gone), workcell_to_msg(h.csr, rospy.Time(k)))
        self.assertEqual(len(gone), 20, 'each component no longer in the domain is kept once')
        removed = [c for c in workcell_to_msg(h.csr, rospy.Time(0), gone).components if c.id == 'box-105']
        self.assertEqual((removed[0].status, removed[0].location), ('removed', ''))
        # one of them changes after all (its entry must not be the kept one), and one comes back
        h.csr.components['box-107'].status = 'failed'
        h.update(40.0, [add('box-110', 0.15, 0.21)])
        fresh, cached = workcell_to_msg(h.csr, rospy.Time(1)), workcell_to_msg(h.csr, rospy.Time(1), gone)
        self.assertEqual(fresh, cached)
        back = [c for c in cached.components if c.id == 'box-110'][0]
        self.assertNotEqual(back.location, '', 'box-110 is on the table again')
        self.assertNotIn('box-110', gone)


if __name__ == '__main__':
    unittest.main()
