"""The availability bounds (no ROS) against cases computed by hand."""
import math
import os
import sys
import unittest

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'src'))
from disturbance_agent import bounds  # noqa: E402


class TestFlowBound(unittest.TestCase):

    def test_the_smallest_of_the_three_limits(self):
        # 9 compartments, MTTF 900 s: they need 0.01 spares/s; 0.004 arrive: 0.4
        self.assertAlmostEqual(bounds.flow_bound(9, 900.0, 0.004, 30.0), 0.4)
        # plenty of spares, the arm (30 s a repair) keeps up with 1/(9 * 0.01 * 30) = 0.37 of them
        self.assertAlmostEqual(bounds.flow_bound(9, 100.0, 1.0, 30.0), 100.0 / (9 * 30.0))
        self.assertEqual(bounds.flow_bound(9, 1e6, 1.0, 1.0), 1.0)

    def test_the_finite_horizon_counts_what_is_there_at_the_start(self):
        # no spares arriving: 9 working and 3 in stock, MTTF 900 s, over 900 s: each gives at most
        # (1 - e^-1) 900 s, so 12 (1 - e^-1) 900 / (9 x 900)
        self.assertAlmostEqual(bounds.flow_bound(9, 900.0, 0.0, 30.0, horizon=900.0, working0=9, stock0=3),
                               min(1.0, 12 * (1 - math.exp(-1.0)) / 9.0))
        # one compartment, nothing in stock, spares arriving at 0.01/s, MTTF 100 s, over 1000 s:
        # g = (1 - e^-10) 100; arriving: 0.01 (1000 x 100 - g x 100)
        g = (1 - math.exp(-10.0)) * 100.0
        self.assertAlmostEqual(bounds.flow_bound(1, 100.0, 0.01, 30.0, horizon=1000.0, working0=0, stock0=0),
                               min(1.0, 0.01 * (1000.0 * 100.0 - g * 100.0) / 1000.0))
        # the arm caps the arrivals it can install: one a cycle
        slow = bounds.flow_bound(9, 100.0, 1.0, 50.0, horizon=1000.0, working0=0, stock0=0)
        self.assertAlmostEqual(slow, min(1.0, (1000.0 * 100.0 - (1 - math.exp(-10.0)) * 100.0 * 100.0) / 50.0 / 9000.0))


class TestHorizonBound(unittest.TestCase):

    def test_spares_arriving_slower_than_the_arm_give_the_closed_form(self):
        # nothing in stock, the arm faster than the spares: I(t) = sigma t, the flow formula's own
        mix = [(1.0, 900.0, 'exponential', 1.0)]
        self.assertAlmostEqual(bounds.horizon_bound(9, mix, 0.004, 30.0, 900.0, 7, 0),
                               bounds.flow_bound(9, 900.0, 0.004, 30.0, horizon=900.0, working0=7, stock0=0), places=3)

    def test_the_stock_at_the_start_waits_for_the_arm(self):
        # one empty compartment, one spare in stock, mu = 100 s, a 40 s cycle: the install can be
        # done at 20 s at the soonest. I(t) = min(1, t / 20), so the installs give
        # int_0^20 (t / 20) e^-(T - t)/mu dt + int_20^T e^-(T - t)/mu dt
        mu, a, t = 100.0, 20.0, 300.0
        ramp = math.exp(-t / mu) / a * mu * (math.exp(a / mu) * (a - mu) + mu)
        rest = mu * (1.0 - math.exp(-(t - a) / mu))
        mix = [(1.0, mu, 'exponential', 1.0)]
        got = bounds.horizon_bound(1, mix, 0.0, 2 * a, t, 0, 1, steps=4000)
        self.assertAlmostEqual(got, (ramp + rest) / t, places=4)
        # at once (the old form, no arm) it would be M(T) / T: more
        self.assertGreater(mu * (1.0 - math.exp(-t / mu)) / t, got)

    def test_a_failed_compartment_takes_a_whole_cycle(self):
        # all working at the start, spares aplenty: installs at most one a cycle from 0
        self.assertAlmostEqual(bounds.installs_by(100.0, 1.0, 40.0, 5, 0), 100.0 / 40.0)
        # two empty ones first at one a half cycle (20 s each), then one a cycle
        self.assertAlmostEqual(bounds.installs_by(30.0, 1.0, 40.0, 5, 2), 1.5)
        self.assertAlmostEqual(bounds.installs_by(80.0, 1.0, 40.0, 5, 2), 2 + 40.0 / 40.0)
        # never more than the spares there were
        self.assertAlmostEqual(bounds.installs_by(1000.0, 0.001, 40.0, 2, 2), 3.0)

    def test_wearing_components_give_more_up_time_within_a_short_horizon(self):
        # a Weibull(3) component of mean 600 s rarely fails in its first 300 s: M(300) near 300 s
        m = bounds.expected_uptime(300.0, 600.0, 'weibull', 3.0)
        self.assertGreater(m, 290.0)
        self.assertLess(m, 300.0)
        self.assertLess(bounds.expected_uptime(300.0, 600.0), m)   # the exponential of the same mean
        wear = bounds.horizon_bound(9, [(1.0, 600.0, 'weibull', 3.0)], 0.0, 30.0, 300.0, 9, 0)
        self.assertAlmostEqual(wear, m / 300.0, places=3)


