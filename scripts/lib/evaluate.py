#!/usr/bin/python3
"""Part of scripts/evaluate: the mission figure. Runs the real nodes (workcell_run.py: arm_sim, TLRPS,
CSR, the agents, the failures, the metrics) for every scenario x policy x seed, --jobs at a time,
with truth_vision, plus one run per scenario with the camera and the classifier (policy csr); then
prints one table per scenario: the bounds no scheduler can beat, and for each policy the
availability (mean and 95% interval over seeds), failures, repairs, routine replacements, mean time
to repair, spares used and wasted, commands per hour and exceptions by kind, and where the down time
went (unseen, the arm on it, no spare, the arm elsewhere, the arm idle: downtime.py). Writes evaluation.json
and operating.png (operating compartments over time, a line per policy, the band its seeds span)
under --out."""
import argparse
import collections
import csv
import json
import math
import os
import subprocess
import sys
import time

from disturbance_agent import bounds
from disturbance_agent.failures import FailureSampler, installation_key
from workcell_description import config
from downtime import CAUSES as DOWNTIME_CAUSES
from runs import run_tag, seeds, stop_on_sigterm, sweep
from workcell_run import launch_args_problem

T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447, 7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228}


def mean_ci(xs):
    """Mean and the half-width of its 95% interval (Student t); half-width None for one value."""
    n = len(xs)
    if n == 0:
        return None, None
    m = sum(xs) / n
    if n < 2:
        return m, None
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1))
    return m, T95.get(n - 1, 1.96) * sd / math.sqrt(n)


def scenario_facts(path):
    sc = config.load_scenario(path)
    n = len(sc.workcell.compartments)
    installed = [o for o in sc.initial_objects if o.compartment]
    spares = [o for o in sc.initial_objects if not o.compartment]
    mix = sc.spare_types or dict((t, 1.0) for t in sc.component_types)
    total = sum(mix.values())
    # the failure rate of a component the supply brings, and of those installed at the start
    lam = sum(w / total / sc.component_types[t].mttf for t, w in mix.items())
    weibull = [t for t in sc.component_types.values() if t.distribution == 'weibull']
    life_mix = [(w, sc.component_types[t].mttf, sc.component_types[t].distribution, sc.component_types[t].weibull_shape)
                for t, w in mix.items()]
    # each type's lifetime law and self-test period, for the age-replacement bound
    laws = dict((t, (sc.component_types[t].mttf, sc.component_types[t].distribution,
                     sc.component_types[t].weibull_shape, sc.component_types[t].self_test)) for t in mix)
    # compartments an outsider empties (the random removals expected, and those scheduled): each needs
    # only an install, no deinstall first
    removals = sc.random_rates.get('remove', 0.0)
    scheduled_removals = [e.t for e in sc.events if e.action == 'remove']
    # for the spare-price bound: the compartments by the types they take and the type each holds at
    # 0, and the spares of each type there are to install (the stock, the arrivals expected over the
    # scenario's duration, and what an outsider's scripted add brings)
    holds = dict((o.compartment, o.type) for o in installed)
    groups = [[1, list(c.accepts), holds.get(c.id)] for c in sc.workcell.compartments]
    spare_types = dict((t, 0.0) for t in sc.component_types)
    for o in spares:
        spare_types[o.type] += 1.0
    for e in sc.events:
        if e.action == 'add' and e.type in spare_types:
            spare_types[e.type] += 1.0
    return {'name': sc.name, 'path': path, 'description': sc.description, 'compartments': n, 'installed': len(installed),
            'groups': groups, 'stock_by_type': spare_types, 'spare_mix': dict((t, w / total) for t, w in mix.items()),
            'all_laws': dict((t, (c.mttf, c.distribution, c.weibull_shape, c.self_test))
                             for t, c in sc.component_types.items()),
            'removal_rate': removals, 'scheduled_removals': scheduled_removals,
            'stock': len(spares), 'spare_rate': sc.spare_rate, 'max_spares': sc.max_spares,
            'mttf': 1.0 / lam, 'weibull_shape': min(t.weibull_shape for t in weibull) if weibull else None,
            'life_mix': life_mix, 'laws': laws,
            'self_test': max(sc.component_types[t].self_test for t in mix)}


