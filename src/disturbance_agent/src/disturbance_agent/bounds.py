"""Upper bounds on the mission figure (availability: the time-average fraction of compartments
operating) that no scheduler can beat, for a scenario's spare supply, failure rates and the arm's
replace cycle. No ROS here.

  flow_bound       the long-run flow balance (any lifetime distribution): a compartment operates only
                   while a component that arrived as a spare, or was installed at the start, lives in
                   it, and the arm does one replacement at a time:
                   min(1, sigma / (N lambda), 1 / (N lambda E[tau])), lambda = 1 / MTTF; over a finite
                   horizon T the initial stock S0 and the W0 components installed at the start count
                   too: a component installed at t gives at most (1 - exp(-lambda (T - t))) / lambda
                   of up-time within the horizon (exponential lifetimes), the W0 + S0 present from 0
                   and the spares from their arrival at min(sigma, 1 / E[tau]):
                   min(1, ((W0 + S0) g + min(sigma, 1/E[tau]) (T/lambda - g/lambda)) / (N T)),
                   g = (1 - exp(-lambda T)) / lambda.
  repairman        the single-repairman machine-repair model (Gross and Harris, Fundamentals of
                   Queueing Theory, ch. 2.7 and 3, "finite-source queues"): states (working w,
                   spares in stock s); failures at w lambda, spares arrive at sigma up to a stock
                   limit, one repair at a time at rate 1 / E[tau] while a compartment is down and a
                   spare is in stock. Its time-average availability over [0, T] from the initial state
                   is computed exactly by uniformization. Repairing whenever possible is optimal for
                   exponential lifetimes (memoryless: replacing a working component gains nothing).
  age_replacement  the renewal-reward counterpart for wear-out (Barlow and Proschan, Mathematical
                   Theory of Reliability, ch. 4): a component replaced at age t0 or at failure,
                   whichever comes first, operates m(t0) = int_0^t0 R(u) du per cycle, is down tau_p
                   after a planned and tau_f after a failure, and uses one spare a cycle; with spares
                   arriving at sigma the operating fraction is at most
                   min(m / (m + tau_p R + tau_f F), sigma m / N, m / (N tau_cycle)) at the best t0.
  horizon_bound    the same over a finite horizon for any lifetime law (a component is new when
                   installed): (W0 M(T) + int_0^T I(t) R(T - t) dt) / (N T), M(x) = int_0^x R(u) du
                   the expected up-time of a new component within x, I(t) the most installs done by
                   t: min(S0 + sigma t, the arm's), the arm installing into the E0 empty compartments
                   at one a command (tau / 2) and then one a replace cycle (tau: a failed component
                   comes out first).
  age_replacement_horizon  the same policy over the run's finite horizon, from a new component at 0
                   (the renewal equation, solved on a grid): u(T) = E[min(X, t0, T)] +
                   E[u(T - C)], C the cycle: min(X, t0) plus the downtime, tau_p after a planned
                   replacement, tau_f plus the wait for the next self-test after a failure (a
                   hidden failure shows only then). The best t0 (or never) for one compartment with
                   an arm of its own and spares at hand. The best of fixed-age policies only: where
                   failures are hidden, one that times its swaps by the self-tests does better, so
                   it is no bound there (spare_price_bound is).
  spare_price_bound  spares and wear-out together, by Lagrangian relaxation: for prices p_t >= 0 of
                   a spare of each type, up-time <= sum over compartments of the most of
                   E[up - sum_t p_t spares of t used] for that compartment alone
                   (compartment_values: dynamic programming over time and age, hidden failures
                   included) + sum_t p_t E[spares of t there are]; the least over p found.
  timed_spare_price_bound  the same for one run's spare supply, with when each spare came: no
                   policy starts more installs of a type before its k-th arrival than the stock at
                   0 plus k - 1. A multiplier mu_{t,k} >= 0 for each such constraint makes an install
                   of type t at time s cost the sum of the mu of the constraints s falls under (a
                   price that falls as the run's spares come), and the bound is sum over
                   compartments of compartment_values at those prices + sum mu_{t,k} (S0_t + k - 1).
                   The least over mu is searched by projected subgradient descent (Shor; Polyak,
                   Introduction to Optimization, ch. 5.3), the subgradient being the spares each
                   constraint allows less the installs the relaxed policy expects before it
                   (expected_installs: the recorded policy followed forward). This is the
                   Lagrangian relaxation of a weakly coupled dynamic programme (Hawkins 2003;
                   Adelman and Mersereau, Operations Research 56(3), 2008). It knows the run's
                   arrival times in advance, which only loosens it: the spares a seed brings are the
                   same for every policy.
  arm_queue        the arm as the only server, for exponential lifetimes (the machine-interference
                   model with constant service: Gross and Harris, ch. 2.7 and 5, "finite-source
                   queues"): every compartment down is a job for the one arm, a failed one a
                   deinstall and an install (d_out + d_in s), an empty one an install (d_in s). For
                   exponential lifetimes a routine swap of a working component gains nothing, so
                   the jobs are all there is; with every job of its least size the rule that serves
                   the job with the least work left (SRPT: the empty ones first, then in the order
                   of failure, none interrupted) keeps the fewest down at every moment for any
                   failure times (Schrage 1968), and a working compartment fails no sooner for
                   having been repaired sooner (memoryless). Detection is instant and spares
                   unlimited. With d_in and d_out the least each kind of command ever took, no
                   scheduler beats it. Its expectation over [0, T] from the initial state is
                   solved on a time grid (the compartment up the step after its install ends).
  oracle           from a run's own failure and spare-arrival times: each failed or empty
                   compartment is refilled the instant a spare is in stock (no arm time, no
                   detection delay).
"""
import collections
import math

