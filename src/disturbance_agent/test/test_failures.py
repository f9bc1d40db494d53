"""The failure sampler: means within 2 % of the MTTF, and a Kolmogorov-Smirnov test does not reject it."""
import math
import os
import unittest

from workcell_description import config

from disturbance_agent.failures import (Breakdowns, FailureSampler, FailureSchedule, cdf, installation_key, shows_at,
                                      weibull_scale)

TYPES = config.load_component_types(os.path.join(config.package_config_dir(), 'component_types.yaml'))
N = 10000
KS_CRITICAL_1PC = 1.628 / math.sqrt(N)   # alpha = 0.01, large n


def ks_statistic(samples, F):
    xs = sorted(samples)
    n = len(xs)
    return max(max((i + 1) / n - F(x), F(x) - i / n) for i, x in enumerate(xs))


class TestSampler(unittest.TestCase):

    def draws(self, type_name, seed=7):
        s = FailureSampler(TYPES, seed)
        return [s.draw(type_name, 'c-%d' % i) for i in range(N)]

    def test_both_distributions_are_in_the_shipped_types(self):
        self.assertEqual(TYPES['box'].distribution, 'exponential')
        self.assertEqual(TYPES['cylinder'].distribution, 'weibull')

    def test_means_within_two_percent(self):
        for name in ('box', 'cylinder', 'triangle'):
            xs = self.draws(name)
            mean = sum(xs) / len(xs)
            self.assertLess(abs(mean - TYPES[name].mttf) / TYPES[name].mttf, 0.02, (name, mean))

    def test_kolmogorov_smirnov_does_not_reject(self):
        for name in ('box', 'cylinder', 'triangle'):
            d = ks_statistic(self.draws(name), lambda t: cdf(TYPES[name], t))
            self.assertLess(d, KS_CRITICAL_1PC, (name, d))

    def test_kolmogorov_smirnov_rejects_the_wrong_distribution(self):
        # the check has teeth: Weibull(k=2) draws against the exponential CDF of the same mean
        exp_cdf = lambda t: 1.0 - math.exp(-t / TYPES['cylinder'].mttf)
        self.assertGreater(ks_statistic(self.draws('cylinder'), exp_cdf), KS_CRITICAL_1PC)

    def test_weibull_scale_gives_the_mean(self):
        self.assertAlmostEqual(weibull_scale(600.0, 1.0), 600.0)
        self.assertAlmostEqual(weibull_scale(600.0, 2.0) * math.gamma(1.5), 600.0)

    def test_reproducible_and_independent_of_order(self):
        a = FailureSampler(TYPES, 3)
        b = FailureSampler(TYPES, 3)
        self.assertEqual(a.draw('box', 'box-1@0.000'), b.draw('box', 'box-1@0.000'))
        b.draw('box', 'box-2@0.000')
        self.assertEqual(a.draw('box', 'box-3@5.000'), b.draw('box', 'box-3@5.000'))
        self.assertNotEqual(FailureSampler(TYPES, 4).draw('box', 'box-1@0.000'), a.draw('box', 'box-1@0.000'))


