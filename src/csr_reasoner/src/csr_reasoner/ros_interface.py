"""ROS side of csr_node: parameters, message conversion, the callbacks and the cycle timer.

The reasoner itself (csr_reasoner.reasoner) imports no rospy; this module only converts and calls.
"""
import gc
import os
import queue
import sys
import threading
import time
import warnings

import rospy
from std_msgs.msg import String
from workcell_msgs.msg import (Agenda, AgendaTask, CompartmentState, ComponentState, TaskCommand, TaskReport,
                               WorkcellState, WorldUpdate)

from workcell_description import config
from workcell_description.shutdown import quiet_at_shutdown
from csr_reasoner import messages as m
from csr_reasoner.reasoner import Params as CoreParams
from csr_reasoner.reasoner import Reasoner


class NodeParams(object):
    """Every parameter of csr_node, from the private namespace, with its default."""

    def __init__(self):
        here = config.package_config_dir()
        self.component_types = os.path.join(here, 'component_types.yaml')
        self.workcell = os.path.join(here, 'workcell.yaml')
        self.scenario_file = ''   # given: its component types and workcell replace the two files
        self.policy = 'csr'
        self.command_timeout = 60.0
        self.cycle_period = 0.5
        self.grasp_retry_timeout = 20.0
        self.collision_streak = 3      # COLLISIONs in a row CSR cannot clear before it waits between commands
        self.tlrps_node = 'tlrps'     # the node that must hear a command before it is sent
        self.tlrps_publisher = ''     # the only node whose updates and reports are taken ('': tlrps_node; '*': any)

    NAMES = ('component_types', 'workcell', 'scenario_file', 'policy', 'command_timeout', 'cycle_period',
             'grasp_retry_timeout', 'collision_streak', 'tlrps_node', 'tlrps_publisher')

    @classmethod
    def from_ros(cls):
        p = cls()
        for name in cls.NAMES:
            setattr(p, name, rospy.get_param('~' + name, getattr(p, name)))
        for name in unknown_params(rospy.get_param_names(), rospy.get_name(), cls.NAMES):
            rospy.logwarn('csr_node: ~%s is not a parameter of csr_node and is ignored (its parameters: %s)',
                          name, ', '.join(cls.NAMES))
        return p

    def use_scenario(self):
        """Every node of a run reads the scenario's files: they replace component_types and workcell."""
        if self.scenario_file:
            sc = config.load_scenario(self.scenario_file)
            self.component_types, self.workcell = sc.component_types_file, sc.workcell_file


def unknown_params(names, node, known):
    """The private parameters among names (the master's, fully resolved) that node does not read:
    each first name under node's namespace (a typo in a YAML file would otherwise pass unseen)."""
    prefix = node.rstrip('/') + '/'
    out = set()
    for name in names:
        if name.startswith(prefix):
            first = name[len(prefix):].split('/', 1)[0]
            if first and first not in known:
                out.add(first)
    return sorted(out)


def change_from_msg(c):
    return m.Change(c.kind, c.object, c.type, c.x, c.y, c.theta)


def command_to_msg(cmd, stamp):
    msg = TaskCommand()
    msg.header.stamp = stamp
    msg.id = cmd.id
    msg.source = 'csr'
    msg.verb = cmd.verb
    msg.object = cmd.object
    msg.compartment = cmd.compartment
    msg.x = cmd.x
    msg.y = cmd.y
    return msg


def agenda_to_msg(reasoner, stamp):
    msg = Agenda()
    msg.header.stamp = stamp
    for t in reasoner.agenda_tasks():
        msg.tasks.append(AgendaTask(id=t.id, kind=t.kind, status=t.status, priority=t.priority,
                                    resource_measure=t.resource_measure, timestamp=rospy.Time.from_sec(t.timestamp),
                                    supertask=t.supertask or 0, compartment=t.compartment, component=t.component,
                                    new_component=t.new_component, x=t.x, y=t.y))
    return msg


def workcell_to_msg(reasoner, stamp, gone=None):
    """CSR's belief as a message. `gone` (component id -> (what the entry says, the entry)), kept by
    the caller, holds the entries of components no longer in the domain: those seldom change, and
    over hours of replacements they are most of the message."""
    msg = WorkcellState()
    msg.header.stamp = stamp
    for c in reasoner.compartments.values():
        comp = reasoner.components.get(c.component)
        msg.compartments.append(CompartmentState(
            id=c.id, x=c.x, y=c.y, accepts=list(c.accepts), component=c.component,
            component_status=comp.status if comp else '', reserved_component=c.reserved,
            empty_since=rospy.Time.from_sec(c.empty_since) if c.empty_since is not None else rospy.Time(0)))
    for k in reasoner.components.values():
        says = (k.type, k.status, k.x, k.y, k.theta, k.task) if gone is not None and not k.present else None
        kept = gone.get(k.id) if says else None
        if kept is not None and kept[0] == says:
            msg.components.append(kept[1])
            continue
        # location '': no longer in the domain (TLRPS deleted it); a worn component put in the scrap area
        # is 'removed' from service too, but still lies there (location table)
        entry = ComponentState(id=k.id, type=k.type, status=k.status, x=k.x, y=k.y, theta=k.theta,
                               location=k.location if k.present else '', task=k.task)
        if says:
            gone[k.id] = (says, entry)
        elif gone is not None:
            gone.pop(k.id, None)
        msg.components.append(entry)
    return msg