import numpy as np


def weibull_scale(mttf, k):
    """The Weibull scale whose mean is mttf, for shape k."""
    return mttf / math.gamma(1.0 + 1.0 / k)


def survival(t, mttf, distribution='exponential', k=1.0):
    """R(t) = P(lifetime > t)."""
    if distribution == 'weibull':
        return math.exp(-(t / weibull_scale(mttf, k)) ** k)
    return math.exp(-t / mttf)


def expected_uptime(x, mttf, distribution='exponential', k=1.0, steps=400):
    """M(x) = int_0^x R(u) du: the expected up-time of a new component within x seconds."""
    if x <= 0.0:
        return 0.0
    if distribution != 'weibull':
        return mttf * (1.0 - math.exp(-x / mttf))
    h = x / steps
    return h * (0.5 * (1.0 + survival(x, mttf, distribution, k)) +
                sum(survival(i * h, mttf, distribution, k) for i in range(1, steps)))


def installs_by(t, spare_rate, cycle, stock0, empty0, arrivals=None):
    """The most components the arm can have installed by t (s): no more than the spares there were
    (stock0 + spare_rate t, their expected number), and no faster than the arm: an empty compartment
    takes one command (half a replace cycle), a failed one a deinstall and an install (a cycle); the
    empty ones first, as that gives the most. A fluid count, not rounded down: an upper bound."""
    half = 0.5 * cycle
    arm = t / half if t <= empty0 * half else empty0 + (t - empty0 * half) / cycle
    came = spare_rate * t if arrivals is None else sum(1 for a in arrivals if a <= t)
    return min(stock0 + came, arm)


def horizon_bound(n, mix, spare_rate, cycle, horizon, working0, stock0, steps=400, empty0=None, initial_uptime=None,
                  arrivals=None):
    """The flow bound over a finite horizon for any lifetime law: a component new at t gives at most
    M(T - t) of up-time before T (M as expected_uptime, averaged over the type mix: a list of
    (weight, mttf, distribution, k)). The working0 there at 0 give M(T); each install, of a spare in
    stock at the start or one that arrived since, gives M(T - t) from the moment t the arm can have
    finished it (installs_by; arrivals, a run's own spare-arrival times, else the expected sigma t;
    empty0, the compartments empty at the start, default n - working0,
    need no deinstall first). Integrating by parts, the installs give int_0^T I(t) R(T - t) dt for
    I = installs_by, and no more than n T in all. I is concave in the arrivals, so by Jensen's
    inequality the expected arrivals bound the expectation. initial_uptime, when given, replaces
    working0 M(T): the up-time those installed at 0 give, from the lives they were in fact drawn (a run
    of a seed shares them with every policy of that seed; expectations over a few seeds are no bound)."""
    total = sum(w for w, _, _, _ in mix)
    empty0 = (n - working0) if empty0 is None else empty0

    def m(x):
        return sum(w / total * expected_uptime(x, mttf, d, k) for w, mttf, d, k in mix)

    def r(x):
        return sum(w / total * survival(x, mttf, d, k) for w, mttf, d, k in mix)
    h = horizon / steps
    installed = h * sum(installs_by((i + 0.5) * h, spare_rate, cycle, stock0, empty0, arrivals) * r(horizon - (i + 0.5) * h)
                        for i in range(steps))
    first = working0 * m(horizon) if initial_uptime is None else initial_uptime
    return min(1.0, (first + installed) / (n * horizon))


