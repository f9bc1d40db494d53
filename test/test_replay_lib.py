#!/usr/bin/python3
"""scripts/lib/replay.py's pure parts (no master, no bag): where --vision compares the two worlds, and
how it compares them."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'lib'))
from replay import compare_worlds, last_quiet_moment  # noqa: E402


class TestLastQuietMoment(unittest.TestCase):

    def test_a_bag_that_ends_still_is_compared_at_its_end(self):
        self.assertEqual(last_quiet_moment([(10.0, 20.0), (30.0, 41.0)], 0.0, 60.0, 5.0), 60.0)

    def test_a_bag_that_ends_during_a_command_is_compared_before_it(self):
        # the last command began at 52 and has no report: compared as it began (the arm still since 41)
        self.assertEqual(last_quiet_moment([(10.0, 20.0), (30.0, 41.0), (52.0, None)], 0.0, 60.0, 5.0), 52.0)
        # a report just before the end leaves too short a spell: the spell before the last command
        self.assertEqual(last_quiet_moment([(10.0, 20.0), (30.0, 57.0)], 0.0, 60.0, 5.0), 30.0)

    def test_spells_shorter_than_asked_do_not_count(self):
        self.assertEqual(last_quiet_moment([(3.0, 10.0), (12.0, 20.0), (22.0, None)], 0.0, 60.0, 5.0), None)
        self.assertEqual(last_quiet_moment([], 0.0, 60.0, 5.0), 60.0)
        # overlapping commands (a user's beside CSR's): idle only when both are done
        self.assertEqual(last_quiet_moment([(10.0, 30.0), (12.0, 20.0), (33.0, None)], 0.0, 40.0, 5.0), 10.0)


class TestCompareWorlds(unittest.TestCase):

    def test_the_same_objects_under_other_ids_are_the_same_world(self):
        same, lines = compare_worlds({'box-1': ('box', 0.1, 0.2)}, {'box-7': ('box', 0.101, 0.2)}, 0.005)
        self.assertTrue(same)
        self.assertIn('box-1 -> box-7', ' '.join(lines))

    def test_a_missing_or_extra_object_is_the_first_difference(self):
        same, lines = compare_worlds({'box-1': ('box', 0.1, 0.2)}, {'box-1': ('box', 0.2, 0.2)}, 0.005)
        self.assertFalse(same)
        self.assertIn('recorded box-1', lines[0])
        same, lines = compare_worlds({}, {'cylinder-2': ('cylinder', 0.1, 0.2)}, 0.005)
        self.assertFalse(same)
        self.assertIn('replayed cylinder-2', lines[0])


if __name__ == '__main__':
    unittest.main()
