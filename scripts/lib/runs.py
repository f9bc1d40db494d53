"""What the scripts that start whole runs share: free ports for a run's own ROS master and LCM, seed lists,
leaving through the finally clauses on SIGTERM, and stopping whatever is left of a run."""
import os
import random
import signal
import socket
import time


def free_port(rng=random):
    """A TCP port nobody listens on now, below the kernel's ephemeral range, for a roscore or roslaunch
    of one run's own. Below that range, because a port in it, free when chosen, can be handed to the
    next socket bound to port 0 before the master binds it: another run's node, whose XML-RPC server
    then answers in the master's place (session 19, busy, csr, seed 6: roslaunch failed on
    'method "hasParam" is not supported', and the run's watcher waited on that node for good)."""
    return _free_below_ephemeral(socket.SOCK_STREAM, 'TCP', rng)


def ephemeral_ports(path='/proc/sys/net/ipv4/ip_local_port_range'):
    """(low, high) of the ports the kernel hands out to sockets bound to port 0."""
    try:
        with open(path) as f:
            low, high = (int(x) for x in f.read().split())
        return low, high
    except (OSError, ValueError):
        return 32768, 60999   # Linux's default


def free_udp_port(rng=random):
    """A UDP port no socket is bound to now, below the kernel's ephemeral range, for one run's own LCM
    multicast (LCM ignores ROS masters, and two runs on one port hear each other's workspace
    descriptions: both runs of session 16's evaluation that shared one fell to 0.13 and 0.22).
    Below the ephemeral range, because a port in it, free when chosen, is handed to the next socket
    bound to port 0 (another run's LCM sender, say), and LCM's receiver then cannot bind it (session
    17, wearout, csr, seed 3: "bind: Address already in use", TLRPS heard no picture, 0 commands)."""
    return _free_below_ephemeral(socket.SOCK_DGRAM, 'UDP', rng)


def _free_below_ephemeral(kind, name, rng):
    low = 10000
    high = max(low + 1000, min(ephemeral_ports()[0], 65536))
    for _ in range(1000):
        port = rng.randrange(low, high)
        s = socket.socket(socket.AF_INET, kind)
        try:
            s.bind(('', port))   # no SO_REUSEADDR: a port held by anyone (LCM's, with it; TIME_WAIT) is not free
        except OSError:
            continue
        finally:
            s.close()
        return port
    raise RuntimeError('no free %s port in %d to %d' % (name, low, high - 1))


def seeds(text):
    """'1-3,7' -> [1, 2, 3, 7]."""
    out = []
    for part in text.split(','):
        a, _, b = part.partition('-')
        out += list(range(int(a), int(b or a) + 1))
    return out


def stop_on_sigterm():
    """A SIGTERM (kill, timeout, a cancelled job) raises SystemExit, so that the finally clauses that
    stop what the script started run, as they do on Ctrl-C; by default Python would just end."""
    def terminated(signum, _frame):
        raise SystemExit(128 + signum)
    signal.signal(signal.SIGTERM, terminated)


TAG = 'WORKCELL_RUN'   # the environment variable that marks every process of one run


def run_tag(out, pid):
    """The tag of the run that writes to directory out, started by workcell_run process pid."""
    return '%s:%d' % (os.path.abspath(out), pid)


def tagged(tag):
    """The pids of the live processes whose environment has WORKCELL_RUN=tag (a zombie has none)."""
    mark = ('%s=%s' % (TAG, tag)).encode() + b'\0'
    found = []
    for pid in os.listdir('/proc'):
        if not pid.isdigit() or int(pid) == os.getpid():
            continue
        try:
            with open('/proc/%s/environ' % pid, 'rb') as f:
                env = f.read()
        except OSError:
            continue
        if env.startswith(mark) or b'\0' + mark in env:
            found.append(int(pid))
    return found


def sweep(tag, grace=10.0):
    """Stop every process left of the run tagged `tag` once its roslaunch has gone: SIGTERM, then
    SIGKILL after grace s to any still there. roslaunch starts each node in a session of its own
    (setsid), so no signal to its group reaches them, and a roslaunch told to stop while it is still
    starting nodes can exit with its master and some nodes running ("cannot add process ... after
    process monitor has been shut down"); the environment they inherit still marks them. Returns
    how many processes were left."""
    left = tagged(tag)
    for sig, wait in ((signal.SIGTERM, grace), (signal.SIGKILL, 5.0)):
        pids = tagged(tag)
        if not pids:
            break
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.time() + wait
        while time.time() < deadline and tagged(tag):
            time.sleep(0.1)
    return len(left)
