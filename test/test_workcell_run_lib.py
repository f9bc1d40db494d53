#!/usr/bin/python3
"""scripts/lib/workcell_run.py: the NAME:=VALUE arguments it passes on to workcell.launch are checked
before anything starts: a malformed one, or one the runner sets from its own options, is named."""
import os
import subprocess
import sys
import tempfile
import unittest

LIB = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'lib')
sys.path.insert(0, LIB)
from workcell_run import launch_args_problem  # noqa: E402


class TestLaunchArgs(unittest.TestCase):

    def test_well_formed_arguments_pass(self):
        self.assertEqual(launch_args_problem([]), '')
        self.assertEqual(launch_args_problem(['home_idle:=1', 'check_step:=0.0004', 'record_cycles:=']), '')

    def test_a_malformed_argument_is_named(self):
        for item in ['home_idle=1', 'home_idle', ':=1', 'home idle:=1', '--home_idle:=1']:
            problem = launch_args_problem(['check_step:=0', item])
            self.assertIn(repr(item), problem, item)
            self.assertIn('NAME:=VALUE', problem)

    def test_an_argument_the_runner_sets_is_refused(self):
        for item in ['policy:=fifo', 'real_time_factor:=50', 'lcm_url:=udpm://239.255.76.67:7667']:
            problem = launch_args_problem([item])
            self.assertIn(item.split(':=')[0] + ' is set by this runner', problem)

    def test_the_runner_exits_with_the_problem_before_it_starts_anything(self):
        with tempfile.TemporaryDirectory() as d:
            scenario = os.path.join(d, 's.yaml')
            open(scenario, 'w').write('scenario: {}\n')
            out = os.path.join(d, 'out')
            p = subprocess.run([sys.executable, os.path.join(LIB, 'workcell_run.py'), scenario, '--out', out,
                                'policy:=fifo'], capture_output=True, text=True, timeout=60)
            self.assertEqual(p.returncode, 2, p.stderr)
            self.assertIn('policy is set by this runner', p.stderr)
            self.assertFalse(os.path.exists(out), 'nothing made before the arguments are checked')


if __name__ == '__main__':
    unittest.main()
