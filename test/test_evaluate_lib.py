#!/usr/bin/python3
"""scripts/lib/evaluate.py's bounds of a scenario from its runs (no ROS): busy, whose lifetimes are all
exponential, is bounded by the arm's queue at the least motion bound of any run's deinstalls and
installs; wear-out, whose routine swaps pay, has no such row; runs without the least times (those of
an older result.json) give none either."""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', 'scripts', 'lib'))
import evaluate  # noqa: E402
from disturbance_agent import bounds  # noqa: E402

SCENARIOS = os.path.join(HERE, '..', 'src', 'workcell_description', 'config', 'scenarios')


def fake_run(seed, least, mean=(9.0, 10.5)):
    """The parts of a run's result.json the bounds read: a run in which nothing failed and plenty of
    spares came, so that only the arm can be the limit."""
    r = {'seed': seed, 'status': 0, 'policy': 'csr',
         'command_seconds': {'put-in': mean[0], 'put-at': mean[1]},
         'failure_times': [], 'spare_times': [20.0 * i for i in range(1, 90)]}
    if least is not None:
        r['command_bound_least'] = {'put-in': least[0], 'put-at': least[1]}
    return r


class TestArmQueueRow(unittest.TestCase):

    def bounds_of(self, name, runs):
        f = evaluate.scenario_facts(os.path.join(SCENARIOS, name + '.yaml'))
        took = [sum(r['command_seconds'].values()) / 2.0 for r in runs]
        return f, evaluate.scenario_bounds(f, 1800.0, 2.0 * sum(took) / len(took), runs, None)

    def test_busy_is_bounded_by_the_arm_at_its_least_times(self):
        runs = [fake_run(1, (6.0, 7.5)), fake_run(2, (5.5, 8.0))]
        f, b = self.bounds_of('busy', runs)
        rows = [k for k in b if k.startswith('arm queue (')]
        self.assertEqual(len(rows), 1, list(b))
        self.assertIn('installs 5.5 s, deinstalls 7.5 s', rows[0])
        expected = bounds.arm_queue(9, 240.0, 5.5, 7.5, 1800.0, working0=f['installed'], empty0=9 - f['installed'])
        self.assertAlmostEqual(b[rows[0]], expected)
        self.assertLess(b[rows[0]], 0.97)
        # nothing failed in the runs, so their oracles are 1: the arm is each run's bound
        self.assertAlmostEqual(b['BOUND'], expected)
        self.assertTrue(any(k.startswith('arm queue at the mean') for k in b), list(b))

    def test_wearout_has_no_arm_queue(self):
        _, b = self.bounds_of('wearout', [fake_run(1, (6.0, 7.5))])
        self.assertFalse([k for k in b if k.startswith('arm queue')], list(b))

    def test_runs_without_the_least_times_give_no_arm_queue(self):
        _, b = self.bounds_of('busy', [fake_run(1, None)])
        self.assertFalse([k for k in b if k.startswith('arm queue')], list(b))


if __name__ == '__main__':
    unittest.main()