class TestRepairman(unittest.TestCase):

    def test_one_compartment_without_spares_decays_as_its_lifetime(self):
        # one working component, no spares ever: time-average of exp(-t / m) over [0, T]
        m, t = 100.0, 300.0
        got = bounds.repairman(1, m, 0.0, 10.0, t, working0=1, stock0=0, max_stock=0)
        self.assertAlmostEqual(got, m / t * (1.0 - math.exp(-t / m)), places=4)

    def test_the_long_run_of_one_compartment_with_plenty_of_spares(self):
        # always a spare: up mttf, down a repair: mttf / (mttf + tau) in the long run
        got = bounds.repairman(1, 100.0, 0.5, 10.0, 40000.0, working0=1, stock0=5, max_stock=5)
        self.assertAlmostEqual(got, 100.0 / 110.0, places=2)

    def test_it_never_exceeds_the_flow_bound(self):
        for n, mttf, sigma, tau in ((9, 750.0, 0.004, 30.0), (9, 240.0, 0.05, 30.0), (4, 500.0, 0.02, 20.0)):
            exact = bounds.repairman(n, mttf, sigma, tau, 20000.0, working0=n, stock0=0)
            flow = bounds.flow_bound(n, mttf, sigma, tau, horizon=20000.0, working0=n, stock0=0)
            self.assertLessEqual(exact, flow, (n, mttf, sigma, tau))


def simulated_arm_queue(n, mttf, d_in, d_out, horizon, working0, empty0, runs, seed):
    """An event-driven simulation of the same model (one arm, the empty compartments first, then the
    failed ones in the order they failed), independent of the grid: its mean and standard error."""
    rng = np.random.RandomState(seed)
    out = []
    for _ in range(runs):
        t, w, up = 0.0, working0, 0.0
        empty, failed = empty0, n - working0 - empty0
        done_at = None          # when the job the arm is on ends
        while True:
            if done_at is None:
                if empty:
                    empty, done_at = empty - 1, t + d_in
                elif failed:
                    failed, done_at = failed - 1, t + d_in + d_out
            fail_at = t + rng.exponential(mttf / w) if w else float('inf')
            nxt = min(fail_at, done_at if done_at is not None else float('inf'), horizon)
            up += w * (nxt - t)
            t = nxt
            if t >= horizon:
                break
            if t == fail_at:
                w, failed = w - 1, failed + 1
            else:
                w, done_at = w + 1, None
        out.append(up / (n * horizon))
    return float(np.mean(out)), float(np.std(out) / math.sqrt(runs))