def flow_bound(n, mttf, spare_rate, cycle, horizon=None, working0=None, stock0=0):
    """The flow-balance bound on availability; with horizon (s), the finite-horizon form that counts
    the components installed and in stock at the start (exponential lifetimes)."""
    lam = 1.0 / mttf
    long_run = min(1.0, spare_rate / (n * lam) if spare_rate > 0 else 0.0, 1.0 / (n * lam * cycle))
    if horizon is None:
        return long_run
    w0 = n if working0 is None else working0
    # the expected up-time a component gives within the horizon when installed at t is
    # (1 - exp(-lambda (T - t))) / lambda (memoryless); those present at 0 give it from 0, each
    # arriving spare from its arrival (no sooner), at most one install an arm cycle
    g = (1.0 - math.exp(-lam * horizon)) / lam
    rate = min(spare_rate, 1.0 / cycle)
    arriving = rate * (horizon / lam - g / lam)
    return min(1.0, ((w0 + stock0) * g + arriving) / (n * horizon))


def repairman(n, mttf, spare_rate, cycle, horizon, working0, stock0, max_stock=25, tol=1e-10):
    """Time-average fraction of n compartments working over [0, horizon] in the single-repairman
    chain (exponential failures, spare arrivals and repairs), from working0 working and stock0 spares."""
    lam, mu, sigma = 1.0 / mttf, 1.0 / cycle, spare_rate
    smax = max(max_stock, stock0)
    states = [(w, s) for w in range(n + 1) for s in range(smax + 1)]
    index = dict((st, i) for i, st in enumerate(states))
    m = len(states)
    q = np.zeros((m, m))
    for (w, s), i in index.items():
        if w > 0:
            q[i, index[(w - 1, s)]] += w * lam
        if s < smax and sigma > 0:
            q[i, index[(w, s + 1)]] += sigma
        if w < n and s > 0:
            q[i, index[(w + 1, s - 1)]] += mu
        q[i, i] = -q[i].sum()
    rate = max(-q.diagonal().min(), 1e-12) * 1.01
    p_step = np.eye(m) + q / rate
    p = np.zeros(m)
    p[index[(min(working0, n), min(stock0, smax))]] = 1.0
    up = np.array([w / float(n) for w, _ in states])
    # the time-average of p(t) over [0, T]: sum_k p0 P^k P(Poisson(rate T) > k) / (rate T)
    lt = rate * horizon
    # P(N > k) for N ~ Poisson(lt), k = 0, 1, ...: computed in logs (lt may be large)
    total, k, tail = 0.0, 0, 1.0
    log_pmf = -lt  # log P(N = 0)
    while True:
        tail -= math.exp(log_pmf)
        total += float(p @ up) * max(tail, 0.0)
        if tail < tol and k > lt:
            break
        k += 1
        log_pmf += math.log(lt) - math.log(k)
        p = p @ p_step
        if k > lt + 50 * math.sqrt(lt) + 100:
            break
    return total / lt


def age_replacement(n, mttf, k, spare_rate, tau_planned, tau_failed, grid=400):
    """The best age-replacement interval t0 (s; inf: never replace before failure) and the operating
    fraction it allows, for Weibull(shape k) lifetimes of mean mttf (renewal-reward)."""
    scale = weibull_scale(mttf, k)
    # never replacing before failure: each cycle a whole life and a failure's repair
    never = min(1.0, mttf / (mttf + tau_failed), spare_rate * mttf / n if spare_rate > 0 else 0.0,
                mttf / (n * tau_failed))
    best = (never, float('inf'))
    horizon = 4.0 * mttf
    ts = np.linspace(0.0, horizon, grid * 4 + 1)
    rs = np.exp(-(ts / scale) ** k)
    ms = np.concatenate([[0.0], np.cumsum((rs[1:] + rs[:-1]) * 0.5 * np.diff(ts))])
    for i in range(1, len(ts)):
        m_t, r_t = ms[i], rs[i]
        f_t = 1.0 - r_t
        cycle = m_t + tau_planned * r_t + tau_failed * f_t
        own = m_t / cycle                             # each compartment alone
        spares = spare_rate * m_t / n if spare_rate > 0 else 0.0  # up-time the spare supply gives
        arm = m_t / (n * (tau_planned * r_t + tau_failed * f_t))  # one replacement at a time
        a = min(own, spares, arm, 1.0)
        t0 = float('inf') if i == len(ts) - 1 else float(ts[i])
        if a > best[0] + 1e-4:  # a real gain over never replacing, not the numerics of the far tail
            best = (a, t0)
    return best[1], best[0]


