#!/usr/bin/python3
"""Part of scripts/demo: the summary of a run that workcell_run.py left in a folder."""
import json
import os
import sys


def main(out):
    with open(os.path.join(out, 'result.json')) as f:
        r = json.load(f)
    m = r['metrics']
    if not m:
        print('demo: the metrics node wrote no time series (%s)' % os.path.join(out, 'ros_home'))
        return 1
    print('==> demo: metrics from the ground truth over the first %.0f s' % m['elapsed'])
    # components lost track of: at the quiet moment CSR's belief was compared with the ground truth
    # at the end (nothing moved for 10 s of plant time). The metrics' last row is an instant and can
    # fall on a spare that has just arrived, or a part just let go, before the camera shows it to CSR
    # (a demo in a fresh clone of session 17: 1 at 899.9 s, 0 at the quiet moment after)
    b = r.get('belief') or {}
    if b.get('quiet') and b.get('lost_track') is not None:
        lost = '%d (at a quiet moment at the end; %d in the last row)' % (b['lost_track'], m['lost_track'])
        if b['lost_track'] == m['lost_track']:
            lost = '%d' % b['lost_track']
    else:
        lost = '%d (in the last row; there was no quiet moment at the end)' % m['lost_track']
    print('  availability %.3f, failures %d, repairs %d, routine replacements %d, spares used %d, '
          'mean time to repair %.1f s, components lost track of %s' % (
              m['availability'], m['failures'], m['repairs'], m['routine_replacements'], m['spares_used'],
              m['mean_time_to_repair'], lost))
    if b and (b.get('csr_only') or b.get('truth_only')):
        print('  CSR\'s belief against the ground truth at the end: only CSR has %s; only the plant has %s' % (
            ', '.join(b.get('csr_only') or []) or 'nothing', ', '.join(b.get('truth_only') or []) or 'nothing'))
    print('  %d commands; reports %s; real-time factor reached %.1f' % (
        r['commands'], ', '.join('%s %d' % kv for kv in sorted(r['reports'].items())) or 'none',
        r['real_time_factor'] or 0.0))
    cy = r.get('cycle') or {}
    if cy.get('commands'):
        print('  the arm: a DONE command took %.2f times the bound of its motions on average (%.1f s against '
              '%.1f s, %d commands)' % (cy['mean_ratio'], cy['mean_seconds'], cy['mean_bound'], cy['commands']))
    cpu = r.get('cpu_share') or {}
    if cpu:
        print('  CPU, each node\'s share of one core while the clock ran: %s (%.2f in all, of %d cores)' % (
            ', '.join('%s %.2f' % kv for kv in list(cpu.items())[:6]), sum(cpu.values()), os.cpu_count() or 1))
    c = r['churn']
    print('  ids: %d Delete-then-Add of an object that never left, %d REJECTED "unknown object"' % (
        c['delete_then_add'], c['rejected_unknown_object']))
    print('==> demo: in %s:' % out)
    for name, what in (('run.bag', 'the bag of the run (rosbag info / rosbag play)'),
                       ('metrics.csv', 'the ground-truth metrics, one row a second'),
                       ('timeline.txt', 'the timeline above'), ('plot.png', 'operating compartments over time'),
                       ('result.json', 'the numbers above'), ('nodes.log', "the nodes' output")):
        if os.path.exists(os.path.join(out, name)):
            print('  %-13s %s' % (name, what))
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1]))
