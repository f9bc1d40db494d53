#!/usr/bin/python3
"""A run of the real vision pipeline, recorded with rosbag, replayed into a fresh tlrps_node (vision from
/vision/workspace) under its own master: TLRPS's full update lists an object, of the right type and
within 3 mm, for every component the camera named in the recording, and nothing else."""
import math
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'lib'))
from runs import free_port  # noqa: E402  (below the ephemeral range: session 19's hung run)

TOPICS = ['/vision/workspace', '/workcell/health', '/joint_states', '/arm/status', '/clock']


class TestVisionBagReplay(unittest.TestCase):

    def test_replayed_camera_gives_the_same_world(self):
        rospy.init_node('vision_bag_replay_test')
        rospy.wait_for_message('/vision/workspace', rospy.AnyMsg, timeout=60)
        work = tempfile.mkdtemp(prefix='vision_bag_')
        bag_path = os.path.join(work, 'vision.bag')
        # 6 s of wall time once recording runs (30 s of plant time at 5 x); rosbag ends the bag itself
        subprocess.run(['rosbag', 'record', '--duration=6', '-O', bag_path] + TOPICS, check=True, timeout=90,
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.assertTrue(os.path.exists(bag_path), 'rosbag record wrote no file')
        frames = []
        with rosbag.Bag(bag_path) as bag:
            for _, msg, _ in bag.read_messages(topics=['/vision/workspace']):
                frames.append(msg)
        self.assertGreater(len(frames), 20, 'the camera ran while recording')
        seen = [(d.type, d.x, d.y) for d in frames[-1].detections if d.type != 'unknown']
        self.assertGreaterEqual(len(seen), 6)

        # the replay, under a master of its own
        port = free_port()
        env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
        procs = [subprocess.Popen(['roscore', '-p', str(port)], env=env, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)]
        try:
            deadline = time.time() + 30
            while subprocess.run(['rosparam', 'set', '/use_sim_time', 'true'], env=env,
                                 stderr=subprocess.DEVNULL).returncode != 0 and time.time() < deadline:
                time.sleep(0.2)
            out_path = os.path.join(work, 'updates.bag')
            procs.append(subprocess.Popen(['rosrun', 'tlrps_control', 'tlrps_node', '_vision:=ros',
                                           '_home_at_start:=false', '_marker_rate:=0'], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            procs.append(subprocess.Popen(['rosbag', 'record', '-O', out_path, '/tlrps/update'], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
            deadline = time.time() + 60   # both subscribed before the bag plays
            while time.time() < deadline and not os.path.exists(out_path + '.active'):
                time.sleep(0.2)
            time.sleep(2.0)
            subprocess.run(['rosbag', 'play', '--clock', '-q', bag_path], env=env, check=True, timeout=120,
                           stdout=subprocess.DEVNULL)
            time.sleep(2.0)
        finally:
            for p in reversed(procs):
                p.send_signal(signal.SIGINT)
            for p in reversed(procs):
                try:
                    p.wait(timeout=20)
                except subprocess.TimeoutExpired:
                    p.kill()
        self.assertTrue(os.path.exists(out_path), 'the replay\'s updates were not recorded')
        model = {}
        with rosbag.Bag(out_path) as bag:
            for _, u, _ in bag.read_messages(topics=['/tlrps/update']):
                for c in u.changes:
                    if c.kind in (0, 1) and c.object != 'workcell':
                        model[c.object] = (model.get(c.object, (c.type, 0, 0))[0] if c.kind == 1 else c.type, c.x, c.y)
                    elif c.kind == 2:
                        model.pop(c.object, None)
        self.assertTrue(model, 'the replayed TLRPS published its world model')
        for t, x, y in seen:
            near = [o for o, (ty, ox, oy) in model.items() if ty == t and math.hypot(ox - x, oy - y) < 0.003]
            self.assertTrue(near, '%s at (%.3f, %.3f) seen by the camera, missing in the replay: %s' % (t, x, y, model))
        self.assertEqual(len(model), len(seen), 'nothing else: %s' % sorted(model))


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'vision_bag_replay', TestVisionBagReplay)