def renewal_uptime(mttf, distribution, k, t0, tau_planned, tau_failed, horizon, self_test=0.0, dt=2.0):
    """u(T): the expected up-time within [0, T] of one compartment that starts with a new component
    at 0 and replaces it at age t0 (None: never) or at failure, down tau_planned after a planned
    replacement and tau_failed plus the wait for the next self-test (uniform over self_test) after
    a failure. Solved on a grid of dt seconds by the renewal equation."""
    steps = int(round(horizon / dt))
    grid = np.arange(steps + 2) * dt
    if distribution == 'weibull':
        r = np.exp(-(grid / weibull_scale(mttf, k)) ** k)
    else:
        r = np.exp(-grid / mttf)
    i0 = steps + 1 if t0 is None else max(1, int(round(t0 / dt)))
    i0 = min(i0, steps + 1)
    p = r[:-1] - r[1:]                        # P(X in [j dt, (j + 1) dt))
    p_fail = p[:i0].copy()                    # failures before t0 end the cycle
    # the delay after a failure: tau_failed, then the self-test's wait, uniform over [0, self_test]
    wait_bins = max(1, int(round(self_test / dt))) if self_test > 0 else 1
    delay = np.full(wait_bins, 1.0 / wait_bins)
    shift = int(round(tau_failed / dt))
    kernel = np.zeros(steps + 1)
    conv = np.convolve(p_fail, delay)         # failure at j, renewal at j + shift + the wait
    for j in range(len(conv)):
        m = j + shift + 1                     # a failure within bin j renews no sooner than its end
        if m <= steps:
            kernel[m] += conv[j]
    planned_at = i0 + int(round(tau_planned / dt))
    planned_p = r[i0] if t0 is not None and i0 <= steps else 0.0
    # up-time of the first cycle within [0, n dt]: int_0^min(n dt, t0) R
    up = np.concatenate([[0.0], np.cumsum(0.5 * (r[:-2] + r[1:-1]) * dt)])   # up[n] = int_0^(n dt) R
    first = np.minimum(up, up[min(i0, steps)])
    u = np.zeros(steps + 1)
    for n in range(steps + 1):
        total = first[n]
        if n >= 1:
            total += float(np.dot(kernel[1:n + 1], u[n - 1::-1]))
        if planned_p > 0.0 and n >= planned_at:
            total += planned_p * u[n - planned_at]
        u[n] = total
    return u[steps]


def age_replacement_horizon(mttf, distribution, k, tau_planned, tau_failed, horizon, self_test=0.0, dt=2.0,
                            t0s=None):
    """The best age t0 (None: never) and the up-time fraction it gives over [0, horizon], one
    compartment from new (renewal_uptime)."""
    if t0s is None:
        t0s = [mttf * f for f in np.arange(0.2, 2.01, 0.05)]
    best_t0, best = None, renewal_uptime(mttf, distribution, k, None, tau_planned, tau_failed, horizon, self_test, dt)
    for t0 in t0s:
        u = renewal_uptime(mttf, distribution, k, t0, tau_planned, tau_failed, horizon, self_test, dt)
        if u > best + 1e-6:
            best_t0, best = t0, u
    return best_t0, best / horizon


