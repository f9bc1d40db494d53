#!/usr/bin/python3
"""The short soak: scripts/lib/soak.py for 300 simulated seconds of the default scenario with its external
agents ten times as busy, the camera and the classifier in the loop. No node dies, no exception in a
log, CSR's belief and the ground truth agree on every object at the end, no component lost track of,
and each node's memory was sampled (its growth is judged by the long soak, scripts/soak, after ten
simulated minutes: too early here)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

import rostest

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))  # test/ is linked into src/


class TestSoak(unittest.TestCase):

    def test_five_minutes(self):
        out = tempfile.mkdtemp(prefix='soak_test_')
        p = subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'lib', 'soak.py'), '--root', ROOT,
                            '--seconds', '300', '--settle', '100', '--speed', '20', '--memory-period', '1',
                            '--out', out],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=280)
        text = p.stdout.decode(errors='replace')
        print(text)
        with open(os.path.join(out, 'soak.json')) as f:
            report = json.load(f)
        goals = report['goals']
        for name in ('run reached its end', 'nodes died', 'exceptions in the logs', "CSR's belief = ground truth",
                     'components lost track of'):
            self.assertTrue(goals[name]['met'], '%s: %s\n%s' % (name, goals[name]['measured'], text[-3000:]))
        nodes = set(report['memory_kb'] or {})
        for node in ('arm_sim', 'camera_sim', 'classifier', 'tlrps', 'csr', 'workcell_metrics'):
            self.assertIn(node, nodes, 'memory sampled for every node')
        self.assertGreater(report['metrics']['failures'] + report['metrics']['repairs'], 0, 'the workcell did work')


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'soak', TestSoak)
