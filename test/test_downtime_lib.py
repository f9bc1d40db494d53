#!/usr/bin/python3
"""scripts/lib/downtime.py: each second a compartment is down goes to one cause (unseen, arm on it, no
spare, arm elsewhere, arm idle), and the causes add up to the down time the ground truth shows."""
import os
import sys
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'lib'))
from downtime import CAUSES, Downtime  # noqa: E402


class Obj(object):
    def __init__(self, oid, type_name, compartment='', failed=False, x=0.0, y=0.0, held=False):
        self.id, self.type, self.compartment, self.failed = oid, type_name, compartment, failed
        self.x, self.y, self.held = x, y, held


class Area(object):
    def __init__(self, x0, x1, y0, y1):
        self.box = (x0, x1, y0, y1)

    def contains(self, x, y):
        return self.box[0] <= x <= self.box[1] and self.box[2] <= y <= self.box[3]


STAGING = Area(0.0, 0.2, 0.17, 0.27)


def cell(**kw):
    return Downtime(dict(kw), [STAGING])


class TestDowntime(unittest.TestCase):

    def assertSeconds(self, d, **want):
        got = dict((c.replace(' ', '_'), round(s, 6)) for c, s in d.seconds.items())
        self.assertEqual(got, dict((c.replace(' ', '_'), float(want.get(c.replace(' ', '_'), 0.0))) for c in CAUSES))

    def test_one_repair_goes_through_every_cause_in_turn(self):
        d = cell(A=['box'])
        d.observe(0.0, [Obj('box-1', 'box', 'A')])
        d.observe(10.0, [Obj('box-1', 'box', 'A', failed=True)])      # breaks at 10
        d.fail(13.0, 'A')                                               # told at 13: 3 s unseen
        d.command(14.0, 1, 'A')                                         # 1 s with the arm idle
        d.observe(20.0, [Obj('box-1', 'box', x=0.1, y=-0.2, failed=True)])   # in the scrap area
        d.report(22.0, 1)                                               # 8 s of the arm on it
        d.observe(30.0, [Obj('box-1', 'box', x=0.1, y=-0.2, failed=True), Obj('box-2', 'box', x=0.1, y=0.2)])
        d.command(32.0, 2, 'A')                                         # no spare 22-30, idle 30-32
        d.observe(38.0, [Obj('box-1', 'box', x=0.1, y=-0.2, failed=True), Obj('box-2', 'box', 'A')])
        d.report(39.0, 2)
        d.finish(50.0)
        self.assertSeconds(d, unseen=3, arm_on_it=14, no_spare=8, arm_idle=3)
        self.assertAlmostEqual(sum(d.shares().values()), 28.0 / 50.0, places=4)

    def test_a_compartment_the_arm_could_serve_while_it_serves_another_waits_on_the_arm(self):
        d = cell(A=['box'], B=['cylinder'])
        d.observe(0.0, [Obj('box-1', 'box', 'A', failed=True), Obj('cylinder-1', 'cylinder', 'B', failed=True)])
        d.fail(0.0, 'A')
        d.fail(0.0, 'B')
        d.command(0.0, 1, 'A')
        d.report(10.0, 1)
        d.finish(10.0)
        self.assertSeconds(d, arm_on_it=10, arm_elsewhere=10)

    def test_a_spare_of_another_type_is_no_spare_and_a_held_or_failed_one_is_none(self):
        d = cell(A=['box'])
        d.observe(0.0, [Obj('cylinder-1', 'cylinder', x=0.1, y=0.2), Obj('box-1', 'box', x=0.1, y=0.2, failed=True),
                        Obj('box-2', 'box', x=0.1, y=0.2, held=True), Obj('box-3', 'box', x=0.4, y=0.0)])
        d.finish(5.0)
        self.assertSeconds(d, no_spare=5)
        d.observe(5.0, [Obj('box-2', 'box', x=0.1, y=0.2)])
        d.finish(7.0)
        self.assertSeconds(d, no_spare=5, arm_idle=2)

    def test_a_hidden_failure_is_unseen_until_told_and_an_operating_one_counts_nothing(self):
        d = cell(A=['box'], B=['box'])
        d.observe(0.0, [Obj('box-1', 'box', 'A'), Obj('box-2', 'box', 'B')])
        d.hidden_failure(4.0, 'box-1')                                  # the plant still shows it working
        d.observe(6.0, [Obj('box-1', 'box', 'A'), Obj('box-2', 'box', 'B')])
        d.observe(9.0, [Obj('box-1', 'box', 'A', failed=True), Obj('box-2', 'box', 'B')])   # the self-test
        d.fail(10.0, 'A')
        d.finish(12.0)
        self.assertSeconds(d, unseen=6, arm_idle=2)

    def test_a_fail_heard_before_the_picture_of_the_failure_is_not_undone_by_an_older_picture(self):
        d = cell(A=['box'])
        d.observe(0.0, [Obj('box-1', 'box', 'A')])
        d.fail(5.0, 'A')                                                # the Fail before the snapshot of 5
        d.observe(5.0, [Obj('box-1', 'box', 'A')])                      # stamped no later than the Fail
        d.observe(5.0, [Obj('box-1', 'box', 'A', failed=True)])
        d.finish(8.0)
        self.assertSeconds(d, arm_idle=3)
        # operating again after the Fail: the next failure is unseen until told again
        d.observe(9.0, [Obj('box-2', 'box', 'A')])
        d.observe(12.0, [Obj('box-2', 'box', 'A', failed=True)])
        d.finish(14.0)
        self.assertSeconds(d, arm_idle=4, unseen=2)

    def test_a_command_for_no_compartment_keeps_the_arm_busy(self):
        d = cell(A=['box'])
        d.observe(0.0, [Obj('box-2', 'box', x=0.1, y=0.2)])
        d.command(0.0, 7, '')                                           # a spare to the store, say
        d.report(4.0, 7)
        d.finish(6.0)
        self.assertSeconds(d, arm_elsewhere=4, arm_idle=2)


if __name__ == '__main__':
    unittest.main()
