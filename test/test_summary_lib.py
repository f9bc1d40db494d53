#!/usr/bin/python3
"""scripts/lib/test_summary.py: the count and the reason it prints for each failure (a CI log that
shows only the summary must still say what went wrong)."""
import os
import shutil
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'lib'))
from test_summary import count, reason  # noqa: E402

ROSUNIT = """<testsuite errors="0" failures="1" name="x" tests="2">
<testcase classname="__main__.TestSeams" name="test_a" time="1"><failure type="AssertionError">2 != 1 : exactly one taken out: ['box-1', 'box-2']
  File "/usr/lib/python3.11/unittest/case.py", line 57, in testPartExecutor
    yield
  File "seams_test.py", line 103, in test_a
    self.assertEqual(len(taken), 1, 'exactly one taken out: %s' % taken)
</failure></testcase>
<testcase classname="__main__.TestSeams" name="test_b" time="1"/>
</testsuite>"""

GTEST = """<testsuites><testsuite name="Plant" tests="1" failures="1">
<testcase name="Slides" status="run" classname="Plant"><failure message="plant_test.cpp:119&#x0A;The difference between a and b is 0.0017" type=""/></testcase>
</testsuite></testsuites>"""


class TestSummary(unittest.TestCase):

    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def tearDown(self):
        shutil.rmtree(self.dir)

    def write(self, text):
        path = os.path.join(self.dir, 'r.xml')
        with open(path, 'w') as f:
            f.write(text)
        return path

    def test_a_rosunit_failure_gives_its_message_not_the_traceback(self):
        passed, failed, skipped, names = count(self.write(ROSUNIT))
        self.assertEqual((passed, failed, skipped), (1, 1, 0))
        self.assertEqual(names[0][0], '__main__.TestSeams.test_a')
        self.assertEqual(names[0][1], "2 != 1 : exactly one taken out: ['box-1', 'box-2']")

    def test_a_gtest_failure_gives_its_message(self):
        passed, failed, _, names = count(self.write(GTEST))
        self.assertEqual((passed, failed), (0, 1))
        self.assertEqual(names[0][1], 'plant_test.cpp:119 The difference between a and b is 0.0017')

    def test_a_traceback_ending_in_an_error_gives_that_line(self):
        e = ET.fromstring('<error>Traceback (most recent call last):\n  File "x.py", line 3\n'
                          'rospy.exceptions.ROSException: timeout exceeded while waiting</error>')
        self.assertEqual(reason(e), 'rospy.exceptions.ROSException: timeout exceeded while waiting')

    def test_a_long_reason_is_cut(self):
        e = ET.fromstring('<failure>%s</failure>' % ('x' * 1000))
        self.assertEqual(len(reason(e, 50)), 50)
        self.assertTrue(reason(e, 50).endswith('...'))

    def test_an_unreadable_file_is_one_failure(self):
        _, failed, _, names = count(self.write('<testsuite'))
        self.assertEqual(failed, 1)
        self.assertIn('unreadable', names[0][0])


if __name__ == '__main__':
    unittest.main()
