"""quiet_at_shutdown: rospy's exceptions pass silently only while the node shuts down (no master:
rospy's shutdown flag is read through rospy.is_shutdown, patched here)."""
import unittest
from unittest import mock

import rospy

from workcell_description.shutdown import quiet_at_shutdown


@quiet_at_shutdown
def publish_to_closed_topic():
    raise rospy.ROSException('publish() to a closed topic')


@quiet_at_shutdown
def service_gone():
    raise rospy.ServiceException('transport error completing service call')


@quiet_at_shutdown
def bug():
    raise ValueError('a bug')


@quiet_at_shutdown
def works(x):
    return x + 1


class TestQuietAtShutdown(unittest.TestCase):

    def test_raised_while_the_node_runs(self):
        with mock.patch('rospy.is_shutdown', return_value=False):
            self.assertRaises(rospy.ROSException, publish_to_closed_topic)
            self.assertRaises(rospy.ServiceException, service_gone)

    def test_silent_once_it_shuts_down(self):
        with mock.patch('rospy.is_shutdown', return_value=True):
            self.assertIsNone(publish_to_closed_topic())
            self.assertIsNone(service_gone())

    def test_other_errors_and_results_pass_through(self):
        with mock.patch('rospy.is_shutdown', return_value=True):
            self.assertRaises(ValueError, bug)
            self.assertEqual(works(1), 2)
        self.assertEqual(works.__name__, 'works')


if __name__ == '__main__':
    unittest.main()
