"""What the scripts that start whole runs share: a free port for a run's own ROS master, seed lists, and
leaving through the finally clauses on SIGTERM."""
import signal
import socket


def free_port():
    """A TCP port nobody listens on now (for a roscore or roslaunch of one run's own)."""
    s = socket.socket()
    s.bind(('127.0.0.1', 0))
    port = s.getsockname()[1]
    s.close()
    return port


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