def arm_queue(n, mttf, d_in, d_out, horizon, working0, empty0=None, dt=0.2):
    """The expected time-average fraction of n compartments working over [0, horizon] when one arm
    repairs them, each failed one taking d_out + d_in s of the arm, each empty one d_in s, served by
    least work left (the empty ones first, then in failure order), lifetimes exponential of mean
    mttf, spares unlimited, detection instant: from working0 working and empty0 empty at 0."""
    empty0 = n - working0 if empty0 is None else empty0
    if working0 + empty0 > n or working0 < 0 or empty0 < 0:
        raise ValueError('arm_queue: %d working and %d empty of %d compartments' % (working0, empty0, n))
    if d_in <= 0 or d_out < 0 or dt <= 0 or dt > d_in:
        raise ValueError('arm_queue: d_in %g s, d_out %g s with dt %g s: the grid must be finer than an install'
                         % (d_in, d_out, dt))
    failed0 = n - working0 - empty0
    # service in whole steps, rounded down (a bound errs towards more up-time)
    ri, rf = max(1, int(d_in / dt)), max(1, int((d_in + d_out) / dt))
    R = rf + 1
    # p[e, f, r]: e empty compartments and f failed ones waiting, r steps left of the job the arm is
    # on (0: idle); the compartment it works on is down
    p = np.zeros((empty0 + 1, n + 1, R))
    if empty0 > 0:
        p[empty0 - 1, failed0, ri] = 1.0
    elif failed0 > 0:
        p[0, failed0 - 1, rf] = 1.0
    else:
        p[0, 0, 0] = 1.0
    e_ix = np.arange(empty0 + 1)[:, None, None]
    f_ix = np.arange(n + 1)[None, :, None]
    busy = (np.arange(R) > 0)[None, None, :]
    work = np.maximum(n - e_ix - f_ix - busy, 0) * np.ones((empty0 + 1, n + 1, R))
    valid = (e_ix + f_ix + busy) <= n
    q = 1.0 - math.exp(-dt / mttf)
    # failures in a step: binomial over the working, as many as carry any mass
    ks = [0]
    while ks[-1] < n and math.comb(n, ks[-1] + 1) * q ** (ks[-1] + 1) > 1e-15:
        ks.append(ks[-1] + 1)
    coef = [np.where((work >= k) & valid,
                     np.vectorize(lambda w, k=k: math.comb(int(w), k) if w >= k else 0)(work) * q ** k *
                     (1.0 - q) ** np.maximum(work - k, 0), 0.0) for k in ks]
    steps = int(round(horizon / dt))
    up = 0.0
    for _ in range(steps):
        up += float((p * work).sum()) * dt
        new = p * coef[0]
        for k in ks[1:]:
            new[:, k:, :] += (p * coef[k])[:, :-k, :]
        # the arm works a step; a job done frees it for the next: an empty compartment, else a failed one
        nxt = np.zeros_like(new)
        nxt[:, :, 1:R - 1] = new[:, :, 2:R]
        free = new[:, :, 0] + new[:, :, 1]
        if empty0 > 0:
            nxt[:-1, :, ri] += free[1:, :]
        nxt[0, :-1, rf] += free[0, 1:]
        nxt[0, 0, 0] += free[0, 0]
        p = nxt
    return up / (n * horizon)


def oracle(n, horizon, failures, arrivals, initially_working, stock0, max_stock=None):
    """Availability if each failed or empty compartment were refilled the instant a spare is in stock:
    failures, arrivals are sorted times (s); initially_working compartments of n work at 0."""
    events = [(t, 0) for t in arrivals if t <= horizon] + [(t, 1) for t in failures if t <= horizon]
    events.sort()
    down, stock, up_time, last = n - initially_working, stock0, 0.0, 0.0
    fill = min(down, stock)
    down, stock = down - fill, stock - fill
    for t, kind in events:
        up_time += (n - down) * (t - last)
        last = t
        if kind == 0:
            stock += 1
            if max_stock is not None:
                stock = min(stock, max_stock)
        else:
            down += 1
        fill = min(down, stock)
        down, stock = down - fill, stock - fill
    up_time += (n - down) * (horizon - last)
    return up_time / (n * horizon)