class CsrNode(object):
    """Subscribes /tlrps/update and /tlrps/report, publishes /tlrps/command, /csr/agenda and /csr/workcell."""

    def __init__(self, params):
        types = config.load_component_types(params.component_types)          # step (0)
        workcell = config.load_workcell(params.workcell, types)
        core = CoreParams(policy=params.policy, command_timeout=params.command_timeout,
                          grasp_retry_timeout=params.grasp_retry_timeout,
                          collision_streak=params.collision_streak)
        # A rospy log call costs about 1 ms and the whole-state messages grow with the workcell: both
        # are handed, in order, to one writer thread, so that neither delays a command nor holds the
        # lock that the next update or report waits for.
        self.pending_logs = []
        self.output = queue.Queue()
        self.reasoner = Reasoner(types, workcell, core,
                                 loginfo=lambda line: self.pending_logs.append((rospy.loginfo, line)),
                                 logwarn=lambda line: self.pending_logs.append((rospy.logwarn, line)),
                                 logerr=lambda line: self.pending_logs.append((rospy.logerr, line)))
        self.lock = threading.Lock()
        self.last_input = 0.0        # time.monotonic() of the last update or report taken
        self.published = -1          # the reasoner's revision last published
        self.gone = {}               # workcell_to_msg's entries of components no longer in the domain
        self.unsent = None           # a command decided before TLRPS was connected
        self.tlrps_node = rospy.resolve_name(params.tlrps_node)
        self.tlrps_publisher = (params.tlrps_publisher if params.tlrps_publisher == '*' else
                                rospy.resolve_name(params.tlrps_publisher or params.tlrps_node))
        self.refused = {}            # sender -> messages refused from it
        with warnings.catch_warnings():
            # synchronous on purpose (queue_size=None): one small command per task goes out on the
            # wire before the node does anything else, instead of waiting for a writer thread's turn
            warnings.simplefilter('ignore', SyntaxWarning)
            self.cmd_pub = rospy.Publisher('tlrps/command', TaskCommand, queue_size=None)
        self.agenda_pub = rospy.Publisher('csr/agenda', Agenda, queue_size=1, latch=True)
        self.workcell_pub = rospy.Publisher('csr/workcell', WorkcellState, queue_size=1, latch=True)
        # tcp_nodelay: an update or report is small and should not wait for Nagle's algorithm
        rospy.Subscriber('tlrps/update', WorldUpdate, self.on_update, queue_size=100, tcp_nodelay=True)
        rospy.Subscriber('tlrps/report', TaskReport, self.on_report, queue_size=100, tcp_nodelay=True)
        # who commands TLRPS (latched): while a user does, CSR keeps its agenda and issues nothing
        rospy.Subscriber('tlrps/control', String, self.on_control, queue_size=10)
        self.timer = rospy.Timer(rospy.Duration(params.cycle_period), self.on_timer)
        self.writer = threading.Thread(target=self.write_output, name='csr_output', daemon=True)
        self.writer.start()
        rospy.loginfo('csr_node: policy %s, %d compartments, %d component types', params.policy,
                      len(workcell.compartments), len(types))

    def from_tlrps(self, msg, topic):
        """Whether TLRPS sent msg (its connection header names the sender): anyone else's is refused,
        with a warning, so that an outsider's Delete cannot empty a compartment in CSR's belief."""
        sender = getattr(msg, '_connection_header', {}).get('callerid', '')
        if self.tlrps_publisher == '*' or sender == self.tlrps_publisher:
            return True
        n = self.refused[sender] = self.refused.get(sender, 0) + 1
        if n == 1 or n % 100 == 0:
            rospy.logwarn('csr_node: %s from %s refused (%d so far): only %s sends it (~tlrps_publisher)',
                          topic, sender or 'an unnamed sender', n, self.tlrps_publisher)
        return False

    def on_update(self, msg):
        self.last_input = time.monotonic()
        if not self.from_tlrps(msg, '/tlrps/update'):
            return
        update = m.Update(msg.header.stamp.to_sec(), [change_from_msg(c) for c in msg.changes], full=msg.full,
                          seq=msg.header.seq)
        with self.lock:
            self.reasoner.process_update(update)
            self.cycle()

    def on_report(self, msg):
        self.last_input = time.monotonic()
        if not self.from_tlrps(msg, '/tlrps/report'):
            return
        if msg.source not in ('csr', ''):
            return  # the report of a user's command (it may reuse the id of CSR's); '': a sender that does
            # not name the source (a stand-in, an older TLRPS) is matched by id and object alone
        # the report's own stamp (when the command ended, by TLRPS's clock), not the time it is heard:
        # a bag replay delivers the clock tick and the report recorded with it in either order, and
        # CSR's decision must not depend on which came first
        stamp = msg.header.stamp.to_sec() if not msg.header.stamp.is_zero() else rospy.Time.now().to_sec()
        report = m.Report(msg.command_id, msg.outcome, msg.object, msg.object_in_path, msg.x, msg.y, msg.detail,
                          stamp=stamp, rejection=msg.rejection, held=msg.held)
        with self.lock:
            self.reasoner.process_report(report)
            self.cycle()

    def on_control(self, msg):
        with self.lock:
            self.reasoner.set_control(msg.data)
            self.cycle()

    @quiet_at_shutdown
    def on_timer(self, _event):
        with self.lock:
            self.cycle()

    def cycle(self):
        """Steps (3) and (4) under the lock: decide, publish the command; queue the logs and the state."""
        now = rospy.Time.now()
        cmd = self.reasoner.cycle(now.to_sec())
        if cmd is not None:
            self.unsent = cmd
        if self.unsent is not None and self.tlrps_connected():
            # a message published before TLRPS's subscription connects is lost (a restarted csr_node
            # hears TLRPS's full update before TLRPS hears it): the command waits for the connection
            self.cmd_pub.publish(command_to_msg(self.unsent, now))
            self.unsent = None
        # the whole-state messages are built by the writer thread, in a pause (building the workcell
        # message takes milliseconds once many components have come and gone): here only a wake-up
        changed = self.reasoner.revision != self.published
        if self.pending_logs or changed:
            self.output.put(self.pending_logs)
            self.pending_logs = []

    def tlrps_connected(self):
        """TLRPS itself subscribes to our /tlrps/command (others, a recorder or an agent, may too)."""
        conns = getattr(self.cmd_pub.impl, 'connections', None) or []
        return any(getattr(c, 'endpoint_id', '') == self.tlrps_node for c in conns)

    # The writer's work (a log line costs about 1 ms; the state messages grow with the components that
    # have come and gone, 2 to 4 ms with a hundred) waits for a pause in what TLRPS sends: an update or
    # report often comes right after a command (a DONE, the next Fail), and the command it leads to
    # should neither share the machine with the last one's logging nor wait for the lock while the
    # state is copied. It waits no more than OUTPUT_DEFER_MAX, so that a steady stream delays the logs
    # and the state by that at most.
    OUTPUT_QUIET = 0.005
    OUTPUT_DEFER_MAX = 0.05

    @quiet_at_shutdown
    def write_output(self):
        """The writer thread: log lines in the order the cycles made them, then the whole state as it
        is after them (latched: a subscriber wants the latest, and several cycles in one pause are one
        message)."""
        while not rospy.is_shutdown():
            try:
                logs = self.output.get(timeout=0.5)
            except queue.Empty:
                continue
            got = time.monotonic()
            while True:
                now = time.monotonic()
                wait = min(self.OUTPUT_QUIET - (now - self.last_input), self.OUTPUT_DEFER_MAX - (now - got))
                if wait <= 0.0:
                    break
                time.sleep(wait)
            while True:   # what the cycles queued meanwhile goes in the same pause
                try:
                    logs = logs + self.output.get_nowait()
                except queue.Empty:
                    break
            for log, line in logs:
                log(line)
            self.publish_state()

    def publish_state(self):
        """The agenda and the workcell as they are now, if they changed since last published."""
        with self.lock:
            if self.reasoner.revision == self.published:
                return
            self.published = self.reasoner.revision
            now = rospy.Time.now()
            agenda, workcell = agenda_to_msg(self.reasoner, now), workcell_to_msg(self.reasoner, now, self.gone)
        self.agenda_pub.publish(agenda)
        self.workcell_pub.publish(workcell)


# The interpreter hands its lock from a busy thread to a waiting one every 5 ms by default: an update
# or report that arrives while the writer thread serialises a state message or a log line could wait
# that long before its callback runs. Every 0.5 ms instead; the threads here mostly sleep on sockets,
# so hand-overs are few either way.
SWITCH_INTERVAL = 0.0005


def main():
    sys.setswitchinterval(SWITCH_INTERVAL)
    rospy.init_node('csr')
    params = NodeParams.from_ros()
    try:
        params.use_scenario()
        CsrNode(params)
    except (config.ConfigError, ValueError) as e:
        rospy.logfatal('csr_node: %s', e)
        raise SystemExit(1)
    # What exists now (rospy, the message classes, the loaded workcell: most of the process's objects)
    # lives as long as the node: out of the collector's sight, a full collection walks only what came
    # later instead of pausing an update's callback for milliseconds.
    gc.collect()
    gc.freeze()
    rospy.spin()
