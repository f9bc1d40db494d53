#!/usr/bin/python3
"""tlrps_node killed (SIGKILL) with an object in the hand, in the whole live workcell (arm_sim,
truth_vision over LCM, tlrps_node, csr_node, the metrics) at 10 x real time; roslaunch respawns it.
Then the same for arm_sim, the plant itself: it carries on from its own state file.

The new tlrps_node carries on from the state file the killed one left: its first full update names
every object by the id it had, the command it was carrying out gets exactly one report (REJECTED,
NOT_READY: send it again, naming what the hand holds), CSR carries on and finishes a put-in after it,
no id is given twice, and the ground-truth metrics lose track of no component."""
import os
import signal
import time
import unittest
import xmlrpc.client

import rosgraph
import rospy
import rostest
from rosgraph_msgs.msg import Clock
from workcell_msgs.msg import ObjectChange, SimState, TaskCommand, TaskReport, WorkcellMetrics, WorldUpdate


class Seen(object):
    def __init__(self):
        self.commands, self.reports, self.fulls = [], [], []
        self.ids = set()          # every id TLRPS has named
        self.added_twice = []     # incremental Adds of an id already named
        self.objects = None
        self.metrics = None
        rospy.Subscriber('/tlrps/command', TaskCommand, self.commands.append)
        rospy.Subscriber('/tlrps/report', TaskReport, self.reports.append)
        rospy.Subscriber('/tlrps/update', WorldUpdate, self.on_update, queue_size=100)
        self.truths = []   # (receipt order) every ground truth: the first of a respawned arm_sim is looked at
        rospy.Subscriber('/sim/objects', SimState, self.on_truth)
        rospy.Subscriber('/metrics', WorkcellMetrics, lambda m: setattr(self, 'metrics', m))
        self.clock, self.clock_back = None, []
        rospy.Subscriber('/clock', Clock, self.on_clock)

    def on_clock(self, msg):
        if self.clock is not None and msg.clock < self.clock:
            self.clock_back.append((self.clock.to_sec(), msg.clock.to_sec()))
        self.clock = msg.clock

    def on_update(self, msg):
        names = set(c.object for c in msg.changes if c.kind == ObjectChange.ADD and c.object != 'workcell')
        if msg.full:
            self.fulls.append((time.time(), names))
        else:
            self.added_twice += sorted(names & self.ids)
        self.ids |= names

    def on_truth(self, msg):
        self.objects = msg
        self.truths.append(msg)

    def held(self, truth=None):
        truth = truth if truth is not None else self.objects
        return [o.id for o in (truth.objects if truth else []) if o.held]

    def first_truth_from(self, index):
        later = list(self.truths)[index:]
        return later[0] if later else None


def wait(predicate, timeout, what):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError('timed out (%.0f s) waiting for %s' % (timeout, what))


def pid_of(node):
    api = rosgraph.Master('/restart_test').lookupNode(node)
    code, _, pid = xmlrpc.client.ServerProxy(api).getPid('/restart_test')
    assert code == 1, 'no pid from %s' % node
    return pid


