#!/usr/bin/python3
"""scripts/lib/evaluate.py's bounds of a scenario from its runs (no ROS): busy, whose lifetimes are all
exponential, is bounded by the arm's queue at the least motion bound of any run's deinstalls and
installs; wear-out, whose routine swaps pay, has no such row; runs without the least times (those of
an older result.json) give none either. The bound by the spares' arrival times: one for the runs of
a seed, at the earliest time each spare came in any of them, and each run's bound the least of its
figures."""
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
    r = {'seed': seed, 'status': 0, 'policy': 'csr', 'commands': 100,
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

    def test_busy_with_this_arm_is_bounded_by_the_quickest_mean_of_each_kind(self):
        # the bound takes the arm's measured times: the least mean of each kind over the runs
        # that made ten commands or more (a run that made two says little of the arm)
        few = dict(fake_run(3, (5.0, 6.0), mean=(4.0, 5.0)), commands=2)
        runs = [fake_run(1, (6.0, 7.5), mean=(9.0, 10.5)), fake_run(2, (5.5, 8.0), mean=(8.5, 11.0)), few]
        f, b = self.bounds_of('busy', runs)
        rows = [k for k in b if k.startswith(evaluate.ARM_MEASURED)]
        self.assertEqual(len(rows), 1, list(b))
        self.assertIn('installs 8.5 s, deinstalls 10.5 s', rows[0])
        expected = bounds.arm_queue(9, 240.0, 8.5, 10.5, 1800.0, working0=f['installed'], empty0=9 - f['installed'])
        self.assertAlmostEqual(b[rows[0]], expected)
        strict = bounds.arm_queue(9, 240.0, 5.0, 6.0, 1800.0, working0=f['installed'], empty0=9 - f['installed'])
        self.assertAlmostEqual(b['BOUND'], strict)          # the least motion times: any arm's bound
        self.assertLess(expected, strict)
        self.assertAlmostEqual(b[evaluate.BOUND_ARM], expected)
        self.assertEqual([r['_bound_arm'] for r in runs], [expected] * 3)

    def test_wearout_has_no_arm_queue(self):
        _, b = self.bounds_of('wearout', [fake_run(1, (6.0, 7.5))])
        self.assertFalse([k for k in b if k.startswith('arm queue')], list(b))
        self.assertNotIn(evaluate.BOUND_ARM, b)

    def test_runs_without_the_least_times_give_no_arm_queue(self):
        _, b = self.bounds_of('busy', [fake_run(1, None)])
        self.assertFalse([k for k in b if k.startswith('arm queue')], list(b))



class TestTimedSparePrice(unittest.TestCase):

    def wearout(self):
        return evaluate.scenario_facts(os.path.join(SCENARIOS, 'wearout.yaml'))

    def test_a_single_put_in_may_be_quicker_than_a_mean(self):
        runs = [fake_run(1, (6.0, 7.5), mean=(8.0, 9.0)), fake_run(2, (5.5, 8.0), mean=(7.0, 9.0))]
        self.assertEqual(evaluate.least_install(runs), 5.5)
        self.assertEqual(evaluate.least_install([fake_run(1, None, mean=(8.0, 9.0)),
                                                 fake_run(2, None, mean=(7.0, 9.0))]), 7.0)
        self.assertIsNone(evaluate.least_install([]))

    def test_the_runs_of_a_seed_share_one_bound_at_the_earliest_times(self):
        f = self.wearout()
        a = dict(fake_run(1, (6.0, 7.5)), spare_times=[10.0, 300.0], spare_types=['box', 'cylinder'])
        b = dict(fake_run(1, (6.0, 7.5)), spare_times=[12.0, 296.0], spare_types=['box', 'cylinder'])
        c = dict(fake_run(1, (6.0, 7.5)), spare_times=[11.0], spare_types=['triangle'])   # another supply
        old = fake_run(1, (6.0, 7.5))                                                      # no types
        other = dict(fake_run(2, (6.0, 7.5)), spare_times=[50.0], spare_types=['box'])
        jobs = evaluate.timed_price_inputs(f, 1800.0, [a, b, c, old, other], (0.9, {'box': 50.0}))
        self.assertEqual([len(rs) for rs, _ in jobs], [2, 1, 1])
        self.assertIs(jobs[0][0][0], a)
        args = jobs[0][1]
        self.assertEqual(args[4], [(10.0, 'box'), (296.0, 'cylinder')])
        self.assertEqual(args[6], 6.0)                  # the least install
        self.assertEqual(args[-1], {'box': 50.0})       # from the constant prices
        self.assertEqual(jobs[1][1][4], [(11.0, 'triangle')])
        self.assertEqual(evaluate.timed_price_inputs(f, 1800.0, [a], None), [])

    def test_a_run_is_bounded_by_the_least_of_its_figures(self):
        f = self.wearout()
        runs = [dict(fake_run(1, (6.0, 7.5)), _timed=0.3), dict(fake_run(2, (6.0, 7.5)), _timed=0.4)]
        b = evaluate.scenario_bounds(f, 1800.0, 17.0, runs, (0.95, {'box': 10.0, 'cylinder': 10.0, 'triangle': 10.0}))
        self.assertAlmostEqual(b["spare price by arrival time (each run's own spares)"], 0.35)
        self.assertEqual([r['_bound'] for r in runs], [0.3, 0.4])
        self.assertAlmostEqual(b["BOUND"], 0.35)



class TestMeanDowntime(unittest.TestCase):
    """A row's causes of down time: the mean over the runs that have them."""

    def test_the_mean_of_the_runs_that_have_causes(self):
        a = dict((c, 0.0) for c in evaluate.DOWNTIME_CAUSES)
        b = dict(a)
        a['no spare'], b['no spare'], b['arm idle'] = 0.2, 0.1, 0.04
        d = evaluate.mean_downtime([{'downtime': a}, {'downtime': b}, {'downtime': None}, {}])
        self.assertAlmostEqual(d['no spare'], 0.15)
        self.assertAlmostEqual(d['arm idle'], 0.02)
        self.assertEqual(sorted(d), sorted(evaluate.DOWNTIME_CAUSES))

    def test_runs_without_causes_give_none(self):
        self.assertIsNone(evaluate.mean_downtime([{}, {'downtime': None}]))


class TestResume(unittest.TestCase):
    """--resume keeps a run only if it was run as this evaluation would run it, launch arguments too."""

    def setUp(self):
        import argparse
        import json
        import tempfile
        self.tmp = tempfile.TemporaryDirectory()
        self.args = argparse.Namespace(out=self.tmp.name, seconds=600.0, speed=140.0, camera_speed=100.0,
                                       launch_args=[])
        self.key = (os.path.join(SCENARIOS, 'busy.yaml'), 'csr', 1, 'truth')
        out = evaluate.run_dir(self.args, self.key)
        os.makedirs(out)
        self.result = {'status': 0, 'seconds': 600.0, 'speed': 140.0, 'vision': 'truth', 'policy': 'csr', 'seed': 1}
        self.write = lambda r: json.dump(r, open(os.path.join(out, 'result.json'), 'w'))

    def tearDown(self):
        self.tmp.cleanup()

    def test_a_run_without_launch_arguments_is_kept_for_an_evaluation_without_them(self):
        self.write(self.result)   # an older result.json, before it recorded them
        self.assertIsNotNone(evaluate.finished(self.args, self.key))
        self.write(dict(self.result, launch_args=[]))
        self.assertIsNotNone(evaluate.finished(self.args, self.key))

    def test_a_run_with_other_launch_arguments_runs_again(self):
        self.write(dict(self.result, launch_args=['home_idle:=1']))
        self.assertIsNone(evaluate.finished(self.args, self.key))
        self.args.launch_args = ['home_idle:=1']
        self.assertIsNotNone(evaluate.finished(self.args, self.key))
        self.args.launch_args = ['home_idle:=2']
        self.assertIsNone(evaluate.finished(self.args, self.key))


if __name__ == '__main__':
    unittest.main()
