#!/usr/bin/python3
"""Record a CSR run with rosbag, replay it into a fresh csr_node, compare the commands."""
import os
import queue
import shutil
import signal
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospy
import rostest
from rosgraph_msgs.msg import Clock
from workcell_msgs.msg import ObjectChange, TaskCommand, TaskReport, WorldUpdate

from workcell_description import config

WORKCELL = config.load_workcell(config.package_config_dir() + '/workcell.yaml',
                                config.load_component_types(config.package_config_dir() + '/component_types.yaml'))
TOPICS = ['/clock', '/tlrps/update', '/tlrps/report', '/tlrps/command']


def start(args):
    return subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def stop(proc):
    proc.send_signal(signal.SIGINT)
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def key(cmd):
    return (cmd.id, cmd.verb, cmd.object, cmd.compartment, round(cmd.x, 6), round(cmd.y, 6))


def wait_connected(endpoints, timeout=30.0):
    deadline = time.time() + timeout
    while time.time() < deadline and any(e.get_num_connections() == 0 for e in endpoints):
        time.sleep(0.1)


class TestCsrBagReplay(unittest.TestCase):

    @classmethod
    def setUpClass(cls):
        rospy.init_node('csr_bag_replay_test')
        cls.tmp = tempfile.mkdtemp(prefix='csr_replay_')

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def record_a_run(self, bag_path):
        clock = rospy.Publisher('/clock', Clock, queue_size=1, latch=True)
        clock.publish(Clock(clock=rospy.Time.from_sec(1.0)))
        commands = queue.Queue()
        sub = rospy.Subscriber('/tlrps/command', TaskCommand, commands.put)
        upd = rospy.Publisher('/tlrps/update', WorldUpdate, queue_size=10)
        rep = rospy.Publisher('/tlrps/report', TaskReport, queue_size=10)
        csr = start(['rosrun', 'csr_reasoner', 'csr_node', '__name:=csr_recorded', '_tlrps_node:=/csr_bag_replay'])
        recorder = start(['rosbag', 'record', '-O', bag_path, '__name:=csr_recorder'] + TOPICS)
        wait_connected([sub, upd, rep])
        time.sleep(1.5)    # let the recorder subscribe to everything
        t = [1.0]

        def at(dt):
            t[0] += dt
            clock.publish(Clock(clock=rospy.Time.from_sec(t[0])))
            time.sleep(0.3)   # /clock first: the node stamps with its own clock

        def update(changes, full=False):
            msg = WorldUpdate(full=full, changes=changes)
            msg.header.stamp = rospy.Time.from_sec(t[0])
            upd.publish(msg)

        def serve(n):
            for _ in range(n):
                cmd = commands.get(timeout=10.0)
                # the recorder may hear the message that led to this command some milliseconds after
                # CSR did: let it record that message at this clock tick, not the next one (one CI run
                # had the first update recorded at the first report's time; the player then sent both
                # at once, and the report of command 1 came before the fresh node had issued it)
                time.sleep(0.5)
                at(5.0)
                # stamped as TLRPS stamps its reports: the bag's clock tick and this report share
                # one recorded time, and the player can deliver them in either order
                report = TaskReport(command_id=cmd.id, outcome=TaskReport.DONE, object=cmd.object)
                report.header.stamp = rospy.Time.from_sec(t[0])
                rep.publish(report)

        c = lambda kind, obj, x=0.0, y=0.0, typ='': ObjectChange(kind=kind, object=obj, type=typ, x=x, y=y)
        changes = [c(ObjectChange.ADD, 'workcell', WORKCELL.x, WORKCELL.y, 'workcell')]
        counters = {}
        for comp in WORKCELL.compartments[:7]:
            typ = comp.accepts[0]
            counters[typ] = counters.get(typ, 0) + 1
            changes.append(c(ObjectChange.ADD, '%s-%d' % (typ, counters[typ]), comp.x, comp.y, typ))
        for i, typ in enumerate(('cylinder', 'box', 'triangle', 'cylinder')):
            counters[typ] = counters.get(typ, 0) + 1
            changes.append(c(ObjectChange.ADD, '%s-%d' % (typ, counters[typ]), 0.05 + 0.05 * (i % 3),
                             0.21 + 0.03 * (i // 3), typ))
        update(changes, full=True)
        serve(2)                          # the two empty compartments await and get spares
        at(10.0)
        update([c(ObjectChange.FAIL, 'compartment-1-1')])
        serve(2)                          # deinstall, then no spare left for it? or install
        at(10.0)
        update([c(ObjectChange.FAIL, 'compartment-1-3')])
        serve(1)
        time.sleep(1.0)
        stop(recorder)
        stop(csr)
        for e in (sub, upd, rep, clock):
            e.unregister()

    def test_replay_reproduces_the_commands(self):
        bag_path = os.path.join(self.tmp, 'csr_run.bag')
        self.record_a_run(bag_path)
        with rosbag.Bag(bag_path) as bag:
            recorded = [key(m) for _, m, _ in bag.read_messages(topics=['/tlrps/command'])]
            counts = dict((topic, 0) for topic in TOPICS)
            for topic, _, _ in bag.read_messages():
                counts[topic] += 1
        print("recorded commands: %s; messages per topic: %s" % (recorded, counts))
        with rosbag.Bag(bag_path) as bag:
            print("recorded (topic, bag time): %s" % [(tp, round(tt.to_sec(), 2)) for tp, _, tt in bag.read_messages()][:30])
        self.assertGreaterEqual(len(recorded), 4, counts)
        self.assertGreater(counts['/tlrps/report'], 3)

        # a fresh node on its own topics; the bag's /clock drives it
        replayed = queue.Queue()
        sub = rospy.Subscriber('/replay/command', TaskCommand, replayed.put)
        csr = start(['rosrun', 'csr_reasoner', 'csr_node', '__name:=csr_replay', '_tlrps_node:=/csr_bag_replay',
                     '_tlrps_publisher:=/replay_player', '/tlrps/update:=/replay/update',
                     '/tlrps/report:=/replay/report', '/tlrps/command:=/replay/command'])
        try:
            wait_connected([sub])
            deadline = time.time() + 20
            while time.time() < deadline and len(rospy.get_published_topics()) == 0:
                time.sleep(0.1)
            time.sleep(1.0)
            # --keep-alive: a player that exits at the bag's end can take its last, still queued
            # message (here the last report) with it; it is stopped once the commands are in
            player = start(['rosbag', 'play', '__name:=replay_player', '--quiet', '--keep-alive', bag_path, '--topics', '/clock',
                            '/tlrps/update', '/tlrps/report', '/tlrps/update:=/replay/update',
                            '/tlrps/report:=/replay/report'])
            got = []
            deadline = time.time() + 120
            while len(got) < len(recorded) and time.time() < deadline:
                try:
                    got.append(key(replayed.get(timeout=0.5)))
                except queue.Empty:
                    pass
            stop(player)
            self.assertEqual(got, recorded)
        finally:
            stop(csr)


if __name__ == '__main__':
    rostest.rosrun('workcell_integration', 'csr_bag_replay', TestCsrBagReplay)