def initial_uptime(path, seed, horizon):
    """The up-time within the horizon of the components installed at the start, from the lives the
    failure agent draws for them with this seed (each keyed as its first installation)."""
    sc = config.load_scenario(path)
    sampler = FailureSampler(sc.component_types, seed)
    return sum(min(horizon, sampler.draw(o.type, installation_key(o.id, 1)))
               for o in sc.initial_objects if o.compartment)


def seed_plan(text):
    """'1-4' or '1-4;wearout=1-8;short_spares=1-8' -> {'': [1..4], 'wearout': [1..8], ...}: the seeds of
    each scenario (by its file's name), '' for the rest."""
    plan = {}
    for part in text.split(';'):
        name, eq, spec = part.strip().rpartition('=')
        if not eq:
            name, spec = '', part.strip()
        plan[name] = seeds(spec)
    if '' not in plan:
        raise ValueError('--seeds %r names no seeds for the other scenarios (e.g. "1-4;wearout=1-8")' % text)
    return plan


def least_install(runs):
    """The downtime of an install or a swap for the bounds (s), or None: the least lower bound of any
    DONE put-in of the runs (the URDF's velocity limits along its motions: no install takes less),
    and for runs that recorded none (before session 16) the quickest mean put-in of a run. Session 23:
    the quickest mean had been taken for every run, and a single put-in may be quicker than a mean."""
    least = [r['command_bound_least']['put-in'] for r in runs if (r.get('command_bound_least') or {}).get('put-in')]
    if least:
        return min(least)
    installs = [r['command_seconds']['put-in'] for r in runs if (r.get('command_seconds') or {}).get('put-in')]
    return min(installs) if installs else None


def spare_price_inputs(f, horizon, runs):
    """The arguments of the scenario's spare-price bound (bounds.spare_price_bound), or None where it
    has none: the least install (least_install) is the downtime of a swap."""
    tau = least_install(runs)
    if tau is None or not f.get('groups'):
        return None
    sigma = f['spare_rate']
    spares = dict((t, f['stock_by_type'].get(t, 0.0) + sigma * horizon * f['spare_mix'].get(t, 0.0))
                  for t in f['all_laws'])
    return (f['compartments'], f['groups'], f['all_laws'], spares, horizon, tau)


def spare_price_bound(inputs):
    return None if inputs is None else bounds.spare_price_bound(*inputs)


def pool_map(fn, inputs, jobs):
    """[fn(i) for i in inputs], jobs at a time in processes of their own where there is more than one
    to do (None inputs count as nothing to do)."""
    if jobs <= 1 or sum(1 for i in inputs if i is not None) <= 1:
        return [fn(i) for i in inputs]
    import concurrent.futures
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs) as pool:
        return list(pool.map(fn, inputs))


def spare_price_bounds(inputs, jobs):
    """spare_price_bound of each scenario's inputs, jobs at a time in processes of their own (the
    dynamic programme takes seconds a scenario; the rest of the bounds, milliseconds)."""
    return pool_map(spare_price_bound, inputs, jobs)


def replace_cycle(runs):
    """The measured replace cycle (s): a deinstall and an install, each the mean command of the runs."""
    took = [sum(r['command_seconds'].values()) / len(r['command_seconds']) for r in runs if r.get('command_seconds')]
    return 2.0 * (sum(took) / len(took)) if took else 30.0


def timed_price_inputs(f, horizon, runs, spare_price):
    """The arguments of bounds.timed_spare_price_bound for each seed's spare supply, with the runs
    they bound: [(runs, arguments)]. The runs of a seed have the same arrivals, each timed by its
    own run a few plant seconds apart (the supply starts with the run's clock): the earliest time
    of each (a spare sooner only loosens the bound) makes one bound for them all; runs whose arrivals
    differ in number or type (or recorded no types: before session 23) get none of it."""
    tau = least_install(runs)
    if tau is None or not f.get('groups') or spare_price is None:
        return []
    by_seed = collections.OrderedDict()
    for r in runs:
        if r.get('spare_types') is not None and len(r['spare_types']) == len(r.get('spare_times') or []):
            by_seed.setdefault(r['seed'], []).append(r)
    out = []
    for seed, rs in by_seed.items():
        groups = collections.OrderedDict()
        for r in rs:
            groups.setdefault(tuple(r['spare_types']), []).append(r)
        for types, same in groups.items():
            times = [min(t) for t in zip(*[r['spare_times'] for r in same])] if types else []
            out.append((same, (f['compartments'], f['groups'], f['all_laws'], f['stock_by_type'],
                               list(zip(times, types)), horizon, tau, 2.0, 60, spare_price[1])))
    return out


