#!/usr/bin/python3
"""The whole workcell far faster than real time (issue #12): the default scenario, 900 simulated
seconds, the real nodes (workcell_run.py, as scripts/demo runs them), one run at a time so that each has
the machine to itself. For each seed: at 10 x with the camera (the reference), at 100 x with the
camera and the classifier without arm_sim's lockstep and at 130 x with it, and at 300 x with
truth_vision without it and 480 x with it (CASES). Each row gives the real-time factor the
plant's clock reached, the exceptions TLRPS reported (FAILED_GRASP, COLLISION, REJECTED), commands
done, availability and the mean plant seconds of a put-in; the goals beside them.

  bench_workcell.py OUT.json [--seeds 1,2,3] [--seconds 900]
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, '..', '..'))
SCENARIO = os.path.join(ROOT, 'src', 'workcell_description', 'config', 'scenarios', 'default.yaml')
# (vision, real-time factor asked, arm_sim's ~lockstep, the goal for the factor the clock reaches).
# Without the lockstep the plant runs at the factor asked throughout and the controller's milliseconds
# between motions are multiplied by it (the clock's goal met, the cycle's not); with it those
# milliseconds cost real time, and 130 x asked is about 100 x reached (workcell_sim's README, Lockstep).
CASES = [('camera', 10.0, 0.1, None), ('camera', 100.0, 0.0, 100.0), ('camera', 130.0, 0.1, 100.0),
         ('truth', 300.0, 0.0, 300.0), ('truth', 480.0, 0.1, 300.0)]


def run(vision, speed, lockstep, seed, seconds, out):
    cmd = [sys.executable, os.path.join(HERE, 'workcell_run.py'), SCENARIO, '--seed', str(seed),
           '--seconds', str(seconds), '--speed', str(speed), '--vision', vision, '--lockstep', str(lockstep),
           '--out', out]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    path = os.path.join(out, 'result.json')
    if not os.path.exists(path):
        return {'status': p.returncode, 'error': 'no result.json: ' + p.stdout[-400:]}
    with open(path) as f:
        return json.load(f)


def row(vision, speed, lockstep, seed, r):
    rep = r.get('reports', {})
    m = r.get('metrics') or {}
    return {'vision': vision, 'speed': speed, 'lockstep': lockstep, 'seed': seed, 'status': r.get('status'), 'error': r.get('error'),
            'real_time_factor': r.get('real_time_factor'), 'FAILED_GRASP': rep.get('FAILED_GRASP', 0),
            'COLLISION': rep.get('COLLISION', 0), 'REJECTED': rep.get('REJECTED', 0), 'DONE': rep.get('DONE', 0),
            'availability': m.get('availability'), 'put_in_s': (r.get('command_seconds') or {}).get('put-in'),
            'cycle_ratio': (r.get('cycle') or {}).get('mean_ratio')}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('out')
    ap.add_argument('--seeds', default='1,2,3')
    ap.add_argument('--seconds', type=float, default=900.0)
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(',')]
    rows = []
    tmp = tempfile.mkdtemp(prefix='bench_workcell.')
    print('%-7s %6s %5s %5s %8s %6s %6s %6s %6s %7s %8s %7s  %s' % (
        'vision', 'asked', 'lock', 'seed', 'reached', 'FGRASP', 'COLL', 'REJ', 'DONE', 'avail', 'put-in s', 'cycle/b',
        'goal (x real time; cycle over its bound at most 1.3)'))
    for seed in seeds:
        for vision, speed, lockstep, goal in CASES:
            r = row(vision, speed, lockstep, seed,
                    run(vision, speed, lockstep, seed, a.seconds,
                        os.path.join(tmp, '%s-%g-%g-%d' % (vision, speed, lockstep, seed))))
            r['goal_real_time_factor'] = goal
            rows.append(r)
            reached = r['real_time_factor'] or 0.0
            mark = '' if goal is None else ('at least %g x: %s' % (goal, 'met' if reached >= goal else 'MISSED'))
            if r['status']:
                mark = 'FAILED: %s' % (r['error'] or 'status %s' % r['status'])
            ratio = r['cycle_ratio']
            if ratio is not None:
                mark += '%scycle %s' % ('; ' if mark else '', 'met' if ratio <= 1.3 else 'MISSED')
            print('%-7s %6g %5g %5d %8.1f %6d %6d %6d %6d %7.3f %8s %7s  %s' % (
                vision, speed, lockstep, seed, reached, r['FAILED_GRASP'], r['COLLISION'], r['REJECTED'], r['DONE'],
                r['availability'] or 0.0, '%.1f' % r['put_in_s'] if r['put_in_s'] else '-',
                '%.2f' % ratio if ratio is not None else '-', mark))
            sys.stdout.flush()
    # the fast runs against the 10 x reference of the same seed: no more exceptions
    print('exceptions (FAILED_GRASP + COLLISION + REJECTED) against 10 x with the camera, same seed:')
    summary = []
    for vision, speed, lockstep, goal in CASES[1:]:
        for seed in seeds:
            ref = [x for x in rows if x['seed'] == seed and x['speed'] == 10.0][0]
            fast = [x for x in rows if x['seed'] == seed and x['speed'] == speed and x['vision'] == vision
                    and x['lockstep'] == lockstep][0]
            e_ref = ref['FAILED_GRASP'] + ref['COLLISION'] + ref['REJECTED']
            e_fast = fast['FAILED_GRASP'] + fast['COLLISION'] + fast['REJECTED']
            summary.append({'vision': vision, 'speed': speed, 'lockstep': lockstep, 'seed': seed, 'exceptions': e_fast,
                            'reference': e_ref, 'met': e_fast <= e_ref})
            print('  %-6s %5g x lockstep %g seed %d: %d against %d  %s' % (vision, speed, lockstep, seed, e_fast, e_ref,
                                                              'met' if e_fast <= e_ref else 'MISSED'))
    # and the same availability within the seed-to-seed spread: each fast run against the 10 x run of its
    # seed, no farther than the standard deviation of the 10 x runs over the seeds
    ref = dict((x['seed'], x['availability']) for x in rows if x['speed'] == 10.0 and x['availability'] is not None)
    spread = {}
    if len(ref) > 1:
        mean = sum(ref.values()) / len(ref)
        sd = math.sqrt(sum((v - mean) ** 2 for v in ref.values()) / (len(ref) - 1))
        print('availability against the 10 x run of the same seed, within the 10 x runs\' standard deviation '
              'over the seeds (%.3f):' % sd)
        for vision, speed, lockstep, goal in CASES[1:]:
            diffs = []
            for seed in seeds:
                fast = [x for x in rows if x['seed'] == seed and x['speed'] == speed and x['vision'] == vision
                        and x['lockstep'] == lockstep]
                if fast and fast[0]['availability'] is not None and seed in ref:
                    diffs.append(fast[0]['availability'] - ref[seed])
            inside = bool(diffs) and all(abs(d) <= sd for d in diffs)
            spread['%s-%g-%g' % (vision, speed, lockstep)] = {'differences': diffs, 'sd_10x': sd, 'within': inside}
            print('  %-6s %5g x lockstep %g: %s  %s' % (vision, speed, lockstep, ', '.join('%+.3f' % d for d in diffs),
                                                      'within' if inside else 'OUTSIDE'))
    with open(a.out, 'w') as f:
        json.dump({'seconds': a.seconds, 'seeds': seeds, 'rows': rows, 'exceptions': summary,
                   'availability_spread': spread}, f, indent=1)
    print('(plant seconds each: %g; runs one at a time; json: %s)' % (a.seconds, a.out))


if __name__ == '__main__':
    main()
