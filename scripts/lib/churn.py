#!/usr/bin/python3
"""Part of scripts/churn: runs workcell_run.py once per seed (--jobs at a time) and prints, per seed and
in total, the Delete-then-Add of objects that never left the workcell, the Deletes of objects still
there (no Add followed), the Deletes right after an agent moved or took the object (right, counted
apart), and the
REJECTED "unknown object"; writes summary.json beside the runs."""
import argparse
import json
import os
import subprocess
import sys
import time
from runs import seeds


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('--root', required=True)
    ap.add_argument('--seeds', default='1-10')
    ap.add_argument('--seconds', type=float, default=900.0)
    ap.add_argument('--speed', type=float, default=20.0)
    ap.add_argument('--jobs', type=int, default=1)
    ap.add_argument('--vision', default='camera', choices=['camera', 'truth'])
    ap.add_argument('--scenario', default=None)
    ap.add_argument('--out', default=None)
    ap.add_argument('--bag', action='store_true', help='keep each run\'s run.bag, to look into a case')
    args = ap.parse_args()
    scenario = args.scenario or os.path.join(args.root, 'src/workcell_description/config/scenarios/default.yaml')
    out = os.path.abspath(args.out or os.path.join(args.root, 'results', 'churn'))
    os.makedirs(out, exist_ok=True)
    todo, running, results = seeds(args.seeds), [], {}
    print('churn: %s, seeds %s, %.0f s each at %gx, %s vision, %d at a time; runs under %s' % (
        os.path.basename(scenario), args.seeds, args.seconds, args.speed, args.vision, args.jobs, out))
    t0 = time.time()
    while todo or running:
        while todo and len(running) < args.jobs:
            s = todo.pop(0)
            d = os.path.join(out, 'seed-%d' % s)
            p = subprocess.Popen([sys.executable, os.path.join(args.root, 'scripts/lib/workcell_run.py'), scenario,
                                  '--seed', str(s), '--seconds', str(args.seconds), '--speed', str(args.speed),
                                  '--vision', args.vision, '--out', d] + (['--bag'] if args.bag else []), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
            running.append((s, d, p))
        time.sleep(1.0)
        for s, d, p in list(running):
            if p.poll() is None:
                continue
            running.remove((s, d, p))
            try:
                with open(os.path.join(d, 'result.json')) as f:
                    results[s] = json.load(f)
            except (OSError, ValueError):
                results[s] = {'status': p.returncode, 'error': p.stderr.read().decode(errors='replace')[-500:]}
    print('%5s %7s %13s %13s %11s %16s %12s  %s' % ('seed', 'status', 'delete->add', 'false delete',
                                                    'agent moved', 'REJECTED unknown', 'availability', 'cases'))
    total = dict(delete_then_add=0, false_deletes=0, deletes_after_an_agent_moved_it=0, rejected_unknown_object=0)
    failed = 0
    for s in sorted(results):
        r = results[s]
        c = r.get('churn')
        if r.get('status') != 0 or not c:
            failed += 1
            print('%5d %7s  %s' % (s, r.get('status'), (r.get('error') or '').strip().splitlines()[-1:] or ''))
            continue
        for k in total:
            total[k] += c[k]
        print('%5d %7s %13d %13d %11d %16d %12.3f  %s' % (
            s, 'ok', c['delete_then_add'], c['false_deletes'], c['deletes_after_an_agent_moved_it'],
            c['rejected_unknown_object'], r['metrics']['availability'],
            '; '.join('%s->%s (%s, %s)' % (k['old'], k['new'], k['object'], k['where']) for k in c['cases'][:3])))
    print('%5s %7s %13d %13d %11d %16d' % ('all', '%d ok' % (len(results) - failed), total['delete_then_add'],
                                            total['false_deletes'], total['deletes_after_an_agent_moved_it'],
                                            total['rejected_unknown_object']))
    print('churn: %.0f s of wall time' % (time.time() - t0))
    with open(os.path.join(out, 'summary.json'), 'w') as f:
        json.dump({'scenario': scenario, 'seeds': sorted(results), 'seconds': args.seconds, 'speed': args.speed,
                   'vision': args.vision, 'total': total, 'failed_runs': failed,
                   'runs': dict((str(s), results[s].get('churn')) for s in results)}, f, indent=1)
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