def timed_price_bound(inputs):
    return bounds.timed_spare_price_bound(*inputs)[0]


def timed_price_bounds(jobs_list, jobs):
    """timed_price_bound of every (runs, arguments), jobs at a time: each run gets its '_timed'."""
    values = pool_map(timed_price_bound, [a for _, a in jobs_list], jobs)
    for (rs, _), v in zip(jobs_list, values):
        for r in rs:
            r['_timed'] = v


ARM_MEASURED = "arm queue at the arm's measured command times"
BOUND_ARM = 'BOUND with this arm'


def scenario_bounds(f, horizon, cycle, runs, spare_price):
    """The bounds of a scenario (see disturbance_agent/bounds.py), cycle the measured replace cycle;
    spare_price: the scenario's spare_price_bound (computed for all scenarios at once, in processes
    of their own), None where it has none."""
    n, mttf, sigma = f['compartments'], f['mttf'], f['spare_rate']
    b = collections.OrderedDict()
    b['flow, long run'] = bounds.flow_bound(n, mttf, sigma, cycle)
    empty0 = (n - f['installed'] + f.get('removal_rate', 0.0) * horizon +
              len([t for t in f.get('scheduled_removals', []) if t <= horizon]))
    b['flow, this horizon'] = bounds.horizon_bound(n, f['life_mix'], sigma, cycle, horizon, f['installed'], f['stock'],
                                                   empty0=empty0)
    # the same for each run with the lives the components installed at the start were in fact drawn
    # (every policy of a seed shares them) and the spares that in fact came: the runs' mean (an
    # expectation over a few seeds is no bound for them)
    if f.get('path') and runs:
        lives = {}
        per_run = []
        for r in runs:
            if r.get('spare_times') is None or r.get('seed') is None:
                continue
            if r['seed'] not in lives:
                lives[r['seed']] = initial_uptime(f['path'], r['seed'], horizon)
            r['_flow_bound'] = bounds.horizon_bound(n, f['life_mix'], sigma, cycle, horizon, f['installed'], f['stock'],
                                                    empty0=empty0, initial_uptime=lives[r['seed']],
                                                    arrivals=r['spare_times'])
            per_run.append(r['_flow_bound'])
        if per_run:
            b['flow, this horizon, each run\'s own lives and spares'] = sum(per_run) / len(per_run)
    b['repairman chain'] = bounds.repairman(n, mttf, sigma, cycle, horizon, working0=f['installed'],
                                            stock0=f['stock'], max_stock=max(f['max_spares'], f['stock']))
    # the one arm as the server of every repair (exponential lifetimes only: a routine swap gains
    # nothing there, so repairs are all the arm has to do): at the least motion bound of any run's
    # commands of each kind a bound; at the mean times a model of the arm's queue, no bound
    exponential = all(law[1] == 'exponential' for law in f['all_laws'].values())
    least = [r['command_bound_least'] for r in runs if (r.get('command_bound_least') or {}).get('put-in')
             and r['command_bound_least'].get('put-at')]
    if exponential and least:
        longest = max(law[0] for law in f['all_laws'].values())
        d_in = min(x['put-in'] for x in least)
        d_out = min(x['put-at'] for x in least)
        b['arm queue (lives of %.0f s, installs %.1f s, deinstalls %.1f s: the least motion bounds)' % (longest, d_in, d_out)] = \
            bounds.arm_queue(n, longest, d_in, d_out, horizon, working0=f['installed'], empty0=n - f['installed'])
        # the arm as it is (the measured replace cycle): each kind of command at the least mean
        # any run of the scenario had (ten commands or more); one arm serving at a fixed time is the
        # most a service time of that mean allows (the finite-source queue's idle chance grows with the
        # spread of the service time: Jensen on its Laplace transform, Takacs), so no scheduler of this
        # arm does better, unless it makes the arm's commands quicker than any run did
        measured = [r['command_seconds'] for r in runs if (r.get('commands') or 0) >= 10 and
                    (r.get('command_seconds') or {}).get('put-in') and r['command_seconds'].get('put-at')]
        if measured:
            m_in = min(x['put-in'] for x in measured)
            m_out = min(x['put-at'] for x in measured)
            b[ARM_MEASURED + ' (installs %.1f s, deinstalls %.1f s)' % (m_in, m_out)] = \
                bounds.arm_queue(n, longest, m_in, m_out, horizon, working0=f['installed'], empty0=n - f['installed'])
    if f['weibull_shape'] and f['weibull_shape'] > 1.0:
        t0, a = bounds.age_replacement(n, mttf, f['weibull_shape'], sigma, cycle, cycle + 5.0 + f['self_test'] / 2.0)
        b['age replacement, long run (t0 %s)' % ('never' if t0 == float('inf') else '%.0f s' % t0)] = a
    # every compartment with an arm of its own and spares at hand, new at 0, down at least an install
    # (least_install) after a planned swap or a failure, a failure also until its self-test: the best
    # age replacement of the best type it may hold
    tau = least_install(runs)
    if tau is not None:
        best = None
        for name, (mt, dist, k, self_test) in sorted(f['laws'].items()):
            t0, a = bounds.age_replacement_horizon(mt, dist, k, tau, tau, horizon, self_test=self_test)
            if best is None or a > best[2]:
                best = (name, t0, a)
        b['age replacement, this horizon (%s, t0 %s)' % (best[0], 'never' if best[1] is None else '%.0f s' % best[1])] = best[2]
    # spares and wear-out together: the least over a price of a spare of each type (bounds.py)
    if spare_price is not None:
        a, prices = spare_price
        b['spare price (a spare worth %s)' % ', '.join('%s %.0f s' % (t, prices[t]) for t in sorted(prices))] = a
    timed = [r['_timed'] for r in runs if r.get('_timed') is not None]
    if timed:
        b["spare price by arrival time (each run's own spares)"] = sum(timed) / len(timed)
    oracles = []
    for r in runs:
        if r.get('failure_times') is not None:
            r['_oracle'] = bounds.oracle(n, horizon, r['failure_times'], r['spare_times'], f['installed'], f['stock'],
                                         max_stock=None)
            oracles.append(r['_oracle'])
    if oracles:
        b['instant-refill oracle (mean of runs)'] = sum(oracles) / len(oracles)
    # the headline, run by run: the least of those no scheduler can beat over this horizon with that
    # run's lives and spares (the chain and the long-run age replacement are models of the best
    # policy, the long-run flow a limit the horizon need not reach); a row is measured against the
    # mean of its own runs' bounds, the scenario's BOUND the mean over all runs
    # the age-replacement figure is the best policy of one kind (a fixed age), and a policy that
    # watches the self-tests can beat it, so it is a bound only where no spare-price figure is
    price = [v for k, v in b.items() if k.startswith('spare price (')]
    age = price or [v for k, v in b.items() if k.startswith('age replacement, this')]
    age += [v for k, v in b.items() if k.startswith('arm queue (')]
    for r in runs:
        own = [v for v in (r.get('_flow_bound'), r.get('_oracle'), r.get('_timed')) if v is not None] + age
        if own:
            r['_bound'] = min(own)
    measured = [v for k, v in b.items() if k.startswith(ARM_MEASURED)]
    for r in runs:
        if '_bound' in r:
            r['_bound_arm'] = min([r['_bound']] + measured)
    per = [r['_bound'] for r in runs if '_bound' in r]
    per_arm = [r['_bound_arm'] for r in runs if '_bound_arm' in r]
    if measured and per_arm:
        b[BOUND_ARM] = sum(per_arm) / len(per_arm)
    b['BOUND'] = sum(per) / len(per) if per else min(
        v for k, v in b.items() if k.startswith('flow, this horizon') or k.startswith('instant') or
        k.startswith('spare price (' if price else 'age replacement, this'))
    return b