class TestSchedule(unittest.TestCase):

    def test_installed_components_fail_at_their_drawn_time(self):
        sched = FailureSchedule(FailureSampler(TYPES, 1))
        objs = [('box-1', 'box', 'compartment-1-3', False, 0.0), ('box-2', 'box', '', False, 0.0)]
        self.assertEqual(sched.observe(objs, 0.0), [])
        fails_at = sched.installed['box-1'][1]
        self.assertNotIn('box-2', sched.installed)
        self.assertEqual(sched.observe(objs, fails_at - 0.01), [])
        self.assertEqual(sched.observe(objs, fails_at), ['box-1'])

    def test_failure_time_counts_from_the_install_not_from_when_it_was_seen(self):
        early, late = FailureSchedule(FailureSampler(TYPES, 1)), FailureSchedule(FailureSampler(TYPES, 1))
        early.observe([('box-1', 'box', 'compartment-1-3', False, 5.0)], 5.0)
        late.observe([('box-1', 'box', 'compartment-1-3', False, 5.0)], 40.0)
        self.assertEqual(early.installed['box-1'][1], late.installed['box-1'][1])

    def test_removal_stops_the_clock_and_reinstall_draws_anew(self):
        sched = FailureSchedule(FailureSampler(TYPES, 1))
        sched.observe([('box-1', 'box', 'compartment-1-3', False, 0.0)], 0.0)
        first = sched.installed['box-1'][1]
        sched.observe([('box-1', 'box', '', False, 0.0)], 10.0)
        self.assertNotIn('box-1', sched.installed)
        sched.observe([('box-1', 'box', 'compartment-3-1', False, 20.0)], 20.0)
        self.assertNotEqual(sched.installed['box-1'][1], first)
        sched.observe([('box-1', 'box', 'compartment-3-1', True, 20.0)], 21.0)
        self.assertNotIn('box-1', sched.installed)

    def test_a_component_gets_the_same_life_whenever_it_is_installed(self):
        # two runs of one seed (two policies): box-4 goes in at 100 s in one and 130.25 s in the other,
        # and lives as long in both (common random numbers); its second installation draws anew
        a, b = FailureSchedule(FailureSampler(TYPES, 3)), FailureSchedule(FailureSampler(TYPES, 3))
        a.observe([('box-4', 'box', 'compartment-1-3', False, 100.0)], 100.0)
        b.observe([('box-4', 'box', 'compartment-3-1', False, 130.25)], 131.0)
        life = a.installed['box-4'][1] - 100.0
        self.assertAlmostEqual(b.installed['box-4'][1] - 130.25, life, places=9)
        a.observe([], 150.0)
        a.observe([('box-4', 'box', 'compartment-1-3', False, 160.0)], 160.0)
        self.assertNotAlmostEqual(a.installed['box-4'][1] - 160.0, life, places=3)
        self.assertAlmostEqual(a.installed['box-4'][1] - 160.0,
                               FailureSampler(TYPES, 3).draw('box', installation_key('box-4', 2)), places=9)


if __name__ == '__main__':
    unittest.main()


class FixedSampler(object):
    def __init__(self, life):
        self.life = life

    def draw(self, type_name, key):
        return self.life


class TestHiddenFailures(unittest.TestCase):

    def types(self, self_test):
        t = config.ComponentType('box', None, (0.03, 0.03, 0.04), 600.0, 'exponential', 1.0, 600.0, self_test)
        return {'box': t}

    def test_a_failure_shows_at_the_next_self_test(self):
        self.assertEqual(shows_at(130.0, 0.0), 130.0)
        self.assertEqual(shows_at(130.0, 120.0), 240.0)
        self.assertEqual(shows_at(240.0, 120.0), 240.0)

    def test_hidden_then_broken_at_the_self_test_wherever_it_is_and_only_once(self):
        b = Breakdowns(FailureSchedule(FixedSampler(130.0)), self.types(120.0))
        inside = [('box-1', 'box', 'compartment-1-1', False, 0.0)]
        self.assertEqual(b.step(inside, 100.0), ([], []))
        self.assertEqual(b.step(inside, 131.0), ([('box-1', 130.0, 240.0)], []))
        self.assertEqual(b.step(inside, 135.0), ([], []), 'announced once')
        taken_out = [('box-1', 'box', '', False, None)]           # the arm took it out, unseen
        self.assertEqual(b.step(taken_out, 200.0), ([], []))
        self.assertEqual(b.step(taken_out, 240.0), ([], ['box-1']))
        self.assertEqual(b.step([('box-1', 'box', '', True, None)], 250.0), ([], []))

    def test_without_a_self_test_a_failure_breaks_at_once_and_a_refused_break_goes_again(self):
        b = Breakdowns(FailureSchedule(FixedSampler(130.0)), self.types(0.0))
        inside = [('box-1', 'box', 'compartment-1-1', False, 0.0)]
        self.assertEqual(b.step(inside, 131.0), ([], ['box-1']))
        self.assertEqual(b.step(inside, 131.1), ([], []))
        b.failed_to_break('box-1')
        self.assertEqual(b.step(inside, 131.2), ([], ['box-1']))