def compartment_values(laws, accepts, price, horizon, tau, dt=2.0, record=None):
    """One compartment alone, with an arm of its own and spares at hand, each spare of type t costing
    price[t] seconds of up-time (price: a dict, or one figure for every type; a price may be an
    array, by the step at which the new component starts working, steps + 1 long: an install started
    at step s works from s + floor(tau / dt)): the most of
    E[up-time within [0, horizon]] - E[the price of the spares used], by dynamic programming over
    (time, age of the component inside) on a grid of dt seconds. laws: type -> (mttf, distribution,
    k, self_test); accepts: the types the compartment takes (each install takes the best of them). A
    type with a self_test period fails hidden: the compartment sees a failure only at the next
    multiple of that period, and the belief that the component still works is R(age) / R(age at the
    last test passed); without one a failure shows within the step. Every install or swap keeps the
    compartment down tau s, rounded down to the grid (dt no more than tau). The policy may swap its component at any step,
    whatever its age, and may leave an empty compartment empty: every non-anticipating policy is one
    of these, so no scheduler does better (the expected up-time of a step is counted from its start,
    where the belief is highest). Returns (value of a component of each type new at 0: type -> s,
    value of the compartment empty at 0: s). record, a dict: filled with the policy that attains them
    (expected_installs follows it forward)."""
    if not isinstance(price, dict):
        price = dict((t, price) for t in accepts)
    if not 0.0 < dt <= tau:
        raise ValueError('the grid step dt (%s s) must be positive and no more than the downtime tau (%s s)' % (dt, tau))
    steps = int(round(horizon / dt))
    k_down = int(math.floor(tau / dt + 1e-9))
    ages = np.arange(steps + 2) * dt
    law = {}
    for t in accepts:
        mttf, dist, k, self_test = laws[t]
        r = np.exp(-(ages / weibull_scale(mttf, k)) ** k) if dist == 'weibull' else np.exp(-ages / mttf)
        period = max(1, int(round(self_test / dt))) if self_test > 0 else 1
        law[t] = (np.maximum(r, 1e-300), period)
    # w0[i]: the best of installing a new component (of the best type, less its price) that starts
    # working at step i; empty[i]: the value of an empty (or known failed) compartment at step i.
    # Both 0 past the horizon.
    w0 = np.full(steps + k_down + 2, 0.0)
    w0[:steps + 1] = -np.inf
    empty = np.zeros(steps + k_down + 2)
    j = np.arange(steps + 1)
    jl1 = np.minimum(j + 1, steps + 1)
    # By the offset o = i - (the step of the last test) the belief and the chance of failing by the next
    # step depend on j alone, not on i: computed once for each offset a type has (one, without a self
    # test), not at every step (the loop below is the evaluation's bound; session 18: 44 ms a call
    # before, 2,700 calls per evaluation)
    # A test comes at the next step only from the offset period - 1: the chance of passing it is
    # needed there alone.
    tables = {}
    for t, (r, period) in law.items():
        up = [r[j] / r[np.maximum(j - o, 0)] * dt for o in range(period)]
        jl = np.maximum(j - (period - 1), 0)
        survive = r[jl1] / r[jl]                             # 1 - q: passes the test at the next step
        tables[t] = (period, up, survive)
    # V at step i + 1 by age index (steps + 2 long, 0 past the last age), and a buffer to build V at i
    nxt = dict((t, np.zeros(steps + 2)) for t in law)
    buf = dict((t, np.zeros(steps + 2)) for t in law)
    first = {}
    price = dict((t, np.broadcast_to(np.asarray(p, dtype=float), (steps + 1,))) for t, p in price.items())
    if record is not None:
        # the choices, step by step: swap[t][i, a] a component of type t and age a at step i is swapped;
        # fill[i] an empty compartment gets one; best[i] the type a component starting at i is
        record.update(steps=steps, k_down=k_down, tables=tables, fill=np.zeros(steps + 1, dtype=bool),
                      best=[None] * (steps + 1), swap=dict((t, np.zeros((steps + 1, steps + 1), dtype=bool))
                                                           for t in law))
    for i in range(steps, -1, -1):
        refill = w0[i + k_down]
        for t, (period, ups, survive) in tables.items():
            up = ups[i % period]
            later = nxt[t][1:steps + 2]
            v = buf[t][:steps + 1]
            if i < steps:
                if (i + 1) % period == 0:                    # a test at the next step
                    # up + survive * later + (1 - survive) * empty[i + 1]
                    np.subtract(later, empty[i + 1], out=v)
                    np.multiply(v, survive, out=v)
                    v += empty[i + 1]
                    v += up
                else:
                    np.add(up, later, out=v)
            else:
                v[:] = up
            first[t] = float(v[0])
            if record is not None:
                np.less(v, refill, out=record['swap'][t][i])
            np.maximum(v, refill, out=v)                     # keep it, or swap it now
            buf[t], nxt[t] = nxt[t], buf[t]                  # buf[t]'s last entry stays 0
        w0[i], best = max((first[t] - price[t][i], t) for t in law)
        if record is not None:
            record['best'][i] = best
            record['fill'][i] = refill > empty[i + 1]
        empty[i] = max(empty[i + 1], refill)
    return dict((t, float(first[t])) for t in law), float(empty[0])