def run_dir(args, key):
    scen, policy, seed, vision = key
    return os.path.join(args.out, 'runs', '%s-%s-%s-seed%d' % (os.path.splitext(os.path.basename(scen))[0], policy,
                                                              vision, seed))


def finished(args, key):
    """The result of a run already under --out, if it finished (status 0) as this evaluation would run it:
    the same simulated seconds, speed asked, vision and launch arguments; None otherwise."""
    scen, policy, seed, vision = key
    out = run_dir(args, key)
    try:
        with open(os.path.join(out, 'result.json')) as fh:
            r = json.load(fh)
    except (OSError, ValueError):
        return None
    speed = args.speed if vision == 'truth' else args.camera_speed
    if (r.get('status') != 0 or r.get('seconds') != args.seconds or r.get('speed') != speed or
            r.get('vision') != vision or r.get('policy') != policy or r.get('seed') != seed or
            r.get('launch_args', []) != args.launch_args):
        return None
    r['out'] = out
    return r


def run_all(args, root, todo):
    running = []   # (key, out, process) of the runs going: run_queue adds and removes them
    try:
        return run_queue(args, root, todo, running)
    finally:
        # stopped (Ctrl-C, SIGTERM) or failed: each run still going stops its nodes (its own SIGTERM
        # handler), so that no master, plant or node outlives the evaluation
        for _key, _out, p in running:
            if p.poll() is None:
                p.terminate()
        for _key, out, p in running:
            try:
                p.wait(timeout=60)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            sweep(run_tag(out, p.pid))   # what a run killed before its own cleanup left


