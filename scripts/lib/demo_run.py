#!/usr/bin/python3
"""Part of scripts/demo: runs the whole workcell (the plant, vision, TLRPS, CSR, the external agents,
component failures and the metrics) on a scenario, headless, under a master of its own, and prints
what happened."""
import argparse
import os
import signal
import socket
import subprocess
import sys
import time


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('scenario')
    parser.add_argument('--seconds', type=float, default=900.0, help='plant seconds to run')
    parser.add_argument('--speed', type=float, default=60.0, help='real-time factor')
    args = parser.parse_args()
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    os.environ['ROS_MASTER_URI'] = 'http://127.0.0.1:%d' % port
    log = open(os.path.join(os.environ.get('ROS_HOME', '/tmp'), 'demo_nodes.log'), 'w')
    csv_file = os.path.join(os.environ.get('ROS_HOME', os.path.expanduser('~/.ros')), 'workcell_metrics.csv')
    if os.path.exists(csv_file):
        os.remove(csv_file)
    # the whole workcell (workcell_description/launch/workcell.launch) under a master of its own; arm_sim
    # holds its clock at 0 for 3 s of wall time, so that every node sees the run from the start
    procs = [subprocess.Popen(['roslaunch', '-p', str(port), 'workcell_description', 'workcell.launch',
                               'scenario:=' + args.scenario, 'real_time_factor:=%g' % args.speed, 'hold:=3.0',
                               # LCM multicast ignores ROS masters: a port of this run's own
                               'lcm_url:=udpm://239.255.76.67:%d?ttl=0' % (7700 + port % 200)],
                              stdout=log, stderr=log)]
    try:
        import rosgraph
        deadline = time.time() + 30
        while not rosgraph.is_master_online() and time.time() < deadline:
            time.sleep(0.1)
        import rospy
        from rosgraph_msgs.msg import Clock
        from workcell_msgs.msg import SimEvent, TaskCommand, TaskReport
        rospy.init_node('demo', anonymous=True)
        timeline, state = [], {'now': 0.0}
        verbs = {TaskCommand.PUT_IN: 'put-in', TaskCommand.PUT_AT: 'put-at', TaskCommand.PUT_DOWN: 'put-down'}
        outcomes = {TaskReport.DONE: 'DONE', TaskReport.FAILED_GRASP: 'FAILED_GRASP', TaskReport.COLLISION: 'COLLISION',
                    TaskReport.UNREACHABLE_OBJECT: 'UNREACHABLE_OBJECT',
                    TaskReport.UNREACHABLE_LOCATION: 'UNREACHABLE_LOCATION', TaskReport.REJECTED: 'REJECTED'}

        def event(e):
            what = e.type if e.action == 'spawn' else ''
            timeline.append((e.header.stamp.to_sec(), '%-11s %-6s %-12s %-9s %s' % (
                e.source, e.action, e.object, what, 'ok' if e.ok else 'REFUSED: ' + e.detail)))

        def command(c):
            arg = c.compartment if c.verb == TaskCommand.PUT_IN else '(%.3f, %.3f)' % (c.x, c.y)
            timeline.append((state['now'], 'CSR -> TLRPS %-8s %-12s %s  [command %d]' % (
                verbs.get(c.verb, c.verb), c.object, arg, c.id)))

        def report(r):
            timeline.append((r.header.stamp.to_sec(), 'TLRPS -> CSR %s [command %d]: %s' % (
                outcomes.get(r.outcome, r.outcome), r.command_id, r.detail)))
        rospy.Subscriber('/sim/events', SimEvent, event)
        rospy.Subscriber('/tlrps/command', TaskCommand, command)
        rospy.Subscriber('/tlrps/report', TaskReport, report)
        rospy.Subscriber('/clock', Clock, lambda m: state.__setitem__('now', m.clock.to_sec()))
        print('==> demo: running %.0f s of plant time at %gx real time: arm_sim, camera_sim, classifier_node, '
              'tlrps_node, csr_node, external_agent, component_failures, workcell_metrics' % (args.seconds, args.speed))
        deadline = time.time() + args.seconds / args.speed + 60
        while state['now'] < args.seconds and time.time() < deadline:
            time.sleep(0.2)
        time.sleep(1.0)
        print('==> demo: what happened (plant time: the disturbances, what CSR commanded, what TLRPS reported)')
        for t, line in sorted(timeline, key=lambda e: e[0]):
            if t <= args.seconds:
                print('  %7.1f s  %s' % (t, line))
    finally:
        for p in reversed(procs):
            p.send_signal(signal.SIGINT)
        for p in reversed(procs):
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
    # the metrics at the run's end exactly, from the time series the metrics node wrote as it stopped
    import csv
    try:
        with open(csv_file) as f:
            rows = [r for r in csv.DictReader(f) if float(r['elapsed']) <= args.seconds]
    except OSError:
        rows = []
    if not rows:
        print('demo: the metrics node wrote no time series (%s)' % csv_file)
        return 1
    m = rows[-1]
    print('==> demo: metrics from the ground truth over the first %.0f s (%s)' % (float(m['elapsed']), csv_file))
    print('  availability %.3f, failures %s, repairs %s, routine replacements %s, spares used %s, '
          'mean time to repair %.1f s, components lost track of %s' % (
              float(m['availability']), m['failures'], m['repairs'], m['routine_replacements'], m['spares_used'],
              float(m['mean_time_to_repair'] or 0.0), m['lost_track']))
    return 0


if __name__ == '__main__':
    sys.exit(main())
