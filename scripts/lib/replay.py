#!/usr/bin/python3
"""Part of scripts/replay: plays a recorded run's TLRPS-to-CSR topics (/tlrps/update, /tlrps/report) on
the recorded /clock into a fresh csr_node (the policy given, default the recorded run's), under a ROS
master of its own, and compares the commands it issues with the recorded /tlrps/command: identical,
or the first difference.

With --vision: plays the recorded camera instead (the workspace descriptions' ROS mirror
/vision/workspace, with the arm's /joint_states and /arm/status and /workcell/health, on the recorded
/clock) into a fresh tlrps_node, and compares the world its updates describe with the one the recorded
TLRPS's updates describe, at the end of the bag or, if the bag ends while a command is under way, at
the end of the last spell of --quiet s with none (what the recorded TLRPS knows of its own arm's work
in progress no picture shows): the same objects (type, and place within --tolerance), or the first
difference; ids are compared too and reported, but a fresh TLRPS does not carry out the recorded
commands, so an object the arm moved may come back under another id.

Exit status 0 when identical (the same world), 1 when they differ, 2 on bad input."""
import argparse
import json
import math
import os
import tempfile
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


VISION_TOPICS = ['/clock', '/vision/workspace', '/joint_states', '/arm/status', '/workcell/health']


def apply_update(world, msg):
    """The world as TLRPS's updates describe it: id -> (type, x, y), after one /tlrps/update."""
    if msg.full:
        world.clear()
    for c in msg.changes:
        if c.object == 'workcell' or c.object.startswith('compartment-'):
            continue
        if c.kind == 0:
            world[c.object] = (c.type, c.x, c.y)
        elif c.kind == 1 and c.object in world:
            world[c.object] = (world[c.object][0], c.x, c.y)
        elif c.kind == 2:
            world.pop(c.object, None)
    return world


def last_quiet_moment(busy, start, end, spell):
    """The latest time at which the arm had been idle for `spell` s: the end of the bag when it ends in
    such a spell, else the end of the last spell that long before a command began (busy: the
    (command, report) times of each command, report None when the bag ends first). At that moment the
    recorded and a fresh TLRPS have seen the same pictures of a still workcell for `spell` s; later,
    the recorded one knows what its arm is doing (a part it has just hidden in a compartment), the
    fresh one only what the camera shows. None when the arm was never idle that long."""
    spans = sorted((c, end if r is None else r) for c, r in busy)
    idle_from, candidates = start, []
    for c, r in spans:
        if c - idle_from >= spell:
            candidates.append(c)
        idle_from = max(idle_from, r)
    if end - idle_from >= spell:
        candidates.append(end)
    return candidates[-1] if candidates else None


def compare_worlds(recorded, replayed, tolerance):
    """(same, lines): every recorded object has a replayed one of its type within tolerance, one to one,
    and nothing is left over; lines say the first difference, or how the ids compare."""
    left = dict(replayed)
    pairs = []
    for rid, (rtype, rx, ry) in sorted(recorded.items()):
        best, bd = None, tolerance
        for pid, (ptype, px, py) in left.items():
            d = math.hypot(px - rx, py - ry)
            if ptype == rtype and (d < bd or (d == bd and pid == rid)):
                best, bd = pid, d
        if best is None:
            near = sorted((math.hypot(px - rx, py - ry), pid, ptype) for pid, (ptype, px, py) in replayed.items())
            hint = '; the nearest replayed object is %s (%s) %.1f mm away' % (near[0][1], near[0][2], 1e3 * near[0][0]) \
                if near else ''
            return False, ['the first difference: the recorded %s (%s) at (%.3f, %.3f) is not in the replayed world%s'
                           % (rid, rtype, rx, ry, hint)]
        pairs.append((rid, best, bd))
        del left[best]
    if left:
        pid = sorted(left)[0]
        ptype, px, py = left[pid]
        return False, ['the first difference: the replayed %s (%s) at (%.3f, %.3f) is not in the recorded world'
                       % (pid, ptype, px, py)]
    renamed = [(a, b) for a, b, _ in pairs if a != b]
    worst = max([d for _, _, d in pairs] or [0.0])
    lines = ['%d objects, each of the same type within %.1f mm (the largest offset %.1f mm)'
             % (len(pairs), 1e3 * tolerance, 1e3 * worst)]
    if renamed:
        lines.append('%d under other ids (the fresh TLRPS did not carry out the recorded commands), e.g. %s'
                     % (len(renamed), ', '.join('%s -> %s' % ab for ab in renamed[:5])))
    else:
        lines.append('the same ids')
    return True, lines