def run_queue(args, root, todo, running):
    results = {}
    t0 = time.time()
    total = len(todo)
    while todo or running:
        while todo and len(running) < args.jobs:
            key = todo.pop(0)
            scen, policy, seed, vision = key
            out = run_dir(args, key)
            cmd = [sys.executable, os.path.join(root, 'scripts/lib/workcell_run.py'), scen, '--policy', policy,
                   '--seed', str(seed), '--seconds', str(args.seconds), '--speed',
                   str(args.speed if vision == 'truth' else args.camera_speed), '--vision', vision, '--out', out,
                   # CSR's belief against the truth is no part of the figure: no waiting for a quiet moment
                   '--settle', '0'] + (['--no-tf'] if vision == 'truth' else []) + args.launch_args
            running.append((key, out, subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)))
        time.sleep(0.5)
        for item in list(running):
            key, out, p = item
            if p.poll() is None:
                continue
            running.remove(item)
            try:
                with open(os.path.join(out, 'result.json')) as f:
                    r = json.load(f)
                r['out'] = out
            except (OSError, ValueError):
                r = {'status': p.returncode, 'error': p.stderr.read().decode(errors='replace')[-400:], 'out': out}
            results[key] = r
            done = len(results)
            sys.stdout.write('\r  %d of %d runs done, %.0f s' % (done, total, time.time() - t0))
            sys.stdout.flush()
    sys.stdout.write('\n')
    return results


def series(out):
    try:
        with open(os.path.join(out, 'metrics.csv')) as f:
            return [(float(r['elapsed']), float(r.get('operating') or 0)) for r in csv.DictReader(f)]
    except (OSError, ValueError, KeyError):
        return []


