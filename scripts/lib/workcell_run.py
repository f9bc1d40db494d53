#!/usr/bin/python3
"""One run of the whole workcell (workcell_bringup/launch/workcell.launch: the plant, vision, TLRPS,
CSR, the external agents, the failures and the ground-truth metrics), headless, under a ROS master and
an LCM port of its own, so that several can run at once. It watches the run from outside, as a user
would, and writes into --out:

  nodes.log      what the nodes said
  timeline.txt   the disturbances, every Fail TLRPS reported, every command and its report, each TLRPS
                 id shown with the ground-truth object it is (matched by type and position)
  metrics.csv    the ground-truth metrics' time series (workcell_metrics)
  result.json    the settings, the final metrics, commands and reports by outcome, exceptions by kind,
                 the ids' churn, the real-time factor reached, CSR's belief against the ground truth
                 at the end, each node's share of one core while the clock ran (cpu_share), where the
                 compartments' down time went (downtime: downtime.py's causes, shares of their time), and with
                 --memory each node's resident memory as it went
  run.bag        with --bag: the interface topics, the vision mirror, CSR's belief, the ground truth, /clock
  plot.png       with --plot: operating compartments over time, failures and repairs marked

Arguments NAME:=VALUE after the scenario go to workcell.launch as they are, for its arguments that
have no option here (home_idle:=1, check_step:=0.0004); one the runner sets itself is refused (exit 2).

Exit status: 0 when the run reached --seconds; 3 when a node died (its error is printed); 2 for a bad
argument; 1 otherwise. Used by scripts/demo, scripts/evaluate and scripts/churn."""
import argparse
import collections
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from downtime import Downtime
from runs import TAG, free_port, free_udp_port, run_tag, stop_on_sigterm, sweep

VERBS = {0: 'put-in', 1: 'put-at', 2: 'put-down'}
OUTCOMES = ('DONE', 'FAILED_GRASP', 'COLLISION', 'UNREACHABLE_OBJECT', 'UNREACHABLE_LOCATION', 'REJECTED')
MATCH = 0.025   # m: a TLRPS object is the ground-truth object of its type nearest it, if this near
WATCHER = 'workcell_run_%d' % os.getpid()   # this watcher's node: the last to subscribe /csr/workcell
REDETECT = 60.0  # s: an Add this soon after a false Delete, of the same ground-truth object, is churn


