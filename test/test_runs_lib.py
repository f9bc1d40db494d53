#!/usr/bin/python3
"""scripts/lib/runs.py: sweep stops every process left of one run, found by the tag in its
environment, though each is in a session of its own (as roslaunch starts its nodes) and its parent
has gone; it SIGKILLs one that ignores SIGTERM, and touches no process of another run. free_udp_port
never gives a port an LCM receiver holds."""
import os
import random
import subprocess
import sys
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'scripts', 'lib'))
import socket  # noqa: E402
from runs import TAG, ephemeral_ports, free_port, free_udp_port, sweep, tagged  # noqa: E402

# a parent that starts a child in a session of its own and exits at once, leaving the child behind
LEAVE_ONE = "import os, subprocess, sys; subprocess.Popen([sys.executable, '-c', %r], preexec_fn=os.setsid)"
SLEEPER = "import time; time.sleep(120)"
STUBBORN = "import signal, time; signal.signal(signal.SIGTERM, signal.SIG_IGN); time.sleep(120)"


def leave(tag, child):
    subprocess.run([sys.executable, '-c', LEAVE_ONE % child], env=dict(os.environ, **{TAG: tag}), check=True)
    deadline = time.time() + 10
    while time.time() < deadline and not tagged(tag):
        time.sleep(0.05)
    time.sleep(0.3)   # the child has set its handlers


class TestSweep(unittest.TestCase):

    def test_a_process_left_in_a_session_of_its_own_is_stopped(self):
        tag = 'test-a-%d' % os.getpid()
        leave(tag, SLEEPER)
        self.assertEqual(len(tagged(tag)), 1, 'the child outlived its parent')
        self.assertEqual(sweep(tag, grace=5.0), 1)
        self.assertEqual(tagged(tag), [])

    def test_one_that_ignores_sigterm_is_killed(self):
        tag = 'test-b-%d' % os.getpid()
        leave(tag, STUBBORN)
        t0 = time.time()
        self.assertEqual(sweep(tag, grace=1.0), 1)
        self.assertEqual(tagged(tag), [])
        self.assertLess(time.time() - t0, 8.0)

    def test_nothing_left_and_other_runs_are_left_alone(self):
        other = subprocess.Popen([sys.executable, '-c', SLEEPER], env=dict(os.environ, **{TAG: 'other-run'}))
        try:
            self.assertEqual(sweep('test-c-%d' % os.getpid()), 0)
            self.assertEqual(sweep('other-ru'), 0, 'a tag is matched whole')
            self.assertIsNone(other.poll(), 'a process of another run was stopped')
            self.assertEqual(tagged('other-run'), [other.pid])
        finally:
            other.kill()
            other.wait()


class TestFreeUdpPort(unittest.TestCase):

    def test_a_port_an_lcm_receiver_holds_is_never_given(self):
        # LCM's udpm binds its receive socket with SO_REUSEADDR; hold 20 ports of the range that way,
        # and make the choice try them first
        held = []
        port = 20000
        while len(held) < 20:
            h = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            h.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            try:
                h.bind(('', port))
                held.append(h)
            except OSError:
                h.close()
            port += 1
        ports = [h.getsockname()[1] for h in held]

        class HeldFirst(object):
            def __init__(self):
                self.left = list(ports)

            def randrange(self, low, high):
                return self.left.pop(0) if self.left else random.randrange(low, high)
        try:
            given = free_udp_port(HeldFirst())
            self.assertNotIn(given, ports, 'a held port given out')
            # and the port can be taken as LCM takes it
            s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
            s.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
            s.bind(('', given))
            s.close()
        finally:
            for h in held:
                h.close()

    def test_the_port_lies_below_the_ephemeral_range(self):
        # a port the kernel may hand to the next socket bound to port 0 is none of a run's
        low, _ = ephemeral_ports()
        self.assertTrue(all(10000 <= free_udp_port() < low for _ in range(200)))

    def test_a_master_port_lies_below_the_ephemeral_range_and_is_not_one_listened_on(self):
        # a master's port in the ephemeral range can be taken, between choosing it and roslaunch binding
        # it, by another run's node's XML-RPC server (bound to port 0), which then answers as the master
        low, _ = ephemeral_ports()
        self.assertTrue(all(10000 <= free_port() < low for _ in range(200)))
        listening = socket.socket()
        listening.bind(('', 0 if low <= 10001 else random.randrange(10000, low)))
        listening.listen(1)
        taken = listening.getsockname()[1]

        class TakenFirst(object):
            def __init__(self):
                self.left = [taken]

            def randrange(self, low, high):
                return self.left.pop(0) if self.left else random.randrange(low, high)
        try:
            self.assertNotEqual(free_port(TakenFirst()), taken, 'a port listened on given out')
        finally:
            listening.close()



class TestIsMaster(unittest.TestCase):

    def test_a_node_that_answers_getpid_is_no_master_and_a_master_is(self):
        # rosgraph.is_master_online asks getPid, which a node's XML-RPC server answers too
        import threading
        from xmlrpc.server import SimpleXMLRPCServer
        import workcell_run
        node = SimpleXMLRPCServer(('127.0.0.1', 0), logRequests=False)
        node.register_function(lambda caller: [1, '', os.getpid()], 'getPid')
        threading.Thread(target=node.serve_forever, daemon=True).start()
        try:
            uri = 'http://127.0.0.1:%d' % node.server_address[1]
            self.assertFalse(workcell_run.is_master(uri))
            self.assertFalse(workcell_run.is_master('http://127.0.0.1:%d' % free_port()))   # nobody there
        finally:
            node.shutdown()
            node.server_close()
        port = free_port()
        master = subprocess.Popen(['rosmaster', '--core', '-p', str(port)], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
        try:
            uri = 'http://127.0.0.1:%d' % port
            deadline = time.time() + 20.0
            while not workcell_run.is_master(uri) and time.time() < deadline:
                time.sleep(0.1)
            self.assertTrue(workcell_run.is_master(uri))
        finally:
            master.terminate()
            master.wait(timeout=10)


if __name__ == '__main__':
    unittest.main()