def expected_installs(record, installed):
    """The expected number of installs of each type started at each step (type -> array, steps + 1
    long) by the policy compartment_values recorded, from a compartment that holds a new component
    of type `installed` at 0 (None: empty), and its expected up-time (s). Forward over the same
    beliefs: a component found failed at a self-test leaves the compartment empty."""
    steps, k_down, tables = record['steps'], record['k_down'], record['tables']
    used = dict((t, np.zeros(steps + 1)) for t in tables)
    mass = dict((t, np.zeros(steps + 2)) for t in tables)   # by age index: there, not known failed
    empty = 1.0 if installed is None else 0.0
    if installed is not None:
        mass[installed][0] = 1.0
    coming = np.zeros(steps + k_down + 2)                    # installs that start working at a step
    up = 0.0
    for i in range(steps + 1):
        if coming[i] > 0.0:
            mass[record['best'][i]][0] += coming[i]
        starting = 0.0
        for t in tables:
            m, swap = mass[t], record['swap'][t][i]
            swap[0] = False                                  # one new at i stays (as in the values)
            starting += float(np.dot(m[:steps + 1], swap))
            m[:steps + 1][swap] = 0.0
        if empty > 0.0 and record['fill'][i]:
            starting, empty = starting + empty, 0.0
        if starting > 0.0 and i + k_down <= steps:
            used[record['best'][i + k_down]][i] += starting
            coming[i + k_down] += starting
        for t, (period, ups, survive) in tables.items():
            m = mass[t]
            up += float(np.dot(m[:steps + 1], ups[i % period]))
            if i < steps and (i + 1) % period == 0:          # a test at the next step
                empty += float(np.dot(m[:steps + 1], 1.0 - survive))
                m[1:] = m[:-1] * survive
            else:
                m[1:] = m[:-1].copy()
            m[0] = 0.0
    return used, up


def spare_price_bound(n, groups, laws, spares, horizon, tau, dt=2.0, sweeps=2, iterations=14):
    """An upper bound on availability over [0, horizon] that counts spares and wear-out together,
    by Lagrangian relaxation (weak duality): for any prices p_t >= 0 of a spare of each type t, the
    up-time of any policy is at most the sum over compartments of max E[up - sum_t p_t * spares of t
    used] (each alone, with an arm of its own: compartment_values) + sum_t p_t * E[spares of t there
    are], since no policy installs more spares of a type than there are. Every choice of prices
    gives a bound; the least found (golden-section search on each price in turn, the dual being
    convex; `iterations` steps of it find a price to 0.2 % of the horizon, and a price a little off
    gives a bound a little looser, never a wrong one) is returned, with those prices (each a spare's shadow value in s of up-time). groups:
    (count, accepts, type installed at 0 or None: empty); spares: type -> the expected number there
    are to install (the stock at 0 and the expected arrivals; a full staging area, the arm's sharing
    and when each spare comes are relaxed away). Returns (bound, prices)."""
    types = sorted(spares)
    cache = {}
    sets = collections.OrderedDict()                         # the compartments by the types they take
    for count, accepts, installed in groups:
        sets.setdefault(tuple(sorted(accepts)), []).append((count, installed))

    def dual(prices):
        key = tuple(round(prices[t], 6) for t in types)
        if key not in cache:
            total = sum(prices[t] * spares[t] for t in types)
            for accepts, members in sets.items():
                new, empty = compartment_values(laws, accepts, dict((t, prices.get(t, 0.0)) for t in accepts),
                                                horizon, tau, dt)
                total += sum(count * (new[installed] if installed else empty) for count, installed in members)
            cache[key] = total
        return cache[key]

    def least(f):
        """Golden-section search of a convex f over [0, horizon]: (f at the best, the best)."""
        phi = (math.sqrt(5.0) - 1.0) / 2.0
        lo, hi = 0.0, float(horizon)
        a, b = hi - phi * (hi - lo), lo + phi * (hi - lo)
        fa, fb = f(a), f(b)
        for _ in range(iterations):
            if fa <= fb:
                hi, b, fb = b, a, fa
                a = hi - phi * (hi - lo)
                fa = f(a)
            else:
                lo, a, fa = a, b, fb
                b = lo + phi * (hi - lo)
                fb = f(b)
        return min((f(0.0), 0.0), (fa, a), (fb, b))
    # one price for every type first (the dual is not smooth: a search on one price at a time from 0
    # stalls where a compartment that takes several types turns to a free one), then each in turn
    best, x = least(lambda v: dual(dict((t, v) for t in types)))
    prices = dict((t, x) for t in types)
    for _ in range(sweeps if len(types) > 1 else 0):
        for t in types:
            value, x = least(lambda v: dual(dict(prices, **{t: v})))
            if value < best:
                best, prices[t] = value, x
    return min(1.0, best / (n * horizon)), prices


