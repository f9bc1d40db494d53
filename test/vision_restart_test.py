#!/usr/bin/python3
"""The camera and the classifier killed (SIGKILL) while the arm works, in the whole live workcell with
the simulated camera and the trained classifier at 10 x real time; roslaunch respawns both.

While they are down TLRPS gets no picture: it must not delete what it can no longer see, nor add it
again under a new name when pictures come back. What must hold: pictures come again (new pids), no
Delete (nobody takes anything away in this scenario), no id given twice, every command gets exactly one
report, CSR carries on (a command DONE after the restart), and the metrics lose track of nothing."""
import os
import signal
import time
import unittest

import rospy
import rostest
from workcell_msgs.msg import ObjectChange, TaskReport, WorkspaceDescription, WorldUpdate

from restart_test import Seen, pid_of, wait


class TestVisionRestart(unittest.TestCase):

    def test_a_killed_camera_and_classifier_come_back_and_nothing_is_lost(self):
        rospy.init_node('restart_test')
        seen = Seen()
        frames = []
        rospy.Subscriber('/vision/workspace', WorkspaceDescription, lambda m: frames.append(time.time()))
        deletes = []
        rospy.Subscriber('/tlrps/update', WorldUpdate,
                         lambda m: deletes.extend(c.object for c in m.changes if c.kind == ObjectChange.DELETE),
                         queue_size=100)
        wait(lambda: seen.fulls, 120.0, 'the first full update')
        # the arm at work: a command under way
        wait(lambda: seen.commands and len(seen.reports) < len(seen.commands), 240.0, 'a command under way')
        known = set(seen.ids)
        cams = (pid_of('/camera_sim'), pid_of('/classifier'))
        for pid in cams:
            os.kill(pid, signal.SIGKILL)
        killed_at = time.time()
        time.sleep(3.0)   # 30 s of plant time without a picture
        wait(lambda: frames and frames[-1] > killed_at + 3.0, 60.0, 'pictures from the respawned camera and classifier')
        self.assertNotEqual(pid_of('/camera_sim'), cams[0])
        self.assertNotEqual(pid_of('/classifier'), cams[1])
        # CSR carries on: a command of its own done after the pictures came back
        n = len(seen.commands)
        wait(lambda: any(r.outcome == TaskReport.DONE and r.command_id in [c.id for c in seen.commands[max(0, n - 1):]]
                         for r in seen.reports), 240.0, 'a command done after the restart')
        self.assertEqual(seen.added_twice, [], 'no id given twice')
        self.assertEqual(deletes, [], 'no Delete: nobody takes anything away in this scenario')
        self.assertTrue(known <= seen.ids)
        answered = {}
        for r in seen.reports:
            answered[r.command_id] = answered.get(r.command_id, 0) + 1
        self.assertTrue(all(v == 1 for v in answered.values()), answered)
        self.assertEqual([r.detail for r in seen.reports if r.outcome != TaskReport.DONE], [],
                         'no exception: the outage changed nothing the arm relied on')
        # lost_track is of each moment: just after a release, before CSR has the report, the part lies
        # where CSR does not yet have it. What is really lost stays lost.
        wait(lambda: seen.metrics is not None and seen.metrics.lost_track == 0, 30.0,
             'the metrics to account for every component (lost_track %s)' %
             (seen.metrics.lost_track if seen.metrics is not None else '-'))


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'vision_restart', TestVisionRestart)
