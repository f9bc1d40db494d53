#!/usr/bin/python3
"""Part of scripts/replay: plays a recorded run's TLRPS-to-CSR topics (/tlrps/update, /tlrps/report) on
the recorded /clock into a fresh csr_node (the policy given, default the recorded run's), under a ROS
master of its own, and compares the commands it issues with the recorded /tlrps/command: identical,
or the first difference. Exit status 0 when identical, 1 when they differ, 2 on bad input."""
import argparse
import json
import os
import queue
import signal
import subprocess
import sys
import time
from runs import free_port


def key(c):
    return (c.id, c.verb, c.object, c.compartment, round(c.x, 4), round(c.y, 4))


def show(k):
    verbs = {0: 'put-in', 1: 'put-at', 2: 'put-down'}
    cid, verb, obj, cpt, x, y = k
    return 'command %d: %s %s %s' % (cid, verbs.get(verb, verb), obj or '(held)', cpt or '(%.3f, %.3f)' % (x, y))


def stop(p):
    if p is None or p.poll() is not None:
        return
    p.send_signal(signal.SIGINT)
    try:
        p.wait(timeout=15)
    except subprocess.TimeoutExpired:
        p.kill()
        p.wait()


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument('bag')
    ap.add_argument('--policy', default=None, help='csr | reactive | fifo | predictive (default: the recorded run\'s)')
    ap.add_argument('--scenario', default=None, help='the run\'s scenario (default: from result.json beside the bag)')
    ap.add_argument('--rate', type=float, default=10.0,
                    help="rosbag play rate (the bag's clock is plant time: 10 plays a 900 s run in 90 s)")
    args = ap.parse_args()
    bag_path = os.path.abspath(args.bag)
    if not os.path.isfile(bag_path):
        print('replay: no bag %s' % bag_path, file=sys.stderr)
        return 2
    recorded_run = {}
    beside = os.path.join(os.path.dirname(bag_path), 'result.json')
    if os.path.exists(beside):
        with open(beside) as f:
            recorded_run = json.load(f)
    scenario = args.scenario or recorded_run.get('scenario')
    policy = args.policy or recorded_run.get('policy') or 'csr'
    if policy == 'none':
        print('replay: the recorded run had no CSR (policy none); give --policy', file=sys.stderr)
        return 2
    import rosbag
    try:
        with rosbag.Bag(bag_path) as bag:
            info = bag.get_type_and_topic_info().topics
            recorded = [key(m) for _, m, _ in bag.read_messages(topics=['/tlrps/command'])
                        if m.source in ('csr', '')]
            end = bag.get_end_time()
    except (rosbag.ROSBagException, OSError) as e:
        print('replay: cannot read %s: %s' % (bag_path, e), file=sys.stderr)
        return 2
    missing = [t for t in ('/clock', '/tlrps/update', '/tlrps/report') if t not in info]
    if missing:
        print('replay: the bag has no %s: record with workcell.launch record:=true or scripts/demo' % ', '.join(missing),
              file=sys.stderr)
        return 2

    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    log = open(os.path.join(os.path.dirname(bag_path), 'replay_nodes.log'), 'w')
    master = subprocess.Popen(['roscore', '-p', str(port)], stdout=log, stderr=subprocess.STDOUT, env=env)
    csr = player = None
    try:
        import rosgraph
        deadline = time.time() + 30
        while not rosgraph.is_master_online() and time.time() < deadline:
            time.sleep(0.1)
        subprocess.run(['rosparam', 'set', '/use_sim_time', 'true'], env=env, check=True)
        import rospy
        from workcell_msgs.msg import TaskCommand
        rospy.init_node('replay', disable_signals=True)
        got = queue.Queue()
        sub = rospy.Subscriber('/replay/command', TaskCommand, got.put, queue_size=1000)
        cmd = ['rosrun', 'csr_reasoner', 'csr_node', '__name:=csr', '_policy:=' + policy, '_tlrps_node:=/replay',
               '_tlrps_publisher:=/replay_player',
               '/tlrps/update:=/replay/update', '/tlrps/report:=/replay/report', '/tlrps/command:=/replay/command']
        if scenario:
            cmd.append('_scenario_file:=' + scenario)
        csr = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + 30
        while sub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)
        time.sleep(1.0)
        print('replay: %s (%d recorded commands) into a fresh csr_node, policy %s' % (bag_path, len(recorded), policy))
        player = subprocess.Popen(['rosbag', 'play', '__name:=replay_player', '--quiet', '--keep-alive', '-r', str(args.rate), bag_path,
                                   '--topics', '/clock', '/tlrps/update', '/tlrps/report', '/tlrps/update:=/replay/update',
                                   '/tlrps/report:=/replay/report'], stdout=log, stderr=subprocess.STDOUT, env=env)
        replayed = []
        deadline = time.time() + 60 + 2.0 * (end - 0.0) / max(args.rate, 1e-3) / 1.0
        while time.time() < deadline and len(replayed) < len(recorded):
            try:
                replayed.append(key(got.get(timeout=0.5)))
            except queue.Empty:
                if player.poll() is not None:
                    break
            if replayed and replayed[-1] != recorded[len(replayed) - 1]:
                break
        time.sleep(1.0)
        while not got.empty():
            replayed.append(key(got.get()))
    finally:
        stop(player)
        stop(csr)
        stop(master)
        log.close()
    for i, (a, b) in enumerate(zip(recorded, replayed)):
        if a != b:
            print('replay: DIFFERENT at the %d. command: recorded %s, replayed %s' % (i + 1, show(a), show(b)))
            return 1
    if len(replayed) != len(recorded):
        print('replay: DIFFERENT: %d commands recorded, %d replayed%s' % (
            len(recorded), len(replayed), '; the first missing: ' + show(recorded[len(replayed)])
            if len(replayed) < len(recorded) else '; the first extra: ' + show(replayed[len(recorded)])))
        return 1
    print('replay: IDENTICAL: the %d commands of the fresh csr_node are the recorded ones' % len(recorded))
    return 0


if __name__ == '__main__':
    sys.exit(main())