def timed_spare_price_bound(n, groups, laws, stock, arrivals, horizon, tau, dt=2.0, iterations=60, prices=None,
                            step=1.5):
    """spare_price_bound with the spares' arrival times: for one run's spare supply (arrivals: (time,
    type) of every spare it brought, also those that found no room; stock: type -> spares at 0), no
    policy starts more installs of a type before the k-th arrival of it than stock + k - 1. Each of
    these constraints gets a multiplier mu >= 0 (weak duality again): an install of type t started at
    s costs the sum of the mu of t's constraints that s falls under (dearer early, never cheaper
    later), and the bound is sum over compartments of compartment_values at those prices + sum of
    mu times the spares each constraint allows. Any mu >= 0 gives a bound; the least found by
    projected subgradient descent (the subgradient: the spares each constraint allows less the
    installs the relaxed policy expects before it, expected_installs), from one price a type for
    the whole run (`prices`, e.g. spare_price_bound's, else 0) and `iterations` steps. Returns
    (bound, the bound at those starting prices, iterations done)."""
    steps = int(round(horizon / dt))
    k_down = int(math.floor(tau / dt + 1e-9))
    types = sorted(set(laws) | set(stock) | set(t for _, t in arrivals))
    # constraints: (type, the first start step not under it, the installs it allows)
    cons = []
    for t in types:
        times = sorted(a for a, ty in arrivals if ty == t and a < horizon)
        s0 = int(round(stock.get(t, 0)))
        for k, a in enumerate(times):
            cons.append((t, int(math.floor(a / dt)), s0 + k))
        cons.append((t, steps + 1, s0 + len(times)))
    cap = np.array([c[2] for c in cons], dtype=float)
    mu = np.zeros(len(cons))
    for i, c in enumerate(cons):
        if c[1] == steps + 1 and prices:
            mu[i] = prices.get(c[0], 0.0)
    sets = collections.OrderedDict()                         # accepts -> installed at 0 -> how many
    for count, accepts, installed in groups:
        members = sets.setdefault(tuple(sorted(accepts)), collections.OrderedDict())
        members[installed] = members.get(installed, 0) + count

    def dual(mu):
        by_start = dict((t, np.zeros(steps + 1)) for t in types)
        for i, (t, b, _) in enumerate(cons):
            if mu[i] > 0.0:
                by_start[t][:min(b, steps + 1)] += mu[i]
        # the values take a price by the step the new component starts working: k_down after its start
        by_work = dict((t, np.concatenate([np.full(k_down, p[0]), p])[:steps + 1]) for t, p in by_start.items())
        total = float(np.dot(mu, cap))
        usage = np.zeros(len(cons))
        for accepts, members in sets.items():
            record = {}
            new, empty = compartment_values(laws, accepts, dict((t, by_work[t]) for t in accepts), horizon, tau, dt,
                                            record=record)
            for installed, count in members.items():
                total += count * (new[installed] if installed else empty)
                used, _up = expected_installs(record, installed)
                cum = dict((t, np.concatenate([[0.0], np.cumsum(u)])) for t, u in used.items())
                for i, (t, b, _) in enumerate(cons):
                    if t in cum:
                        usage[i] += count * cum[t][min(b, steps + 1)]
        return total, cap - usage

    value, g = dual(mu)
    first = best = value
    # steps of scale / sqrt(k) along the normalised subgradient (a step a price could take): wearout,
    # seeds 1 and 2 of session 22's runs, 60 steps found 0.902 and 0.937, 300 steps 0.899 and 0.935
    # the steps' size: the prices started from, or from none a tenth of the longest mean life (a spare
    # is worth no more than the up-time it gives)
    scale = step * max([0.1 * min(horizon, max(law[0] for law in laws.values()))] + [float(m) for m in mu])
    done = 0
    for it in range(iterations):
        norm = float(np.linalg.norm(g))
        if norm < 1e-9:                                      # every constraint met with equality
            break
        mu = np.maximum(0.0, mu - scale / math.sqrt(it + 1.0) * g / norm)
        value, g = dual(mu)
        best = min(best, value)
        done = it + 1
    return min(1.0, best / (n * horizon)), min(1.0, first / (n * horizon)), done