def main():
    stop_on_sigterm()
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    scen_dir = os.path.join(root, 'src/workcell_description/config/scenarios')
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--scenarios', default='default,wearout,short_spares,busy,large')
    ap.add_argument('--policies', default='csr,reactive,fifo,predictive,none')
    # wear-out gets twelve: its goal is csr's own interval clear of reactive's and fifo's; over four
    # seeds csr's spread (0.767 to 0.903, session 24) left it wide, over eight fifo's overlapped it by
    # 0.01 (session 26); each four seeds more cost about 3 min
    ap.add_argument('--seeds', default='1-4;wearout=1-12',
                    help='the seeds of every scenario ("1-4"), or of some apart (the default, "1-4;wearout=1-12")')
    ap.add_argument('--seconds', type=float, default=1800.0)
    ap.add_argument('--speed', type=float, default=140.0, help='real-time factor asked of the truth_vision runs')
    ap.add_argument('--camera-speed', type=float, default=100.0, help='real-time factor asked of the camera runs')
    ap.add_argument('--no-camera', action='store_true', help='no run with the camera and the classifier')
    # three at a time on 2 cores: a run is bound by its lockstep (the plant at real time while the arm
    # rests) and its start and stop as much as by CPU, so a third fills the gaps (session 18, wear-out,
    # csr and predictive, 12 seeds: 24 runs in 349 s at 3, 381 s at 2, the same figures within their spread)
    ap.add_argument('--jobs', type=int, default=3)
    ap.add_argument('--out', default=os.path.join(root, 'results', 'evaluate'))
    ap.add_argument('--report-only', action='store_true', help='tabulate the runs already under --out, run nothing')
    ap.add_argument('--resume', action='store_true',
                    help='keep the runs already under --out that finished with the same seconds, speed, vision '
                         'and launch arguments, and run only the others (more seeds, another policy)')
    ap.add_argument('launch_args', nargs='*', metavar='NAME:=VALUE',
                    help='arguments of workcell_bringup\'s workcell.launch for every run (home_idle:=1), as '
                         'workcell_run.py takes them')
    args = ap.parse_intermixed_args()   # NAME:=VALUE may come among the options
    problem = launch_args_problem(args.launch_args)
    if problem:
        ap.error(problem)
    args.out = os.path.abspath(args.out)
    os.makedirs(args.out, exist_ok=True)
    scenarios = [s if s.endswith('.yaml') else os.path.join(scen_dir, s + '.yaml') for s in args.scenarios.split(',')]
    policies = args.policies.split(',')
    try:
        plan = seed_plan(args.seeds)
    except ValueError as e:
        ap.error(str(e))

    def seeds_of(s):
        return plan.get(os.path.splitext(os.path.basename(s))[0], plan[''])
    todo = [(s, p, k, 'truth') for s in scenarios for k in seeds_of(s) for p in policies]
    if not args.no_camera:
        todo += [(s, 'csr', seeds_of(s)[0], 'camera') for s in scenarios]
    # the longest first (the camera's, then the large breadboard's), so that the last to finish are short
    todo.sort(key=lambda key: (key[3] != 'camera', 'large' not in os.path.basename(key[0])))
    print('evaluate: %d scenarios x %d policies x seeds %s, %.0f simulated s each at %gx (truth_vision)%s, '
          '%d at a time%s; under %s' % (len(scenarios), len(policies), args.seeds, args.seconds, args.speed,
                                        '' if args.no_camera else ', and one csr run per scenario with the camera '
                                        'at %gx' % args.camera_speed, args.jobs,
                                        ', with ' + ' '.join(args.launch_args) if args.launch_args else '', args.out))
    t0 = time.time()
    if args.report_only:
        results = {}
        for key in todo:
            scen, policy, seed, vision = key
            out = run_dir(args, key)
            try:
                with open(os.path.join(out, 'result.json')) as fh:
                    results[key] = dict(json.load(fh), out=out)
            except (OSError, ValueError):
                results[key] = {'status': None, 'error': 'no result in %s' % out, 'out': out}
    else:
        kept = {}
        if args.resume:
            for key in todo:
                r = finished(args, key)
                if r is not None:
                    kept[key] = r
            print('evaluate: --resume: %d runs kept from %s, %d to run' % (len(kept), args.out, len(todo) - len(kept)))
        results = run_all(args, root, [k for k in todo if k not in kept])
        results.update(kept)
    wall = time.time() - t0

    report = {'seconds': args.seconds, 'speed': args.speed, 'launch_args': args.launch_args,
              'seeds': dict((os.path.splitext(os.path.basename(s))[0], seeds_of(s)) for s in scenarios),
              'wall_seconds': round(wall),
              'scenarios': []}
    failed_runs = 0
    facts = dict((s, scenario_facts(s)) for s in scenarios)
    ok_runs = dict((s, [r for (sc, p, k, v), r in results.items() if sc == s and r.get('status') == 0])
                   for s in scenarios)
    priced = dict(zip(scenarios, spare_price_bounds(
        [spare_price_inputs(facts[s], args.seconds, ok_runs[s]) for s in scenarios], args.jobs)))
    # then, from those prices, each seed's bound with its spares' arrival times (seconds a seed)
    timed_price_bounds([j for s in scenarios for j in timed_price_inputs(facts[s], args.seconds, ok_runs[s],
                                                                        priced[s])], args.jobs)
    for s in scenarios:
        f = facts[s]
        runs = ok_runs[s]
        cycle = replace_cycle(runs)
        seed_list = seeds_of(s)
        b = scenario_bounds(f, args.seconds, cycle, runs, priced[s])
        rows = []
        for p in policies + ([] if args.no_camera else ['csr (camera)']):
            vision = 'camera' if p.endswith('(camera)') else 'truth'
            pol = p.split()[0]
            rs = [results.get((s, pol, k, vision)) for k in (seed_list if vision == 'truth' else seed_list[:1])]
            bad = [r for r in rs if not r or r.get('status') != 0 or not r.get('metrics')]
            failed_runs += len(bad)
            ok = [r for r in rs if r and r.get('status') == 0 and r.get('metrics')]
            row = {'policy': p, 'runs': len(ok), 'failed_runs': [(r or {}).get('error') for r in bad]}
            own = [r['_bound'] for r in ok if '_bound' in r]
            row['bound'] = sum(own) / len(own) if own else b['BOUND']
            own_arm = [r['_bound_arm'] for r in ok if '_bound_arm' in r]
            row['bound_arm'] = sum(own_arm) / len(own_arm) if own_arm else b.get(BOUND_ARM, row['bound'])
            for key in ('availability', 'failures', 'repairs', 'routine_replacements', 'mean_time_to_repair',
                        'spares_used'):
                row[key] = mean_ci([r['metrics'][key] for r in ok])
            # wasted: replaced before failure, or scrapped unused (metrics before session 21 have no count)
            row['spares_wasted'] = mean_ci([r['metrics']['routine_replacements'] + r['metrics'].get('spares_discarded', 0.0)
                                            for r in ok])
            row['commands_per_hour'] = mean_ci([r['commands'] * 3600.0 / args.seconds for r in ok])
            exc = collections.Counter()
            for r in ok:
                exc.update(r.get('exceptions', {}))
            row['exceptions'] = dict((k, round(v / max(1, len(ok)), 1)) for k, v in exc.items())
            row['real_time_factor'] = mean_ci([r['real_time_factor'] for r in ok if r.get('real_time_factor')])[0]
            row['series'] = [series(r['out']) for r in ok]
            row['by_seed'] = dict((r['seed'], r['metrics']['availability']) for r in ok if vision == 'truth')
            row['downtime'] = mean_downtime(ok)
            rows.append(row)
        report['scenarios'].append({'facts': f, 'cycle': cycle, 'bounds': b, 'rows': rows,
                                    'paired': paired(rows)})

    # the table
    for sc in report['scenarios']:
        f = sc['facts']
        print('\n%s: %s' % (f['name'], f['description']))
        print('  %d compartments, %d installed, %d spares at the start, spares at %.4f/s, mean life %.0f s%s, '
              'replace cycle %.0f s (measured)' % (f['compartments'], f['installed'], f['stock'], f['spare_rate'],
                                                   f['mttf'], ', Weibull k=%.1f' % f['weibull_shape'] if f['weibull_shape'] else '',
                                                   sc['cycle']))
        for name, v in sc['bounds'].items():
            label = {'BOUND': 'BOUND (each run: the least of its flow, its oracle, the spare-price figure and the arm '
                              'queue at its least motion times; mean)',
                     BOUND_ARM: "BOUND with this arm (the same, the arm queue at the arm's measured times; mean)"}
            print('  %-44s %.3f' % (label.get(name, 'bound: ' + name), v))
        print('  %-16s %5s %-15s %6s %6s %7s %7s %7s %7s %7s %7s %7s  %s' % (
            'policy', 'runs', 'availability', 'of own', 'of arm', 'fail', 'repair', 'routine', 'MTTR s', 'spares',
            'wasted', 'cmd/h', 'exceptions per run'))
        for r in sc['rows']:
            a, h = r['availability']
            avail = '-' if a is None else ('%.3f' % a + (' +- %.3f' % h if h is not None else ''))

            def m(key, fmt='%.1f'):
                v = r[key][0]
                return '-' if v is None else fmt % v
            frac = '-' if a is None or not r.get('bound') else '%.0f%%' % (100.0 * a / r['bound'])
            frac_arm = '-' if a is None or not r.get('bound_arm') else '%.0f%%' % (100.0 * a / r['bound_arm'])
            print('  %-16s %5d %-15s %6s %6s %7s %7s %7s %7s %7s %7s %7s  %s' % (
                r['policy'], r['runs'], avail, frac, frac_arm, m('failures'), m('repairs'), m('routine_replacements'),
                m('mean_time_to_repair', '%.0f'), m('spares_used'), m('spares_wasted'), m('commands_per_hour', '%.0f'),
                ', '.join('%s %s' % kv for kv in sorted(r['exceptions'].items())) or '-'))
        if any(r.get('downtime') for r in sc['rows']):
            print("  where the down time went (share of the compartments' time, mean of the runs; "
                  "scripts/lib/downtime.py):")
            print('    %-16s' % 'policy' + ''.join(' %13s' % c for c in DOWNTIME_CAUSES) + ' %13s' % 'all')
            for r in sc['rows']:
                d = r.get('downtime')
                if d:
                    print('    %-16s' % r['policy'] + ''.join(' %13.3f' % d[c] for c in DOWNTIME_CAUSES) +
                          ' %13.3f' % sum(d.values()))
        if sc['paired']:
            print('  paired over the seeds (a seed gives every policy the same arrivals and agents, and a component\n'
                  '  the same life whenever it goes in; the runs still differ by timing):\n    ' +
                  ', '.join('%s %+.3f +- %.3f (%d seeds)' % (name, d, h if h is not None else float('nan'), n)
                            for name, (d, h, n) in sc['paired'].items()))
    with open(os.path.join(args.out, 'evaluation.json'), 'w') as fh:
        json.dump(report, fh, indent=1)
    plot(report, os.path.join(args.out, 'operating.png'))
    print('\nevaluate: %d runs%s in %.0f s of wall time; %d failed. %s and %s' % (
        len(results), ' tabulated' if args.report_only else '', wall, failed_runs, os.path.join(args.out, 'evaluation.json'),
        os.path.join(args.out, 'operating.png')))
    return 1 if failed_runs else 0


