#!/usr/bin/python3
"""The user's record-and-replay commands on a run this test records: a short run of the whole workcell
(the camera and the classifier, 10 x) with run.bag (workcell.launch record:=true, as scripts/demo
records it); then scripts/replay's two modes on that bag. The fresh csr_node issues the recorded
commands; the fresh tlrps_node, fed the recorded camera, describes the recorded world. A tolerance no
camera meets makes the vision replay say DIFFERENT, with the first difference."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import rostest

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))  # test/ is linked into src/
LIB = os.path.join(ROOT, 'scripts', 'lib')


def run(args, timeout):
    p = subprocess.run([sys.executable] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout)
    text = p.stdout.decode(errors='replace')
    print(text)
    return p.returncode, text


class TestReplay(unittest.TestCase):

    def test_a_recorded_run_replays_into_fresh_nodes(self):
        out = tempfile.mkdtemp(prefix='replay_test_')
        scenario = os.path.join(ROOT, 'test', 'config', 'repair.yaml')  # a break at 20 s: commands to replay
        code, text = run([os.path.join(LIB, 'workcell_run.py'), scenario, '--seconds', '150', '--speed', '10',
                          '--vision', 'camera', '--bag', '--out', out], timeout=400)
        self.assertEqual(code, 0, text[-2000:])
        bag = os.path.join(out, 'run.bag')
        self.assertTrue(os.path.isfile(bag), 'no run.bag')
        with open(os.path.join(out, 'result.json')) as f:
            result = json.load(f)
        self.assertGreaterEqual(result['commands'], 2, 'the run had commands to replay')

        code, text = run([os.path.join(LIB, 'replay.py'), bag, '--rate', '5'], timeout=300)
        self.assertEqual(code, 0, text[-2000:])
        self.assertIn('replay: IDENTICAL: the', text)

        code, text = run([os.path.join(LIB, 'replay.py'), bag, '--vision', '--rate', '5'], timeout=300)
        self.assertEqual(code, 0, text[-2000:])
        self.assertIn('replay: IDENTICAL: the world at the end of the bag', text)

        # to a tenth of a micrometre: the world model's pose of an object at rest is the mean of its
        # detections, the same frames in both (until session 20 it kept the detection it was added or
        # last moved with, and the recorded TLRPS, which carried out the commands, differed by
        # detection noise: a replay then passed at 5 mm and failed at 1e-7 m; the unit tests of
        # compare_worlds keep the DIFFERENT verdict's first difference)
        code, text = run([os.path.join(LIB, 'replay.py'), bag, '--vision', '--rate', '5', '--tolerance', '1e-7'],
                         timeout=300)
        self.assertEqual(code, 0, text[-2000:])
        self.assertIn('replay: IDENTICAL: the world at the end of the bag', text)

        code, text = run([os.path.join(LIB, 'replay.py'), os.path.join(out, 'no.bag')], timeout=60)
        self.assertEqual(code, 2, text)
        self.assertIn('replay: no bag', text)


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'replay', TestReplay)