class Watch(object):
    """What the run did, from its topics: the timeline, TLRPS ids matched to the ground truth, churn."""

    def __init__(self):
        self.now = 0.0
        self._truth = {}         # ground-truth id -> SimObject, of _truth_of (the truth property)
        self._truth_of = None
        self.world = {}          # TLRPS id -> [type, x, y]
        self.plant_of = {}       # TLRPS id -> ground-truth id
        self.timeline = []       # (t, text)
        self.commands, self.reports = {}, []
        self.moved_at = collections.defaultdict(list)   # ground-truth id -> times an agent moved or removed it
        self.removed = set()
        self.false_deletes = []  # (t, TLRPS id, ground-truth id, where)
        self.churn = []          # (t deleted, t added, old id, new id, ground-truth id, where)
        self.after_move = 0      # Deletes of an object an agent had just moved or taken (right, not churn)
        self.metrics = None
        self.events = []         # (t, 'failure' | 'repair', text) for the plot
        self.hidden = set()      # components that failed hidden (their break is not another failure)
        self.last_event = ''
        self.until = float('inf')
        self.issued_at = {}      # command id -> when it was sent
        self.cycles = []         # /tlrps/cycle: each command's plant seconds against its bound
        self.answered = set()    # commands with a report, the run's end or after
        self.spare_times = []    # when the spare supply brought a spare (put down, or refused: no room)
        self.spare_types = []    # of which type each was
        self.spares_refused = 0  # of them, those not put down
        self.recent_adds = []    # (t, TLRPS id, ground-truth id) of the Adds of the last REDETECT s
        self.seen_full = False   # a full update has come (the later ones restate what it said)
        self.truth_msg = None    # the latest /sim/objects
        self.placed_at = {}      # TLRPS id -> when TLRPS last said where it is (Add or Move)
        self.truth_sig, self.truth_changed = None, 0.0  # what the plant's objects were, and since when
        self.downtime = None     # a Downtime, given the workcell: where the compartments' down time goes
        self.lock = threading.Lock()   # the callbacks come on threads of their own; the Downtime is one

    def name(self, tid):
        g = self.plant_of.get(tid)
        return '%s [%s]' % (tid, g) if g else tid

    def match(self, type_name, x, y):
        best, bd = None, MATCH
        for o in self.truth.values():
            d = math.hypot(o.x - x, o.y - y)
            if o.type == type_name and d < bd:
                best, bd = o.id, d
        return best

    def where(self, gid):
        o = self.truth.get(gid)
        if o is None:
            return 'gone'
        return 'held' if o.held else (o.compartment or 'table')

    def on_clock(self, msg):
        self.now = msg.clock.to_sec()

    @property
    def truth(self):
        """ground-truth id -> SimObject, of the latest /sim/objects (built when asked: the plant sends
        it twice a second of its time, 280 times a second of wall time at 140 x)"""
        msg = self.truth_msg
        if msg is not self._truth_of:
            self._truth, self._truth_of = dict((o.id, o) for o in msg.objects), msg
        return self._truth

    def on_objects(self, msg):
        self.truth_msg = msg
        t = msg.header.stamp.to_sec()
        if self.downtime is not None and t <= self.until:
            with self.lock:
                self.downtime.observe(t, msg.objects)

    def compartment_of(self, tid):
        """The compartment the ground-truth object TLRPS calls tid is in ('' none, or not known)."""
        g = self.plant_of.get(tid)
        if g is None and tid in self.world:
            g = self.match(*self.world[tid])
        o = self.truth.get(g) if g else None
        return o.compartment if o is not None and not o.held else ''

    def check_truth(self):
        """Notes when the plant's objects last moved (truth_changed), from the latest /sim/objects: called
        a few times a second of wall time by the run's loop and by quiet(); a change is dated at the check
        that sees it, a little late, never early."""
        msg = self.truth_msg
        if msg is None:
            return
        sig = tuple(sorted((o.id, round(o.x, 3), round(o.y, 3), o.held) for o in msg.objects))
        if sig != self.truth_sig:
            self.truth_sig, self.truth_changed = sig, self.now

    def quiet(self, seconds):
        """Nothing in the plant moved for `seconds` of its time and every command has its report."""
        self.check_truth()
        return self.now - self.truth_changed >= seconds and all(c in self.answered for c in self.commands)

    def on_event(self, e):
        t = e.header.stamp.to_sec()
        if t > self.until:
            return  # after the run's end (the nodes run on while they are stopped: far faster than real
            # time, seconds of wall time are thousands of plant seconds): not part of the run
        if e.ok and e.action in ('move', 'remove'):
            self.moved_at[e.object].append(t)
        if e.ok and e.action == 'remove':
            self.removed.add(e.object)
        what = e.type if e.action == 'spawn' else ''
        text = '%-11s %-6s %-12s %-9s %s' % (e.source, e.action, e.object, what, 'ok' if e.ok else 'REFUSED: ' + e.detail)
        self.timeline.append((t, text))
        if e.ok and e.action == 'fail':
            self.hidden.add(e.object)        # a hidden failure: it happened at t, its break comes later
            if self.downtime is not None:
                with self.lock:
                    self.downtime.hidden_failure(t, e.object)
            self.events.append((t, 'failure', e.object))
        elif e.ok and e.action == 'break' and e.object not in self.hidden:
            self.events.append((t, 'failure', e.object))
        if e.action == 'spawn' and e.source == 'spares':
            # every spare the supply brought, also one that found no room or the arm at its place: the
            # bounds take these, the same for every policy of a seed (a policy that kept room would
            # have had it)
            self.spare_times.append(t)
            self.spare_types.append(e.type)
            if not e.ok:
                self.spares_refused += 1
        self.last_event = '%s %s' % (e.action, e.object)

    def on_cycle(self, c):
        if c.header.stamp.to_sec() <= self.until:
            self.cycles.append(c)

    def on_update(self, msg):
        from workcell_msgs.msg import ObjectChange
        t = msg.header.stamp.to_sec() or self.now
        if t > self.until:
            return  # the run is over: the nodes are stopping, their pictures with them
        if msg.full:
            self.world = {}
        for c in msg.changes:
            if c.kind == ObjectChange.FAIL and msg.full and self.seen_full:
                continue  # a later full update restates the Fails CSR has been told of
            if c.kind == ObjectChange.FAIL:
                inside = [o.id for o in self.truth.values() if o.compartment == c.object]
                if self.downtime is not None:
                    with self.lock:
                        self.downtime.fail(t, c.object)
                self.timeline.append((t, 'TLRPS -> CSR Fail %s [%s]' % (c.object, ', '.join(inside) or 'empty')))
                continue
            if c.object == 'workcell' or c.object.startswith('compartment-'):
                continue
            if c.kind == ObjectChange.ADD:
                if c.object not in self.world:
                    self.placed_at[c.object] = t
                self.world[c.object] = [c.type, c.x, c.y]
                g = self.match(c.type, c.x, c.y)
                if g:
                    self.plant_of[c.object] = g
                if not msg.full:
                    self.added(t, c.object, g)
            elif c.kind == ObjectChange.MOVE and c.object in self.world:
                self.world[c.object][1:] = [c.x, c.y]
                self.placed_at[c.object] = t
                g = self.match(self.world[c.object][0], c.x, c.y)
                if g:
                    self.plant_of[c.object] = g
            elif c.kind == ObjectChange.DELETE and c.object in self.world:
                self.deleted(t, c.object)
        self.seen_full = self.seen_full or msg.full

    def deleted(self, t, tid):
        typ, x, y = self.world.pop(tid)
        g = self.plant_of.get(tid) or self.match(typ, x, y)
        since = self.placed_at.pop(tid, t - 30.0)
        if g and any(min(since, t - 30.0) <= tm <= t for tm in self.moved_at.get(g, [])):
            # an agent moved it far, or took it, since TLRPS last said where it is (or in the last 30 s):
            # a Delete (and an Add elsewhere) is right
            self.after_move += 1
        elif g and g in self.truth and g not in self.removed:
            # the object is still in the workcell: a Delete of something that did not leave; churn if
            # another id was added for it a little before (Add-then-Delete) or is soon (Delete-then-Add)
            before = [a for a in self.recent_adds if a[2] == g and a[1] != tid and 0.0 <= t - a[0] <= REDETECT]
            if before:
                self.churn.append((t, before[-1][0], tid, before[-1][1], g, self.where(g)))
                self.timeline.append((t, 'TLRPS id churn: %s deleted, %s had been added for the same %s at %.1f s'
                                      % (tid, before[-1][1], g, before[-1][0])))
            else:
                self.false_deletes.append((t, tid, g, self.where(g)))

    def added(self, t, tid, g):
        if not g:
            return
        self.recent_adds = [a for a in self.recent_adds if t - a[0] <= REDETECT] + [(t, tid, g)]
        for k, (td, old, gd, where) in enumerate(self.false_deletes):
            if gd == g and 0.0 <= t - td <= REDETECT and old != tid:
                self.churn.append((td, t, old, tid, g, where))
                self.timeline.append((t, 'TLRPS id churn: %s deleted at %.1f s, %s added for the same %s (%s)'
                                      % (old, td, tid, g, where)))
                del self.false_deletes[k]
                return

    def on_command(self, c):
        if (c.header.stamp.to_sec() or self.now) > self.until:
            return
        self.commands[c.id] = c
        self.issued_at[c.id] = c.header.stamp.to_sec() or self.now
        if self.downtime is not None:
            # what the arm works for: the compartment it installs into, or the one it takes a part from
            cpt = c.compartment if c.verb == 0 else (self.compartment_of(c.object) if c.object else '')
            with self.lock:
                self.downtime.command(self.issued_at[c.id], c.id, cpt)
        arg = c.compartment if c.verb == 0 else '(%.3f, %.3f)' % (c.x, c.y)
        self.timeline.append((self.now, '%s -> TLRPS %-8s %-24s %s  [command %d]' % (
            c.source.upper() or '?', VERBS.get(c.verb, c.verb), self.name(c.object) if c.object else '(held)', arg, c.id)))
        self.last_event = '%s %s' % (VERBS.get(c.verb, c.verb), c.object)

    def on_report(self, r):
        self.answered.add(r.command_id)
        if (r.header.stamp.to_sec() or self.now) > self.until:
            return
        if self.downtime is not None:
            with self.lock:
                self.downtime.report(r.header.stamp.to_sec() or self.now, r.command_id)
        self.reports.append(r)
        name = OUTCOMES[r.outcome] if r.outcome < len(OUTCOMES) else str(r.outcome)
        self.timeline.append((r.header.stamp.to_sec() or self.now, 'TLRPS -> CSR %s [command %d]: %s' % (
            name, r.command_id, r.detail)))
        self.last_event = '%s %s' % (name, r.object)

    def on_metrics(self, m):
        if self.metrics is not None and m.repairs > self.metrics.repairs:
            self.events.append((m.header.stamp.to_sec(), 'repair', ''))
        self.metrics = m