class TestRestart(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('restart_test')
        cls.seen = Seen()

    def test_a_killed_tlrps_carries_on_under_the_same_ids(self):
        seen = self.seen
        wait(lambda: seen.fulls, 120.0, 'the first full update')
        # a put-in under way, its object in the hand: killed at once (a put-in holds its object for
        # a few plant seconds, a few tenths of a second here)
        old = pid_of('/tlrps')
        wait(lambda: seen.held() and seen.commands and len(seen.reports) < len(seen.commands), 240.0,
             'a command under way with an object in the hand')
        in_flight = seen.commands[-1]
        held = seen.held()
        known = set(seen.ids)
        fulls = len(seen.fulls)
        os.kill(old, signal.SIGKILL)
        self.assertTrue(held, 'an object in the hand as tlrps_node was killed')
        # roslaunch respawns it; it carries on from its state file
        wait(lambda: len(seen.fulls) > fulls, 120.0, 'the full update of the respawned tlrps_node')
        self.assertNotEqual(pid_of('/tlrps'), old)
        first = seen.fulls[fulls][1]
        self.assertEqual(first, known, 'the respawned TLRPS names every object by the id it had')
        wait(lambda: any(r.command_id == in_flight.id for r in seen.reports), 60.0,
             'the report of the command under way')
        mine = [r for r in seen.reports if r.command_id == in_flight.id]
        self.assertEqual(len(mine), 1, [r.detail for r in mine])
        self.assertEqual(mine[0].outcome, TaskReport.REJECTED, mine[0].detail)
        self.assertEqual(mine[0].rejection, TaskReport.REJECTED_NOT_READY, mine[0].detail)
        self.assertIn('restarted', mine[0].detail)
        print('held when killed: %s; the report: %s' % (held, mine[0].detail))
        self.carries_on(seen)
        self.assertEqual(seen.added_twice, [], 'no id given twice')

    def test_b_a_killed_arm_sim_carries_on_with_the_same_world(self):
        # the plant itself (SIGKILL), with an object in the hand: the respawned arm_sim carries on from
        # its state file: the same objects under the same ids, the same one in the hand, the clock never
        # back; TLRPS and CSR carry on and a command is done after it
        seen = self.seen
        old = pid_of('/arm_sim')
        wait(lambda: seen.held() and seen.commands and len(seen.reports) < len(seen.commands), 240.0,
             'a command under way with an object in the hand')
        before = dict((o.id, o) for o in seen.objects.objects)
        held = seen.held()
        stamp = seen.objects.header.stamp
        os.kill(old, signal.SIGKILL)
        self.assertTrue(held, 'an object in the hand as arm_sim was killed')
        wait(lambda: pid_of_or_none('/arm_sim') not in (None, old), 60.0, 'the respawned arm_sim')
        index = len(seen.truths)   # the old one is long dead (respawned a second after): all later is the new one's
        wait(lambda: seen.objects.header.stamp > stamp and len(seen.truths) > index, 60.0, 'its ground truth')
        # its first ground truth: what it carried on with (TLRPS, finding the motion under way lost, may
        # then put the object back, and let it go, within the second that follows)
        first = seen.first_truth_from(index)
        self.assertEqual(seen.held(first), held, 'the same object in the hand')
        time.sleep(1.0)
        after = dict((o.id, o) for o in seen.objects.objects)
        self.assertEqual(sorted(set(before) - set(after)), [], 'every object still there under its id')
        # the spare supply may have brought one since: under a fresh id (the ids given survive too)
        for oid in set(after) - set(before):
            kind, k = oid.rsplit('-', 1)
            given = [int(o.rsplit('-', 1)[1]) for o in before if o.rsplit('-', 1)[0] == kind]
            self.assertGreater(int(k), max(given or [0]), '%s: an id given before the restart' % oid)
        for oid, o in before.items():
            if not o.held:
                self.assertAlmostEqual(after[oid].x, o.x, delta=0.002, msg=oid)
                self.assertAlmostEqual(after[oid].y, o.y, delta=0.002, msg=oid)
                if o.failed:  # (a part may fail while the plant is down: its clock goes on)
                    self.assertTrue(after[oid].failed, oid)
        self.assertEqual(seen.clock_back, [], 'the clock never went back')
        print('held when arm_sim was killed: %s' % held)
        self.carries_on(seen)

    def carries_on(self, seen):
        """After a restart: CSR carries on (a later command of its own done), every command has had one
        report, and the metrics account for every component."""
        n = len(seen.commands)
        wait(lambda: any(r.outcome == TaskReport.DONE and r.command_id in [c.id for c in seen.commands[n - 1:]]
                         for r in seen.reports), 240.0, 'a command done after the restart')
        answered = {}
        for r in seen.reports:
            answered[r.command_id] = answered.get(r.command_id, 0) + 1
        self.assertTrue(all(v == 1 for v in answered.values()), answered)
        # lost_track is of each moment: just after a release, before CSR has the report, the part lies
        # where CSR does not yet have it. What is really lost stays lost.
        wait(lambda: seen.metrics is not None and seen.metrics.lost_track == 0, 30.0,
             'the metrics to account for every component (lost_track %s)' %
             (seen.metrics.lost_track if seen.metrics is not None else '-'))


def pid_of_or_none(node):
    try:
        return pid_of(node)
    except Exception:  # not registered (yet), or gone
        return None


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'restart', TestRestart)
