#!/usr/bin/python3
"""Part of scripts/soak: the whole workcell for a long run (default: two simulated hours of the
default scenario with its external agents ten times as busy), all nodes live, the camera and the
classifier in the loop. Prints one table and writes soak.json beside the run:

  nodes died          'process has died' in roslaunch's output (a respawned node counts)
  exceptions          Python tracebacks, C++ terminations, FATAL lines in the nodes' output
  belief              at the end, CSR's belief against the ground truth, object by object, at a quiet
                      moment (nothing moved for 10 s of plant time, no command under way)
  lost track          the ground-truth metrics' count of components lost track of
  memory              each node's resident memory after the first ten simulated minutes and at the
                      end; the goal is less than 10 % growth
Each line has its goal beside it; the exit status is 0 only when every goal is met."""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile
import time

import yaml

GROWTH = 0.10    # at most this much more resident memory at the end


def busier(scenario_path, factor, out):
    """The scenario with its random events factor times as frequent, written into out (its paths made
    absolute, so that it works from there)."""
    with open(scenario_path) as f:
        doc = yaml.safe_load(f)
    sc = doc['scenario']
    here = os.path.dirname(os.path.abspath(scenario_path))
    for key in ('component_types', 'workcell'):
        if key in sc and not os.path.isabs(sc[key]):
            sc[key] = os.path.normpath(os.path.join(here, sc[key]))
    rates = sc.setdefault('random_events', {}).setdefault('rates', {})
    for k in list(rates):
        rates[k] = float(rates[k]) * factor
    sc['name'] = '%s-x%g' % (sc.get('name', 'scenario'), factor)
    sc['description'] = '%s; external agents %g times as busy (scripts/soak)' % (sc.get('description', ''), factor)
    path = os.path.join(out, 'soak_scenario.yaml')
    with open(path, 'w') as f:
        yaml.safe_dump(doc, f, sort_keys=False)
    return path


def exceptions(log_path):
    """The log's exceptions, one line each: a Python traceback as its exception's line and the last place
    it names (what a CI log's one line of a failure should say), others as the line that shows them."""
    pats = re.compile(r'Traceback \(most recent call last\)|terminate called|\[FATAL\]|Segmentation fault|core dumped')
    found = []
    try:
        with open(log_path, errors='replace') as f:
            lines = f.read().splitlines()
    except OSError:
        return found
    i = 0
    while i < len(lines):
        line = lines[i]
        if 'Traceback (most recent call last)' in line:
            where, j = '', i + 1
            while j < len(lines) and (lines[j].startswith((' ', '\t')) or not lines[j].strip()):
                if lines[j].strip().startswith('File '):
                    where = lines[j].strip()
                j += 1
            what = lines[j].strip() if j < len(lines) else '(the log ends)'
            found.append(('%s (%s)' % (what, where))[:300])
            i = j + 1
            continue
        if pats.search(line):
            found.append(line.strip()[:300])
        i += 1
    return found


def deaths(log_path):
    try:
        with open(log_path, errors='replace') as f:
            return [l.strip()[:200] for l in f if 'process has died' in l and 'recorder' not in l]
    except OSError:
        return []


