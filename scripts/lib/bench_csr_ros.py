#!/usr/bin/python3
"""CSR latency through ROS: the real csr_node under its own master; a stand-in publishes an update
(or a report) and times until the command arrives. Includes both topic hops (TCPROS on loopback).

Each round on the default 3 x 3 workcell: Fail of a compartment -> deinstall command; DONE -> install
command; then the scrapped component is deleted and a fresh spare of its type added (no command).
"""
import json
import os
import queue
import subprocess
import sys
import time
import warnings
from runs import free_port

# 500 rounds, 1,000 commands: the p99 is the tenth slowest. With 100 rounds it was the second
# slowest of 200, one scheduler hiccup of the VM deciding a run.
ROUNDS = 500
SPARE_SPOTS = {'cylinder': (0.05, 0.21), 'box': (0.10, 0.21), 'triangle': (0.15, 0.21)}


def main(out):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    os.environ.update(env)
    procs = [subprocess.Popen(['roscore', '-p', str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        import rosgraph
        deadline = time.time() + 20
        while not rosgraph.is_master_online() and time.time() < deadline:
            time.sleep(0.1)
        procs.append(subprocess.Popen(['rosrun', 'csr_reasoner', 'csr_node', '__name:=csr', '_cycle_period:=1.0', '_tlrps_node:=/bench_tlrps_stand_in'],
                                      env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        return run(out)
    finally:
        for p in reversed(procs):
            p.terminate()
            try:
                p.wait(timeout=10)
            except subprocess.TimeoutExpired:
                p.kill()


def run(out):
    import rospy
    from workcell_msgs.msg import ObjectChange, TaskCommand, TaskReport, WorldUpdate
    from workcell_description import config

    types = config.load_component_types(config.package_config_dir() + '/component_types.yaml')
    wc = config.load_workcell(config.package_config_dir() + '/workcell.yaml', types)
    rospy.init_node('bench_tlrps_stand_in')
    commands = queue.Queue()
    sub = rospy.Subscriber('/tlrps/command', TaskCommand, lambda msg: commands.put((time.perf_counter(), msg)),
                           tcp_nodelay=True)
    with warnings.catch_warnings():
        # synchronous, so that the stand-in's own writer thread is not part of what is measured
        warnings.simplefilter('ignore', SyntaxWarning)
        upd = rospy.Publisher('/tlrps/update', WorldUpdate, queue_size=None)
        rep = rospy.Publisher('/tlrps/report', TaskReport, queue_size=None)
    deadline = time.time() + 30
    while time.time() < deadline and min(sub.get_num_connections(), upd.get_num_connections(),
                                         rep.get_num_connections()) == 0:
        time.sleep(0.1)
    counters = dict((t, 0) for t in types)

    def new_id(t):
        counters[t] += 1
        return '%s-%d' % (t, counters[t])

    def change(kind, obj, x=0.0, y=0.0, t=''):
        return ObjectChange(kind=kind, object=obj, type=t, x=x, y=y, theta=0.0)

    def send_update(changes, full=False):
        msg = WorldUpdate(full=full, changes=changes)
        msg.header.stamp = rospy.Time.now()
        start = time.perf_counter()
        upd.publish(msg)
        return start

    def send_report(cmd):
        start = time.perf_counter()
        rep.publish(TaskReport(command_id=cmd.id, outcome=TaskReport.DONE, object=cmd.object))
        return start

    def expect(start):
        t, cmd = commands.get(timeout=10.0)
        return (t - start) * 1e3, cmd

    changes = [change(ObjectChange.ADD, 'workcell', wc.x, wc.y, 'workcell')]
    installed = {}
    for c in wc.compartments:
        cid = new_id(c.accepts[0])
        installed[c.id] = cid
        changes.append(change(ObjectChange.ADD, cid, c.x, c.y, c.accepts[0]))
    for t, (x, y) in SPARE_SPOTS.items():
        changes.append(change(ObjectChange.ADD, new_id(t), x, y, t))
    send_update(changes, full=True)
    time.sleep(1.0)
    latencies = []
    for k in range(ROUNDS):
        cpt = wc.compartments[k % len(wc.compartments)]
        ms, deinstall = expect(send_update([change(ObjectChange.FAIL, cpt.id)]))
        latencies.append(ms)
        ms, install = expect(send_report(deinstall))
        latencies.append(ms)
        send_report(install)
        spare_type = install.object.rsplit('-', 1)[0]
        x, y = SPARE_SPOTS[spare_type]
        send_update([change(ObjectChange.DELETE, deinstall.object),
                     change(ObjectChange.ADD, new_id(spare_type), x, y, spare_type)])
        time.sleep(0.05)
        try:
            extra = commands.get_nowait()
            raise RuntimeError('unexpected command %s %s' % (extra[1].verb, extra[1].object))
        except queue.Empty:
            pass
    latencies.sort()
    row = {'compartments': len(wc.compartments), 'commands': len(latencies),
           'p50_ms': latencies[len(latencies) // 2], 'p99_ms': latencies[int(len(latencies) * 0.99)],
           'max_ms': latencies[-1]}
    print('%-13s %9s %9s %9s %9s' % ('compartments', 'commands', 'p50 ms', 'p99 ms', 'max ms'))
    print('%-13d %9d %9.3f %9.3f %9.3f' % (row['compartments'], row['commands'], row['p50_ms'], row['p99_ms'],
                                          row['max_ms']))
    with open(out, 'w') as f:
        json.dump({'csr_latency_through_ros': row}, f, indent=2)
    print('written %s' % out)
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else 'bench_csr_ros.json'))