def join_own_master(env):
    """Once the replay's own master is up: sim time on it, and this process a node under it."""
    import rosgraph
    deadline = time.time() + 30
    while not rosgraph.is_master_online() and time.time() < deadline:
        time.sleep(0.1)
    subprocess.run(['rosparam', 'set', '/use_sim_time', 'true'], env=env, check=True)
    import rospy
    rospy.init_node('replay', disable_signals=True)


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
    ap.add_argument('--vision', action='store_true',
                    help='replay the recorded camera into a fresh tlrps_node and compare its world')
    ap.add_argument('--tolerance', type=float, default=0.005, help='m: with --vision, the same place')
    ap.add_argument('--quiet', type=float, default=5.0,
                    help='s: with --vision, the worlds are compared at the end of the last spell this long with no '
                         'command under way (the end of the bag if it ends in one)')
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
    if scenario and not os.path.isfile(scenario):
        print('replay: no scenario file %s' % scenario, file=sys.stderr)
        return 2
    if args.vision:
        return replay_vision(bag_path, scenario, args)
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
        join_own_master(env)
        import rospy
        from workcell_msgs.msg import TaskCommand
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


def replay_vision(bag_path, scenario, args):
    import rosbag
    try:
        with rosbag.Bag(bag_path) as bag:
            info = bag.get_type_and_topic_info().topics
            start, end = bag.get_start_time(), bag.get_end_time()
            issued, answered = {}, {}
            for topic, msg, t in bag.read_messages(topics=['/tlrps/command', '/tlrps/report']):
                (issued if topic == '/tlrps/command' else answered).setdefault(msg.id if topic == '/tlrps/command'
                                                                               else msg.command_id, t.to_sec())
            at = last_quiet_moment([(c, answered.get(i)) for i, c in issued.items()], start, end, args.quiet)
            if at is None:
                at = end
            recorded = {}
            for _, msg, _ in bag.read_messages(topics=['/tlrps/update']):
                if msg.header.stamp.to_sec() <= at:
                    apply_update(recorded, msg)
            frames = info['/vision/workspace'].message_count if '/vision/workspace' in info else 0
    except (rosbag.ROSBagException, OSError) as e:
        print('replay: cannot read %s: %s' % (bag_path, e), file=sys.stderr)
        return 2
    missing = [t for t in VISION_TOPICS + ['/tlrps/update'] if t not in info and t != '/workcell/health']
    if missing:
        print('replay: the bag has no %s: record with workcell.launch record:=true or scripts/demo (which record '
              'the camera\'s mirror, the arm and TLRPS\'s updates)' % ', '.join(missing), file=sys.stderr)
        return 2

    port = free_port()
    work = tempfile.mkdtemp(prefix='replay_vision_')
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_HOME=work)  # no TLRPS state carried on
    os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
    log = open(os.path.join(os.path.dirname(bag_path), 'replay_vision_nodes.log'), 'w')
    master = subprocess.Popen(['roscore', '-p', str(port)], stdout=log, stderr=subprocess.STDOUT, env=env)
    tlrps = player = None
    replayed = {}
    updates = []
    try:
        join_own_master(env)
        import rospy
        from workcell_msgs.msg import WorldUpdate
        sub = rospy.Subscriber('/replay/update', WorldUpdate, updates.append, queue_size=1000)
        cmd = ['rosrun', 'tlrps_control', 'tlrps_node', '__name:=tlrps', '_vision:=ros', '_home_at_start:=false',
               '_marker_rate:=0', '/tlrps/update:=/replay/update']
        if scenario:
            cmd.append('_scenario_file:=' + scenario)
        tlrps = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + 30
        while sub.get_num_connections() == 0 and time.time() < deadline:
            if tlrps.poll() is not None:
                print('replay: tlrps_node ended at start (%s)' % log.name, file=sys.stderr)
                return 2
            time.sleep(0.1)
        time.sleep(1.0)
        print('replay --vision: %s (%d frames of /vision/workspace) into a fresh tlrps_node' % (bag_path, frames))
        player = subprocess.Popen(['rosbag', 'play', '__name:=replay_player', '--quiet', '-r', str(args.rate), bag_path,
                                   '--topics'] + VISION_TOPICS, stdout=log, stderr=subprocess.STDOUT, env=env)
        deadline = time.time() + 60 + 2.0 * end / max(args.rate, 1e-3)
        while time.time() < deadline and player.poll() is None:
            time.sleep(0.2)
        time.sleep(2.0)  # the last frames' updates
    finally:
        stop(player)
        stop(tlrps)
        stop(master)
        log.close()
    for u in updates:
        if u.header.stamp.to_sec() <= at:
            apply_update(replayed, u)
    if not updates:
        print('replay: DIFFERENT: the fresh tlrps_node sent no update (%s)' % log.name)
        return 1
    same, lines = compare_worlds(recorded, replayed, args.tolerance)
    when = 'at the end of the bag' if at >= end else \
        'at %.1f s, the end of the arm\'s last still spell of %.0f s or more (the bag ends at %.1f s, a command under way)' \
        % (at, args.quiet, end)
    print('replay: %s: the world %s, recorded (%d objects) against replayed (%d objects): %s'
          % ('IDENTICAL' if same else 'DIFFERENT', when, len(recorded), len(replayed), '; '.join(lines)))
    return 0 if same else 1


if __name__ == '__main__':
    sys.exit(main())
