#!/usr/bin/python3
"""The short evaluation: scripts/lib/evaluate.py on the default scenario, one seed, 600 simulated
seconds, policies csr and none; the table has the scenario's bounds and a row per policy, every run
finished, csr's availability is above none's (nothing is repaired without CSR), and the causes of the
down time add up to it; run again with --resume, it keeps both runs and runs nothing. Stopped by SIGTERM, it leaves no node of its runs running."""
import json
import os
import signal
import subprocess
import sys
import tempfile
import time
import unittest

import rostest

ROOT = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))  # test/ is linked into src/


class TestEvaluate(unittest.TestCase):

    def test_the_short_evaluation(self):
        out = tempfile.mkdtemp(prefix='evaluate_test_')
        p = subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'lib', 'evaluate.py'), '--scenarios', 'default',
                            '--policies', 'csr,none', '--seeds', '1', '--seconds', '600', '--speed', '20',
                            '--no-camera', '--jobs', '2', '--out', out], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=280)
        text = p.stdout.decode(errors='replace')
        print(text)
        self.assertEqual(p.returncode, 0, text[-2000:])
        with open(os.path.join(out, 'evaluation.json')) as f:
            report = json.load(f)
        self.assertTrue(os.path.exists(os.path.join(out, 'operating.png')))
        self.assertEqual([s['facts']['name'] for s in report['scenarios']], ['default'])
        sc = report['scenarios'][0]
        for name in ('flow, long run', 'flow, this horizon', 'repairman chain', 'instant-refill oracle (mean of runs)'):
            self.assertIn(name, sc['bounds'])
            self.assertTrue(0.0 <= sc['bounds'][name] <= 1.0, (name, sc['bounds'][name]))
        rows = dict((r['policy'], r) for r in sc['rows'])
        self.assertEqual(sorted(rows), ['csr', 'none'])
        for r in rows.values():
            self.assertEqual(r['runs'], 1, r.get('failed_runs'))
        csr, none = rows['csr']['availability'][0], rows['none']['availability'][0]
        self.assertGreater(csr, none, 'csr %.3f, none %.3f' % (csr, none))
        self.assertEqual(rows['none']['repairs'][0], 0.0, 'nothing is repaired without CSR')
        self.assertIn('default:', text)   # the table was printed
        # where the down time went: the causes account for all of it (one less the availability)
        self.assertIn('where the down time went', text)
        for name, r in rows.items():
            self.assertIsNotNone(r['downtime'], name)
            self.assertAlmostEqual(sum(r['downtime'].values()), 1.0 - r['availability'][0], delta=0.01,
                                   msg='%s: causes %s, availability %.3f' % (name, r['downtime'], r['availability'][0]))
        self.assertEqual(rows['none']['downtime']['arm on it'], 0.0, 'no command without CSR')

        # --resume: the same evaluation again keeps both runs and runs nothing; the figures are the same
        p = subprocess.run([sys.executable, os.path.join(ROOT, 'scripts', 'lib', 'evaluate.py'), '--scenarios', 'default',
                            '--policies', 'csr,none', '--seeds', '1', '--seconds', '600', '--speed', '20',
                            '--no-camera', '--jobs', '2', '--out', out, '--resume'], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, timeout=120)
        again = p.stdout.decode(errors='replace')
        self.assertEqual(p.returncode, 0, again[-2000:])
        self.assertIn('2 runs kept', again)
        self.assertIn('0 to run', again)
        with open(os.path.join(out, 'evaluation.json')) as f:
            resumed = json.load(f)
        self.assertEqual([r['availability'] for r in resumed['scenarios'][0]['rows']],
                         [r['availability'] for r in sc['rows']])

    def test_a_terminated_evaluation_leaves_no_node_running(self):
        # SIGTERM (kill, timeout, a cancelled job) while two runs are going: every master, plant and
        # node of theirs stops (each run's roslaunch is in a session of its own, out of the signal's way)
        out = tempfile.mkdtemp(prefix='evaluate_term_')
        p = subprocess.Popen([sys.executable, os.path.join(ROOT, 'scripts', 'lib', 'evaluate.py'), '--scenarios',
                              'default', '--policies', 'csr,none', '--seeds', '1', '--seconds', '600', '--speed', '5',
                              '--no-camera', '--jobs', '2', '--out', out], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        deadline = time.time() + 60
        while time.time() < deadline and len([c for c in running(out) if 'csr_node' in c]) < 1:
            time.sleep(0.5)
        self.assertTrue(any('csr_node' in c for c in running(out)), 'the runs started their nodes')
        p.send_signal(signal.SIGTERM)
        p.wait(timeout=90)
        deadline = time.time() + 30
        while time.time() < deadline and running(out):
            time.sleep(0.5)
        self.assertEqual(running(out), [], 'processes of the runs still going after the evaluation stopped')


def running(out):
    """The command lines of the processes that name the directory out (each node's __log:= does)."""
    found = []
    for pid in os.listdir('/proc'):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open('/proc/%s/cmdline' % pid, 'rb') as f:
                cmd = f.read().replace(b'\0', b' ').decode(errors='replace')
        except OSError:
            continue
        if out in cmd:
            found.append(cmd)
    return found


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'evaluate', TestEvaluate)
