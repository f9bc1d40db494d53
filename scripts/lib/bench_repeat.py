#!/usr/bin/python3
"""The latency goals must hold in each of five consecutive runs (issue #12, item 4): CSR through ROS
(p99 under 2 ms) and the workspace description over LCM against ROS (p50 ratio at most 0.5). Runs
bench_csr_ros.py and bench_latency.py five times each, one after the other, and prints the five.

  bench_repeat.py OUT.json [--runs 5]
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))


def once(script, out):
    p = subprocess.run([sys.executable, os.path.join(HERE, script), out], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, universal_newlines=True)
    if p.returncode != 0 or not os.path.exists(out):
        return None, p.stdout[-300:]
    with open(out) as f:
        return json.load(f), ''


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('out')
    ap.add_argument('--runs', type=int, default=5)
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix='bench_repeat.')
    csr, lcm = [], []
    for k in range(a.runs):
        r, err = once('bench_csr_ros.py', os.path.join(tmp, 'csr_%d.json' % k))
        csr.append(r['csr_latency_through_ros']['p99_ms'] if r else None)
        if err:
            print('bench_csr_ros.py failed: %s' % err)
        r, err = once('bench_latency.py', os.path.join(tmp, 'lcm_%d.json' % k))
        lcm.append(r['lcm_p50_us'] / float(r['ros_p50_us']) if r and r.get('ros_p50_us') else None)
        if err:
            print('bench_latency.py failed: %s' % err)
    fmt = lambda v, f: '-' if v is None else f % v
    print('%-34s %s  %s' % ('run', '  '.join('%6d' % (k + 1) for k in range(a.runs)), 'goal'))
    ok_csr = all(v is not None and v < 2.0 for v in csr)
    ok_lcm = all(v is not None and v <= 0.5 for v in lcm)
    print('%-34s %s  under 2 ms in each: %s' % ('CSR through ROS, p99 ms', '  '.join('%6s' % fmt(v, '%.2f') for v in csr),
                                               'met' if ok_csr else 'MISSED'))
    print('%-34s %s  at most 0.5 in each: %s' % ('LCM p50 over ROS p50', '  '.join('%6s' % fmt(v, '%.2f') for v in lcm),
                                                'met' if ok_lcm else 'MISSED'))
    with open(a.out, 'w') as f:
        json.dump({'csr_p99_ms': csr, 'lcm_over_ros_p50': lcm, 'csr_met': ok_csr, 'lcm_met': ok_lcm}, f, indent=1)
    print('json: %s' % a.out)


if __name__ == '__main__':
    main()