def mean_downtime(runs):
    """Each cause's share of the compartments' time (downtime.py), the mean over the runs that have it;
    None when none has (runs from before session 25)."""
    have = [r['downtime'] for r in runs if r.get('downtime')]
    if not have:
        return None
    return dict((c, sum(d.get(c, 0.0) for d in have) / len(have)) for c in DOWNTIME_CAUSES)


def paired(rows):
    """{'csr - reactive': (mean, half-width, n)}: the differences of availability seed by seed, csr
    against each other policy and predictive against csr. The seeds fix every random stream and each
    component's life (common random numbers), so the difference of two policies on one seed is less
    spread than either policy over the seeds; timing still makes two runs of one policy and seed
    differ (an A/A check: README)."""
    by = dict((r['policy'], r.get('by_seed', {})) for r in rows)
    pairs = [('csr', p) for p in by if p not in ('csr', 'csr (camera)')]
    if 'predictive' in by:
        pairs = [pr for pr in pairs if pr[1] != 'predictive'] + [('predictive', 'csr')]
    out = collections.OrderedDict()
    for a, b in pairs:
        common = sorted(set(by.get(a, {})) & set(by.get(b, {})))
        if len(common) < 2:
            continue
        d, h = mean_ci([by[a][k] - by[b][k] for k in common])
        out['%s - %s' % (a, b)] = (d, h, len(common))
    return out