def node_processes(ros_home):
    """{node name: pid} of this run's nodes: roslaunch gives each a __log:= under the run's ROS_HOME."""
    found = {}
    for pid in os.listdir('/proc'):
        if not pid.isdigit():
            continue
        try:
            with open('/proc/%s/cmdline' % pid, 'rb') as f:
                args = f.read().decode(errors='replace').split('\0')
        except OSError:
            continue
        if not any(a.startswith('__log:=' + ros_home) for a in args):
            continue
        name = [a[len('__name:='):] for a in args if a.startswith('__name:=')]
        if name:
            found[name[0]] = int(pid)
    return found


def rss_kb(pid):
    try:
        with open('/proc/%d/status' % pid) as f:
            for line in f:
                if line.startswith('VmRSS:'):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def cpu_seconds(pid):
    """The process's CPU time so far (user and system, all its threads), in seconds; None if gone."""
    try:
        with open('/proc/%d/stat' % pid) as f:
            fields = f.read().rsplit(')', 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / float(os.sysconf('SC_CLK_TCK'))
    except (OSError, IndexError, ValueError):
        return None


def cpu_sample(ros_home):
    """{node name: CPU seconds so far} of this run's nodes."""
    out = {}
    for name, pid in node_processes(ros_home).items():
        c = cpu_seconds(pid)
        if c is not None:
            out[name] = (pid, c)
    return out


def belief_against_truth(belief, truth):
    """CSR's belief (/csr/workcell) against the ground truth (/sim/objects): each object on the table or in
    the workcell, not in the hand, matched by type and position; what either has that the other has not."""
    if belief is None or truth is None:
        return {'agree': 0, 'csr_only': [], 'truth_only': ['no belief or no ground truth heard']}
    mine = [c for c in belief.components if c.location and c.status != 'held']
    real = [o for o in truth.objects if not o.held]
    used, agree, csr_only = set(), 0, []
    for c in mine:
        best = None
        for o in real:
            d = math.hypot(o.x - c.x, o.y - c.y)
            if o.type == c.type and o.id not in used and d < MATCH and (best is None or d < best[0]):
                best = (d, o.id)
        if best:
            used.add(best[1])
            agree += 1
        else:
            csr_only.append('%s (%s) at (%.3f, %.3f)' % (c.id, c.status, c.x, c.y))
    truth_only = ['%s at (%.3f, %.3f)' % (o.id, o.x, o.y) for o in real if o.id not in used]
    return {'agree': agree, 'csr_only': csr_only, 'truth_only': truth_only}


def is_master(uri):
    """Whether a ROS master answers at uri. rosgraph's is_master_online asks getPid, which every node's
    XML-RPC server answers too: a node of another run that took the port first looks like a master
    (session 19: roslaunch then failed on 'method "hasParam" is not supported' and the watcher's
    init_node waited on that node for good). getUri is the master's alone."""
    import xmlrpc.client
    try:
        code, _, _ = xmlrpc.client.ServerProxy(uri).getUri('/' + WATCHER)
        return code == 1
    except Exception:   # a Fault (no such method), a refused connection, a timeout
        return False


def dead_node(log_path, seen):
    """The first 'process has died' that roslaunch wrote and the lines before it, or LCM's failure to
    bind the run's port, or None."""
    try:
        with open(log_path, errors='replace') as f:
            lines = f.readlines()
    except OSError:
        return None
    for i in range(seen[0], len(lines)):
        if 'process has died' in lines[i] and 'recorder' not in lines[i]:
            return ''.join(lines[max(0, i - 12):i + 2])
        if lines[i].startswith('bind: Address already in use'):
            # LCM could not bind the run's port (its receiver then hears nothing, and the run goes on
            # with no picture: no command in 1,800 s); a run without vision is no run
            return 'LCM could not bind its port (another socket holds it): ' + ''.join(lines[max(0, i - 2):i + 1])
    seen[0] = max(0, len(lines) - 1)
    return None


def plot(path, csv_rows, events, title, compartments):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    t = [float(r['elapsed']) for r in csv_rows]
    up = [float(r.get('operating') or 0) for r in csv_rows]
    fig, ax = plt.subplots(figsize=(10, 4))
    ax.step(t, up, where='post', color='tab:blue', label='operating compartments')
    # the metrics count from the plant's first picture, at about 0 s of plant time
    end = t[-1] if t else 0.0
    fails = [e[0] for e in events if e[1] == 'failure' and e[0] <= end]
    repairs = [e[0] for e in events if e[1] == 'repair' and e[0] <= end]
    if fails:
        ax.plot(fails, [compartments + 0.3] * len(fails), 'v', color='tab:red', label='failure')
    if repairs:
        ax.plot(repairs, [compartments + 0.6] * len(repairs), '^', color='tab:green', label='repair')
    ax.set_xlabel('simulated time (s)')
    ax.set_ylabel('compartments operating')
    ax.set_ylim(0, compartments + 1)
    ax.set_title(title)
    ax.legend(loc='lower left')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def downtime_shares(watch, seconds):
    if watch.downtime is None:
        return None
    with watch.lock:
        watch.downtime.finish(min(seconds, watch.now))
        return watch.downtime.shares()


def wall_phases(launched, started, clock_end, stopping, stopped):
    """{'start', 'run', 'end', 'stop', 'all'}: wall seconds from roslaunch to the plant's clock moving,
    the clock running, from its end to stopping the nodes, stopping them; None where a phase did not
    happen."""
    def span(a, b):
        return round(b - a, 2) if a is not None and b is not None else None
    t_start = started[0] if started else None
    return {'start': span(launched, t_start), 'run': span(t_start, clock_end), 'end': span(clock_end, stopping),
            'stop': span(stopping, stopped), 'all': span(launched, stopped)}


# workcell.launch's arguments that this runner sets from its own options (or must, for the watcher)
RUNNER_ARGS = ('scenario', 'real_time_factor', 'policy', 'seed', 'vision', 'recovery', 'lockstep',
               'wait_for_more', 'lcm_url', 'record', 'bag', 'tf')


def launch_args_problem(items):
    """What is wrong with the NAME:=VALUE arguments passed on to workcell.launch, or '' (none)."""
    for item in items:
        name, sep, _value = item.partition(':=')
        if not sep or not name or not name.replace('_', '').isalnum():
            return '%r is no launch argument: give NAME:=VALUE (home_idle:=1)' % item
        if name in RUNNER_ARGS:
            return '%s is set by this runner (%s); use its own option' % (name, item)
    return ''


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('scenario')
    ap.add_argument('--policy', default='csr', choices=['csr', 'reactive', 'fifo', 'predictive', 'none'])
    ap.add_argument('--seed', type=int, default=-1, help='the random streams; -1: the scenario\'s seed')
    ap.add_argument('--seconds', type=float, default=900.0, help='simulated seconds to run')
    ap.add_argument('--speed', type=float, default=20.0, help='real-time factor asked of the plant')
    ap.add_argument('--vision', default='camera', choices=['camera', 'truth'])
    ap.add_argument('--recovery', default='return', choices=['return', 'hold'])
    ap.add_argument('--lockstep', type=float, default=0.1, metavar='SECONDS',
                    help="wall seconds, at most, the plant goes at real time once the arm comes to rest (0: off)")
    ap.add_argument('--no-tf', action='store_true',
                    help='no robot_state_publisher and static frames (nothing reads tf with --vision truth; '
                         'the camera\'s classifier does, and keeps them)')
    ap.add_argument('--out', required=True, help='folder for what the run leaves')
    ap.add_argument('--bag', action='store_true', help='record run.bag')
    ap.add_argument('--plot', action='store_true', help='draw plot.png')
    ap.add_argument('--progress', action='store_true', help='one progress line while it runs')
    ap.add_argument('--print-timeline', action='store_true', help='print the timeline at the end')
    ap.add_argument('--settle', type=float, default=30.0, metavar='SECONDS',
                    help='wall seconds, at most, to wait at the end for a quiet moment (nothing moving, no command '
                         'under way) at which to compare CSR\'s belief with the ground truth (0: compare at once)')
    ap.add_argument('--memory', type=float, default=0.0, metavar='SECONDS',
                    help='sample each node\'s resident memory every this many wall seconds (0: not)')
    ap.add_argument('launch_args', nargs='*', metavar='NAME:=VALUE',
                    help='more arguments of workcell_bringup\'s workcell.launch (home_idle:=1, check_step:=0.0004); '
                         'not those this runner sets itself')
    args = ap.parse_intermixed_args()   # NAME:=VALUE may come among the options
    scenario = os.path.abspath(args.scenario)
    if not os.path.isfile(scenario):
        print('run: no scenario file %s' % scenario, file=sys.stderr)
        return 2
    bad = launch_args_problem(args.launch_args)
    if bad:
        print('run: %s' % bad, file=sys.stderr)
        return 2
    out = os.path.abspath(args.out)
    ros_home = os.path.join(out, 'ros_home')
    os.makedirs(ros_home, exist_ok=True)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI='http://127.0.0.1:%d' % port, ROS_HOME=ros_home)
    # every process of this run inherits the tag, which the cleanup stops by (runs.sweep)
    env[TAG] = run_tag(out, os.getpid())
    os.environ.update(ROS_MASTER_URI=env['ROS_MASTER_URI'], ROS_HOME=ros_home)
    log_path = os.path.join(out, 'nodes.log')
    log = open(log_path, 'w')
    launch = ['roslaunch', '-p', str(port), 'workcell_bringup', 'workcell.launch',
              'scenario:=' + scenario, 'real_time_factor:=%g' % args.speed, 'policy:=' + args.policy,
              'seed:=%d' % args.seed, 'vision:=' + args.vision, 'recovery:=' + args.recovery,
              'lockstep:=%g' % args.lockstep,
              # the plant's clock starts once this watcher is up too (it sees the run from t = 0)
              'wait_for_more:=/%s:/csr/workcell' % WATCHER,
              # LCM multicast ignores ROS masters: a port of this run's own
              'lcm_url:=udpm://239.255.76.67:%d?ttl=0' % free_udp_port()]
    if args.bag:
        launch += ['record:=true', 'bag:=' + os.path.join(out, 'run.bag')]
    if args.no_tf:
        launch += ['tf:=false']
    launch += args.launch_args
    # roslaunch runs in a session of its own (a Ctrl-C at the terminal reaches this script, which stops
    # it): a SIGTERM (kill, timeout, a cancelled job) must stop it too, through the finally below
    stop_on_sigterm()
    proc = subprocess.Popen(launch, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
    watch = Watch()
    watch.until = args.seconds
    try:
        from workcell_description import config
        wc = config.load_scenario(scenario).workcell
        watch.downtime = Downtime(dict((c.id, c.accepts) for c in wc.compartments),
                                  [wc.areas[a] for a in ('staging', 'store') if a in wc.areas])
    except Exception as e:  # roslaunch will say what is wrong with the scenario; the run goes on without
        log.write('workcell_run: no downtime causes: %s\n' % e)
    status, died = 1, None
    wall0 = time.time()
    clock_end = stopping = stopped = None
    agreement, memory = None, {}
    cpu_start, cpu_share = {}, {}
    try:
        import rosgraph
        deadline = time.time() + 60
        while not rosgraph.is_master_online() and time.time() < deadline and proc.poll() is None:
            time.sleep(0.1)
        if not (rosgraph.is_master_online() and is_master(env['ROS_MASTER_URI']) and proc.poll() is None):
            # roslaunch refused the launch (a bad argument, a file it cannot parse) or no master came up:
            # say what roslaunch said, rather than wait for a master that will never be
            log.flush()
            with open(log_path, errors='replace') as f:
                said = [re.sub(r'\x1b\[[0-9;]*m', '', l).strip() for l in f if l.strip()]
            reason = [l for l in said if 'Exception' in l or 'ERROR' in l or 'error' in l] or said[-3:]
            died = 'roslaunch ended before its master came up: %s' % ' '.join(reason[-3:])
            with open(os.path.join(out, 'result.json'), 'w') as f:
                json.dump({'scenario': scenario, 'policy': args.policy, 'status': 3, 'error': died}, f, indent=1)
            print('run: FAILED: %s' % died, file=sys.stderr)
            return 3
        import rospy
        from rosgraph_msgs.msg import Clock
        from workcell_msgs.msg import (CycleTime, SimEvent, SimState, TaskCommand, TaskReport, WorkcellMetrics,
                                       WorldUpdate)
        rospy.init_node(WATCHER, disable_signals=True)
        rospy.Subscriber('/clock', Clock, watch.on_clock)
        rospy.Subscriber('/sim/objects', SimState, watch.on_objects)
        rospy.Subscriber('/sim/events', SimEvent, watch.on_event, queue_size=100)
        rospy.Subscriber('/tlrps/update', WorldUpdate, watch.on_update, queue_size=100)
        rospy.Subscriber('/tlrps/command', TaskCommand, watch.on_command, queue_size=100)
        rospy.Subscriber('/tlrps/report', TaskReport, watch.on_report, queue_size=100)
        rospy.Subscriber('/tlrps/cycle', CycleTime, watch.on_cycle, queue_size=100)
        rospy.Subscriber('/metrics', WorkcellMetrics, watch.on_metrics)
        from workcell_msgs.msg import WorkcellState
        belief = [None]
        rospy.Subscriber('/csr/workcell', WorkcellState, lambda m: belief.__setitem__(0, m))
        memory, last_sample = collections.defaultdict(list), 0.0
        # the plant's clock runs at --speed once every node is up; allow for starting and for a slow machine
        deadline = time.time() + args.seconds / args.speed * 3.0 + 90.0
        seen, last_print, started = [0], 0.0, None
        while watch.now < args.seconds and time.time() < deadline:
            time.sleep(0.2)
            watch.check_truth()
            if started is None and watch.now > 0.0:
                started = (time.time(), watch.now)
                cpu_start = cpu_sample(ros_home)
                own_cpu = sum(os.times()[:2])   # this watcher's own (its rospy threads)
            died = dead_node(log_path, seen)
            if died or proc.poll() is not None:
                break
            if args.memory > 0 and started and time.time() - last_sample >= args.memory:
                last_sample = time.time()
                for name, pid in node_processes(ros_home).items():
                    kb = rss_kb(pid)
                    if kb is not None:
                        memory[name].append((round(watch.now, 1), kb))
            # on a terminal one line, rewritten every second; in a log a line every 10 s
            if args.progress and started and time.time() - last_print > (1.0 if sys.stdout.isatty() else 10.0):
                last_print = time.time()
                m = watch.metrics
                rtf = (watch.now - started[1]) / max(1e-6, time.time() - started[0]) if started else 0.0
                line = 'sim %6.0f / %.0f s  availability %s  failures %s  repairs %s  x%.0f real time  last: %s' % (
                    watch.now, args.seconds, '%.3f' % m.availability if m else '-', m.failures if m else '-',
                    m.repairs if m else '-', rtf, watch.last_event[:40])
                if sys.stdout.isatty():
                    sys.stdout.write('\r' + line.ljust(118)[:118])
                else:
                    sys.stdout.write(line + '\n')
                sys.stdout.flush()
        if args.progress and sys.stdout.isatty():
            sys.stdout.write('\n')
        reached = watch.now >= args.seconds
        wall = time.time() - (started[0] if started else wall0)
        # each node's share of one core while the plant's clock ran: where the time goes
        cpu_end = cpu_sample(ros_home) if started else {}
        for name, (pid, c) in cpu_end.items():
            if name in cpu_start and cpu_start[name][0] == pid and wall > 0:
                cpu_share[name] = round((c - cpu_start[name][1]) / wall, 3)
        if started and wall > 0:
            cpu_share['watcher'] = round((sum(os.times()[:2]) - own_cpu) / wall, 3)
            cpu_share = dict(sorted(cpu_share.items(), key=lambda kv: -kv[1]))
        rtf = (watch.now - (started[1] if started else 0.0)) / max(1e-6, wall)
        clock_end = time.time()
        # the last reports (an evaluation, --settle 0, counts none after the end: a quarter of a second)
        time.sleep(1.0 if args.settle > 0 else 0.25)
        # CSR's belief against the ground truth at the end, at a quiet moment (nothing in the plant moved
        # for 10 s of its time, no command under way: what just happened may not have reached CSR yet);
        # the first agreeing one within 30 s of wall time, else the last quiet one, else the last
        agreement, quiet_one = None, None
        deadline = time.time() + args.settle
        # (with the metrics node's count of components lost track of at that same moment: the nodes run
        # on until they are stopped, and the metrics' last row may fall on a spare that arrived since, or
        # a part released, before CSR has it: a soak of session 12, 1 at 318.9 s, a spare that came at 318 s)
        agreement = belief_against_truth(belief[0], watch.truth_msg)
        agreement['quiet'] = watch.quiet(10.0)
        agreement['lost_track'] = watch.metrics.lost_track if watch.metrics is not None else None
        while time.time() < deadline and proc.poll() is None:
            a = belief_against_truth(belief[0], watch.truth_msg)
            a['quiet'] = watch.quiet(10.0)
            a['lost_track'] = watch.metrics.lost_track if watch.metrics is not None else None
            agreement = a
            if a['quiet']:
                quiet_one = a
                if not a['csr_only'] and not a['truth_only']:
                    break
            time.sleep(0.25)
        agreement = quiet_one or agreement
        if died is None:
            died = dead_node(log_path, seen)
        if died:
            status = 3
        elif proc.poll() is not None:
            died = 'roslaunch exited (status %s) before the run ended' % proc.returncode
            status = 1
        elif not reached:
            died = 'the plant clock reached only %.0f of %.0f s in the time allowed' % (watch.now, args.seconds)
            status = 1
        else:
            status = 0
    finally:
        stopping = time.time()
        try:
            os.killpg(proc.pid, signal.SIGINT)
            proc.wait(timeout=30)
        except (subprocess.TimeoutExpired, ProcessLookupError):
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            proc.wait()
        left = sweep(env[TAG])
        stopped = time.time()
        if left:
            log.write('workcell_run: %d process(es) of the run outlived roslaunch; stopped\n' % left)
        log.close()

    # the ground-truth metrics at the run's end exactly, from the time series written as it stopped
    src = os.path.join(ros_home, 'workcell_metrics.csv')
    rows = []
    if os.path.exists(src):
        shutil.copy(src, os.path.join(out, 'metrics.csv'))
        with open(src) as f:
            rows = [r for r in csv.DictReader(f) if float(r['elapsed']) <= args.seconds]
    with open(os.path.join(out, 'timeline.txt'), 'w') as f:
        for t, line in sorted(watch.timeline, key=lambda e: e[0]):
            f.write('%8.1f s  %s\n' % (t, line))
    by_outcome = collections.Counter(OUTCOMES[r.outcome] if r.outcome < len(OUTCOMES) else str(r.outcome)
                                     for r in watch.reports)
    unknown = sum(1 for r in watch.reports if r.outcome == 5 and 'unknown object' in r.detail)
    final = dict((k, float(v)) for k, v in rows[-1].items()) if rows else None
    # how long a command took, by verb (DONE only): the arm's replace cycle for the bounds
    took = collections.defaultdict(list)
    for r in watch.reports:
        c = watch.commands.get(r.command_id)
        if c is not None and r.outcome == 0 and r.command_id in watch.issued_at:
            took[VERBS.get(c.verb, str(c.verb))].append(r.header.stamp.to_sec() - watch.issued_at[r.command_id])
    # the arm's cycle time against the bound of the motions TLRPS chose (issue #12), DONE commands
    done = [c for c in watch.cycles if c.outcome == 0 and c.bound > 0.0]
    # the least lower bound (the URDF's velocity limits along the motions TLRPS chose) of a DONE
    # command of each verb that moved the arm: a floor for a deinstall and an install, for the
    # arm-queue bound. Not the least measured time: far faster than real time a node's clock is the
    # last /clock it took (36 runs of busy: one put-in measured 2.7 s, the next quickest 4.3, the
    # median 7.7)
    least = {}
    for c in done:
        cmd = watch.commands.get(c.command_id)
        if cmd is not None:
            verb = VERBS.get(cmd.verb, str(cmd.verb))
            least[verb] = round(min(least.get(verb, c.bound), c.bound), 2)
    cycle = {'commands': len(done),
             'mean_ratio': round(sum(c.seconds / c.bound for c in done) / len(done), 3) if done else None,
             'mean_seconds': round(sum(c.seconds for c in done) / len(done), 2) if done else None,
             'mean_bound': round(sum(c.bound for c in done) / len(done), 2) if done else None}
    result = {
        'scenario': scenario, 'policy': args.policy, 'seed': args.seed, 'seconds': args.seconds,
        'speed': args.speed, 'vision': args.vision, 'recovery': args.recovery, 'lockstep': args.lockstep,
        'launch_args': args.launch_args,
        'status': status, 'error': died, 'real_time_factor': round(rtf, 2) if status != 3 else None,
        # where the run's wall time went: launch to the plant's clock starting, the clock running,
        # from there to the stop (the last reports, the belief), the nodes stopping
        'wall_seconds': wall_phases(wall0, started, clock_end, stopping, stopped),
        'metrics': final, 'commands': len(watch.commands),
        'commands_by_source': dict(collections.Counter(c.source for c in watch.commands.values())),
        'reports': dict(by_outcome),
        'exceptions': dict((k, v) for k, v in by_outcome.items() if k != 'DONE'),
        'command_seconds': dict((k, round(sum(v) / len(v), 2)) for k, v in took.items() if v),
        'command_bound_least': least,
        'cycle': cycle,
        'failure_times': [t for t, kind, _ in watch.events if kind == 'failure' and t <= args.seconds],
        'spare_times': [t for t in watch.spare_times if t <= args.seconds],
        'spare_types': [ty for t, ty in zip(watch.spare_times, watch.spare_types) if t <= args.seconds],
        'spares_refused': watch.spares_refused,
        'churn': {'delete_then_add': len(watch.churn), 'false_deletes': len(watch.false_deletes) + len(watch.churn),
                  'deletes_after_an_agent_moved_it': watch.after_move, 'rejected_unknown_object': unknown,
                  'cases': [dict(zip(('deleted_at', 'added_at', 'old', 'new', 'object', 'where'), c)) for c in watch.churn]},
        'belief': agreement if args.policy != 'none' else None,
        'memory_kb': dict(memory) if args.memory > 0 else None,
        'cpu_share': dict(sorted(cpu_share.items(), key=lambda kv: -kv[1])),
        # each compartment-second down given to its cause (downtime.py), as a share of the compartments'
        # time over the run: they add up to one less the availability
        'downtime': downtime_shares(watch, args.seconds),
    }
    with open(os.path.join(out, 'result.json'), 'w') as f:
        json.dump(result, f, indent=1)
    if args.plot and rows:
        from workcell_description import config
        n = len(config.load_scenario(scenario).workcell.compartments)
        plot(os.path.join(out, 'plot.png'), rows, watch.events,
             '%s, policy %s, seed %d, %s vision' % (os.path.basename(scenario), args.policy, args.seed, args.vision), n)
    if args.print_timeline:
        for t, line in sorted(watch.timeline, key=lambda e: e[0]):
            if t <= args.seconds:
                print('  %7.1f s  %s' % (t, line))
    if died:
        print('run: FAILED: %s' % died, file=sys.stderr)
    return status


if __name__ == '__main__':
    sys.exit(main())