class TestArmQueue(unittest.TestCase):

    def test_nothing_is_repaired_within_a_horizon_shorter_than_an_install(self):
        # 2 compartments, one working, one empty, over 4 s with an install of 5 s: only the working
        # one counts, up (1 - e^(-T / mttf)) mttf of the 2 T
        got = bounds.arm_queue(2, 100.0, 5.0, 3.0, 4.0, working0=1, empty0=1, dt=0.1)
        # (the grid counts each step as it starts, erring up by less than a step's failures)
        self.assertAlmostEqual(got, (1 - math.exp(-4.0 / 100.0)) * 100.0 / 8.0, delta=0.001)

    def test_the_long_run_of_one_compartment(self):
        # up a life, down a deinstall and an install: mttf / (mttf + d_out + d_in)
        got = bounds.arm_queue(1, 240.0, 10.0, 10.0, 40000.0, working0=1, dt=1.0)
        self.assertAlmostEqual(got, 240.0 / 260.0, delta=0.002)

    def test_it_agrees_with_a_simulation_of_the_same_queue(self):
        for n, w0, e0, mttf, d_in, d_out, horizon in ((4, 3, 1, 100.0, 6.0, 4.0, 600.0),
                                                      (9, 7, 2, 240.0, 8.0, 9.0, 1800.0)):
            mean, se = simulated_arm_queue(n, mttf, d_in, d_out, horizon, w0, e0, runs=3000, seed=n)
            got = bounds.arm_queue(n, mttf, d_in, d_out, horizon, working0=w0, empty0=e0, dt=0.05)
            self.assertLess(abs(got - mean), 4 * se + 0.002, (n, got, mean, se))

    def test_a_slower_arm_keeps_fewer_working(self):
        figures = [bounds.arm_queue(9, 240.0, d, d, 1800.0, working0=7, empty0=2) for d in (4.0, 8.0, 12.0)]
        self.assertGreater(figures[0], figures[1])
        self.assertGreater(figures[1], figures[2])
        self.assertLess(figures[0], 1.0)

    def test_it_never_exceeds_the_flow_bound_with_spares_at_hand(self):
        for n, mttf, d in ((9, 240.0, 10.0), (4, 100.0, 15.0)):
            flow = bounds.flow_bound(n, mttf, 10.0, 2 * d, horizon=1800.0, working0=n, stock0=0)
            self.assertLessEqual(bounds.arm_queue(n, mttf, d, d, 1800.0, working0=n), flow + 1e-9)

    def test_bad_input_is_named(self):
        with self.assertRaises(ValueError) as cm:
            bounds.arm_queue(3, 100.0, 5.0, 5.0, 100.0, working0=3, empty0=1)
        self.assertIn('3 working and 1 empty of 3', str(cm.exception))
        with self.assertRaises(ValueError) as cm:
            bounds.arm_queue(3, 100.0, 0.1, 5.0, 100.0, working0=3)
        self.assertIn('finer than an install', str(cm.exception))


class TestAgeReplacement(unittest.TestCase):

    def test_replacing_a_wearing_component_early_pays_when_a_failure_costs_more(self):
        t0, a = bounds.age_replacement(1, 600.0, 3.0, 1.0, tau_planned=30.0, tau_failed=300.0)
        self.assertLess(t0, 600.0)
        self.assertGreater(a, 600.0 / (600.0 + 300.0))   # better than running each to failure

    def test_it_never_pays_when_a_failure_costs_no_more_or_lifetimes_do_not_wear(self):
        t0, a = bounds.age_replacement(1, 600.0, 3.0, 1.0, tau_planned=30.0, tau_failed=30.0)
        self.assertEqual(t0, float('inf'))
        self.assertAlmostEqual(a, 600.0 / 630.0, places=2)
        t0, _ = bounds.age_replacement(1, 600.0, 1.0, 1.0, tau_planned=30.0, tau_failed=60.0)
        self.assertEqual(t0, float('inf'))

    def test_scarce_spares_cap_it(self):
        # 9 compartments, 0.004 spares/s, mean life 600 s: at most 0.004 x 600 / 9 = 0.27
        _, a = bounds.age_replacement(9, 600.0, 3.0, 0.004, tau_planned=30.0, tau_failed=60.0)
        self.assertLessEqual(a, 0.004 * 600.0 / 9 + 1e-6)