def plot(report, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    n = len(report['scenarios'])
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.6 * n), squeeze=False)
    for ax, sc in zip(axes[:, 0], report['scenarios']):
        for r in sc['rows']:
            runs = [s for s in r['series'] if s]
            if not runs:
                continue
            grid = [float(t) for t in range(0, int(report['seconds']) + 1, 5)]

            def at(s, t):
                v = s[0][1]
                for tt, vv in s:
                    if tt > t:
                        break
                    v = vv
                return v
            ys = [[at(s, t) for t in grid] for s in runs]
            mean = [sum(c) / len(c) for c in zip(*ys)]
            line, = ax.plot(grid, mean, label=r['policy'])
            if len(ys) > 1:
                ax.fill_between(grid, [min(c) for c in zip(*ys)], [max(c) for c in zip(*ys)], alpha=0.15,
                                color=line.get_color())
        ax.axhline(sc['bounds']['BOUND'] * sc['facts']['compartments'], color='k', linestyle=':', linewidth=0.8)
        ax.set_title('%s (bound %.2f, dotted: its mean operating)' % (sc['facts']['name'], sc['bounds']['BOUND']),
                     fontsize=9)
        ax.set_ylabel('operating')
        ax.set_ylim(0, sc['facts']['compartments'] + 0.5)
        ax.legend(fontsize=7, loc='lower left', ncol=3)
    axes[-1, 0].set_xlabel('simulated time (s)')
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


if __name__ == '__main__':
    sys.exit(main())
