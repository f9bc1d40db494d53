#!/usr/bin/python3
"""Part of scripts/bench: the LCM path against the ROS path for the same workspace description, in the
same run, between two processes, under a master of its own. LCM is received as tlrps_node receives
it (workcell_lcm's UdpmReader); with --compare a second run receives it through liblcm's own udpm
reader too, for the figure beside it (OUT with .liblcm before .json).

  bench_latency.py OUT.json [--compare]
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import time

from runs import free_port, free_udp_port


def once(exe, env, url, reader, out):
    recv = subprocess.Popen([exe, 'receive', '--count', '4000', '--lcm-url', url, '--lcm-reader', reader,
                             '--json', out], env=env)
    time.sleep(1.0)
    send = subprocess.Popen([exe, 'send', '--count', '4000', '--rate', '200', '--lcm-url', url], env=env,
                            stdout=subprocess.DEVNULL)
    send.wait(timeout=120)
    return recv.wait(timeout=60)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('out')
    ap.add_argument('--compare', action='store_true', help='also receive LCM through liblcm, for comparison')
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    exe = os.path.join(root, 'devel', 'lib', 'vision_classifier', 'latency_bench')
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port)
    url = 'udpm://239.255.76.67:%d?ttl=0' % free_udp_port()
    master = subprocess.Popen(['roscore', '-p', str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    try:
        import rosgraph
        os.environ['ROS_MASTER_URI'] = env['ROS_MASTER_URI']
        deadline = time.time() + 30
        while not rosgraph.is_master_online() and time.time() < deadline:
            time.sleep(0.1)
        status = once(exe, env, url, 'direct', a.out)
        if status == 0 and a.compare:
            base, ext = os.path.splitext(a.out)
            other = base + '.liblcm' + ext
            status = once(exe, env, url, 'liblcm', other)
            if status == 0:
                with open(a.out) as f:
                    mine = json.load(f)
                with open(other) as f:
                    theirs = json.load(f)
                mine['liblcm'] = theirs
                with open(a.out, 'w') as f:
                    json.dump(mine, f)
        return status
    finally:
        master.send_signal(signal.SIGINT)
        master.wait(timeout=15)


if __name__ == '__main__':
    sys.exit(main())