class TestOracle(unittest.TestCase):

    def test_a_failure_is_refilled_at_the_next_spare(self):
        # 2 compartments, both up; one fails at 10 s, a spare comes at 30 s: down 20 s of 100 x 2
        self.assertAlmostEqual(bounds.oracle(2, 100.0, failures=[10.0], arrivals=[30.0], initially_working=2,
                                             stock0=0), 1.0 - 20.0 / 200.0)

    def test_stock_and_empty_compartments_at_the_start(self):
        # 3 compartments, 1 working, 1 spare in stock: 2 up from the start; the third waits for 50 s
        self.assertAlmostEqual(bounds.oracle(3, 100.0, failures=[], arrivals=[50.0], initially_working=1,
                                             stock0=1), (2 * 100.0 + 50.0) / 300.0)


if __name__ == '__main__':
    unittest.main()


class TestAgeReplacementOverAHorizon(unittest.TestCase):

    def test_no_renewal_fits_in_a_horizon_shorter_than_the_downtime(self):
        # exponential, mean 100 s, 20 s: E[min(X, 20)] = 100 (1 - e^-0.2); a repair takes 30 s
        u = bounds.renewal_uptime(100.0, 'exponential', 1.0, None, 30.0, 30.0, 20.0, dt=0.01)
        self.assertAlmostEqual(u, 100.0 * (1.0 - math.exp(-0.2)), places=2)

    def test_the_long_run_is_the_renewal_reward_figure(self):
        # over many lives the fraction tends to m / (m + tau_p R + tau_f F) (Barlow and Proschan)
        t0, tp, tf = 400.0, 30.0, 150.0
        scale = bounds.weibull_scale(600.0, 3.0)
        ts = np.linspace(0.0, t0, 4001)
        rs = np.exp(-(ts / scale) ** 3)
        m = float(np.sum((rs[1:] + rs[:-1]) * 0.5 * np.diff(ts)))
        want = m / (m + tp * rs[-1] + tf * (1.0 - rs[-1]))
        got = bounds.renewal_uptime(600.0, 'weibull', 3.0, t0, tp, tf, 60000.0, dt=2.0) / 60000.0
        self.assertAlmostEqual(got, want, delta=0.004)

    def test_a_self_test_wait_is_a_failure_cost_that_replacing_early_avoids(self):
        # the wait for the self-test adds half its period on average to every failure
        a = bounds.renewal_uptime(600.0, 'weibull', 3.0, None, 30.0, 30.0, 30000.0, self_test=240.0)
        b = bounds.renewal_uptime(600.0, 'weibull', 3.0, None, 30.0, 150.0, 30000.0)
        self.assertAlmostEqual(a / 30000.0, b / 30000.0, delta=0.003)
        t0, frac = bounds.age_replacement_horizon(600.0, 'weibull', 3.0, 30.0, 30.0, 3600.0, self_test=240.0)
        self.assertIsNotNone(t0)
        self.assertLess(t0, 600.0)
        self.assertGreater(frac, a / 30000.0)
        # no self-test, a planned replacement as long as a repair: never replacing is best
        t0, _ = bounds.age_replacement_horizon(600.0, 'weibull', 3.0, 30.0, 30.0, 3600.0)
        self.assertIsNone(t0)


EXP = {'a': (100.0, 'exponential', 1.0, 0.0)}
WEAR = {'w': (600.0, 'weibull', 3.0, 240.0)}