def memory_growth(samples, settle):
    """(kB after settle, kB at the end, growth) of one node's samples [(sim t, kB)], or None: the
    medians of the first and of the last quarter of the samples after settle (one sample swings by a
    few per cent with the allocator)."""
    after = [kb for t, kb in samples if t >= settle]
    if len(after) < 4:
        return None
    q = max(1, len(after) // 4)
    first, last = sorted(after[:q])[q // 2], sorted(after[-q:])[q // 2]
    return first, last, last / float(first) - 1.0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--root', required=True)
    ap.add_argument('--scenario', default=None, help='default: the default scenario')
    ap.add_argument('--seconds', type=float, default=7200.0, help='simulated seconds (default two hours)')
    ap.add_argument('--disturbance', type=float, default=10.0, help='the external agents\' rates times this')
    ap.add_argument('--speed', type=float, default=20.0)
    ap.add_argument('--vision', default='camera', choices=['camera', 'truth'])
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--settle', type=float, default=600.0,
                    help='simulated s after which memory is judged (caches and buffers fill first)')
    ap.add_argument('--memory-period', type=float, default=5.0, help='wall s between memory samples')
    ap.add_argument('--out', default=None)
    args = ap.parse_args()
    out = os.path.abspath(args.out or os.path.join(args.root, 'results', 'soak'))
    os.makedirs(out, exist_ok=True)
    scenario = busier(args.scenario or os.path.join(args.root, 'src/workcell_description/config/scenarios/default.yaml'),
                      args.disturbance, out)
    run = os.path.join(out, 'run')
    print('soak: %.0f simulated s of %s at %gx, %s vision, seed %d; the run under %s' % (
        args.seconds, os.path.basename(scenario), args.speed, args.vision, args.seed, run))
    t0 = time.time()
    p = subprocess.run([sys.executable, os.path.join(args.root, 'scripts/lib/workcell_run.py'), scenario,
                        '--seed', str(args.seed), '--seconds', str(args.seconds), '--speed', str(args.speed),
                        '--vision', args.vision, '--memory', str(args.memory_period), '--progress',
                        '--out', run])
    wall = time.time() - t0
    try:
        with open(os.path.join(run, 'result.json')) as f:
            r = json.load(f)
    except (OSError, ValueError):
        print('soak: the run left no result.json (status %d)' % p.returncode)
        return 1
    log = os.path.join(run, 'nodes.log')
    died, exc = deaths(log), exceptions(log)
    belief = r.get('belief') or {'agree': 0, 'csr_only': [], 'truth_only': ['no belief']}
    m = r.get('metrics') or {}
    # components lost track of: at the end, at the quiet moment the belief was taken at (the metrics
    # node's count then), not at the run's last second with a command under way (between the release of
    # a part and its report CSR's belief has it where it was: x41, 1 at 299.9 s, 0 at 304.2 s), nor at
    # the metrics' last row, written as the nodes stop, after it (session 12: a spare that came at 318 s, 1 at
    # 318.9 s). The last row only where the run recorded no such moment.
    lost = m.get('lost_track', -1)
    if belief.get('quiet') and belief.get('lost_track') is not None:
        lost = float(belief['lost_track'])
    else:
        csv_path = os.path.join(run, 'metrics.csv')
        if os.path.exists(csv_path):
            with open(csv_path) as f:
                last = list(csv.DictReader(f))[-1:]
            if last:
                lost = float(last[0]['lost_track'])
    mem = dict((name, memory_growth(s, args.settle)) for name, s in (r.get('memory_kb') or {}).items())
    rows = [
        ('run reached its end', r['status'] == 0, 'status %s %s' % (r['status'], r.get('error') or '')),
        ('nodes died', not died, '%d' % len(died)),
        ('exceptions in the logs', not exc, '%d%s' % (len(exc), ', the first: ' + exc[0] if exc else '')),
        ('CSR\'s belief = ground truth', not belief['csr_only'] and not belief['truth_only'],
         '%d agree, %d only CSR, %d only the truth%s' % (belief['agree'], len(belief['csr_only']), len(belief['truth_only']),
                                                          '' if belief.get('quiet') else ' (never quiet)')),
        ('components lost track of', lost == 0, '%g%s' % (lost, '' if belief.get('quiet') else ' (never quiet)')),
    ]
    for name in sorted(mem):
        g = mem[name]
        rows.append(('memory of %s' % name, g is not None and g[2] < GROWTH,
                     'not enough samples' if g is None else '%d -> %d kB (%+.1f %%), medians' % (g[0], g[1], 100 * g[2])))
    print('%-34s %-44s %s' % ('', 'measured', 'goal'))
    goals = {'run reached its end': 'status 0', 'nodes died': '0', 'exceptions in the logs': '0',
             'CSR\'s belief = ground truth': 'every object', 'components lost track of': '0'}
    for name, ok, text in rows:
        print('%-34s %-44s %-14s %s' % (name, text[:44], goals.get(name, '< +%d %% after %.0f s' % (100 * GROWTH, args.settle)),
                                         'met' if ok else 'NOT MET'))
    print('availability %.3f, failures %g, repairs %g, %d commands %s; real-time factor %s; %.0f s of wall time' % (
        m.get('availability', 0), m.get('failures', 0), m.get('repairs', 0), r.get('commands', 0), r.get('reports'),
        r.get('real_time_factor'), wall))
    for line in (died + exc)[:10]:
        print('  ' + line)
    for line in (belief['csr_only'] + belief['truth_only'])[:10]:
        print('  belief: ' + line)
    report = {'scenario': scenario, 'seconds': args.seconds, 'settle': args.settle, 'disturbance': args.disturbance, 'speed': args.speed,
              'vision': args.vision, 'seed': args.seed, 'wall_seconds': round(wall, 1),
              'goals': dict((name, {'met': ok, 'measured': text}) for name, ok, text in rows),
              'died': died, 'exceptions': exc, 'belief': belief, 'memory_kb': r.get('memory_kb'),
              'metrics': m, 'reports': r.get('reports')}
    with open(os.path.join(out, 'soak.json'), 'w') as f:
        json.dump(report, f, indent=1)
    print('soak: %s' % os.path.join(out, 'soak.json'))
    return 0 if all(ok for _, ok, _ in rows) else 1


if __name__ == '__main__':
    sys.exit(main())