class TestSparePrice(unittest.TestCase):
    """compartment_values (one compartment, spares at a price) and spare_price_bound (the least over
    the price: Lagrangian relaxation)."""

    def test_a_spare_too_dear_to_use_leaves_the_first_life(self):
        # exponential, mean 100 s, 300 s: never refilled, E[min(X, 300)] = 100 (1 - e^-3); counted
        # from each step's start, so a little more, never less
        new, empty = bounds.compartment_values(EXP, ['a'], 1e6, 300.0, 4.0, dt=0.5)
        want = 100.0 * (1.0 - math.exp(-3.0))
        self.assertGreaterEqual(new['a'], want - 1e-6)
        self.assertLess(new['a'], want + 0.5)
        self.assertEqual(empty, 0.0)

    def test_free_spares_and_no_wear_refill_at_each_failure(self):
        # memoryless: replacing a working component gains nothing, so the best is renewal at failure
        new, empty = bounds.compartment_values(EXP, ['a'], 0.0, 1000.0, 10.0, dt=0.5)
        want = bounds.renewal_uptime(100.0, 'exponential', 1.0, None, 10.0, 10.0, 1000.0, dt=0.5)
        self.assertGreaterEqual(new['a'], want - 1.0)
        self.assertLess(new['a'], want + 0.5 * 10)   # at most a step more for each of about 9 failures
        # an empty compartment is filled at once: a new component from 10 s, the same over 990 s
        later = bounds.renewal_uptime(100.0, 'exponential', 1.0, None, 10.0, 10.0, 990.0, dt=0.5)
        self.assertGreaterEqual(empty, later - 1.0)
        self.assertLess(empty, later + 0.5 * 10)

    def test_watching_the_self_tests_beats_a_fixed_age(self):
        # the best fixed age replacement is one policy of many: the program may also time a swap
        # by the self-tests, so it gets at least as much and here more
        t0, frac = bounds.age_replacement_horizon(600.0, 'weibull', 3.0, 8.0, 8.0, 1800.0, self_test=240.0)
        new, _ = bounds.compartment_values(WEAR, ['w'], 0.0, 1800.0, 8.0, dt=2.0)
        self.assertGreater(new['w'] / 1800.0, frac + 0.005)
        self.assertLessEqual(new['w'], 1800.0)

    def test_the_best_type_a_compartment_takes(self):
        # two types, one lasting ten times longer: a compartment that takes both installs the better
        laws = {'short': (50.0, 'exponential', 1.0, 0.0), 'long': (500.0, 'exponential', 1.0, 0.0)}
        both, _ = bounds.compartment_values(laws, ['short', 'long'], 20.0, 600.0, 5.0, dt=1.0)
        only, _ = bounds.compartment_values(laws, ['short'], 20.0, 600.0, 5.0, dt=1.0)
        self.assertGreater(both['short'], only['short'])

    def test_plenty_of_spares_price_nothing_and_none_leave_the_first_lives(self):
        groups = [(2, ['w'], 'w'), (1, ['w'], None)]
        free, _ = bounds.compartment_values(WEAR, ['w'], 0.0, 1800.0, 8.0)
        a, prices = bounds.spare_price_bound(3, groups, WEAR, {'w': 1000.0}, 1800.0, 8.0)
        new, empty = bounds.compartment_values(WEAR, ['w'], 0.0, 1800.0, 8.0)
        self.assertAlmostEqual(prices['w'], 0.0, places=3)
        self.assertAlmostEqual(a, (2 * new['w'] + empty) / (3 * 1800.0), places=6)
        a0, _ = bounds.spare_price_bound(3, groups, WEAR, {'w': 0.0}, 1800.0, 8.0)
        first = bounds.expected_uptime(1800.0, 600.0, 'weibull', 3.0)
        self.assertAlmostEqual(a0, 2 * first / (3 * 1800.0), delta=0.003)

    def test_fewer_spares_lower_the_bound_and_raise_their_price(self):
        groups = [(3, ['w'], 'w')]
        a, p = [], []
        for spares in (2.0, 6.0, 12.0):
            x, prices = bounds.spare_price_bound(3, groups, WEAR, {'w': spares}, 1800.0, 8.0, dt=4.0)
            a.append(x)
            p.append(prices['w'])
        self.assertLess(a[0], a[1])
        self.assertLess(a[1], a[2])
        self.assertGreater(p[0], p[1])
        self.assertGreater(p[1], p[2])

    def test_the_policy_followed_forward_gives_the_values(self):
        # expected_installs walks the recorded policy forward: its up-time less the price of the
        # spares it expects to use is the value the backward pass found, from new or from empty, with
        # a self-test and with two types
        laws = dict(WEAR, a=EXP['a'])
        for accepts, installed, price in ((['w'], 'w', 71.0), (['w'], None, 30.0), (['a', 'w'], 'a', 50.0)):
            record = {}
            new, empty = bounds.compartment_values(laws, accepts, price, 1800.0, 8.0, record=record)
            used, up = bounds.expected_installs(record, installed)
            spent = sum(price * u.sum() for u in used.values())
            self.assertAlmostEqual(up - spent, new[installed] if installed else empty, places=6)
            self.assertGreater(sum(u.sum() for u in used.values()), 0.5)

    def test_a_spare_that_comes_late_counts_only_from_then(self):
        # one compartment, empty, no stock, lifetimes exponential of mean 1000 s; its one spare comes
        # at 900 s of 1800: installed at once (tau 4 s) it gives E[min(X, 896)] = 1000 (1 - e^-0.896),
        # where one price for the run, blind to when, lets it work from 4 s: 1000 (1 - e^-1.796)
        laws = {'a': (1000.0, 'exponential', 1.0, 0.0)}
        groups = [(1, ['a'], None)]
        timed, _, _ = bounds.timed_spare_price_bound(1, groups, laws, {}, [(900.0, 'a')], 1800.0, 4.0, dt=1.0)
        constant, _ = bounds.spare_price_bound(1, groups, laws, {'a': 1.0}, 1800.0, 4.0, dt=1.0)
        late = 1000.0 * (1.0 - math.exp(-0.896))
        self.assertGreaterEqual(timed * 1800.0, late - 1e-6)
        self.assertLess(timed * 1800.0, late + 2.0)           # the grid counts each step from its start
        self.assertGreater(constant * 1800.0, 1000.0 * (1.0 - math.exp(-1.796)) - 1e-6)
        # every spare there at 0: the same constraint as the constant price's, which the search starts from
        a, prices = bounds.spare_price_bound(1, [(1, ['w'], 'w')], WEAR, {'w': 2.0}, 1800.0, 8.0)
        t2, c2, _ = bounds.timed_spare_price_bound(1, [(1, ['w'], 'w')], WEAR, {'w': 2}, [], 1800.0, 8.0,
                                                   prices=prices)
        self.assertAlmostEqual(c2, a, places=9)
        self.assertLessEqual(t2, c2)

    def test_spares_that_come_late_lower_the_bound_that_knows_when(self):
        # three wearing compartments, the run's six spares: all at the start, or the same six late
        groups = [(3, ['w'], 'w')]
        early, _, _ = bounds.timed_spare_price_bound(3, groups, WEAR, {'w': 6}, [], 1800.0, 8.0, dt=4.0)
        late, _, _ = bounds.timed_spare_price_bound(3, groups, WEAR, {}, [(t, 'w') for t in
                                                                          (1200.0, 1300.0, 1400.0, 1500.0, 1600.0, 1700.0)],
                                                    1800.0, 8.0, dt=4.0)
        self.assertLess(late, early - 0.03)
        # the first lives alone, no spare used: a floor any policy reaches
        first = bounds.expected_uptime(1800.0, 600.0, 'weibull', 3.0)
        self.assertGreater(late, first / 1800.0 - 1e-6)

    def test_the_grid_must_be_finer_than_the_downtime(self):
        with self.assertRaises(ValueError) as cm:
            bounds.compartment_values(WEAR, ['w'], 0.0, 1800.0, 3.0, dt=4.0)
        self.assertIn('dt', str(cm.exception))
