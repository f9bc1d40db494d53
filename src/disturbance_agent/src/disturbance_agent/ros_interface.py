"""ROS side of external_agent and component_failures: parameters, /sim/ calls and /sim/events."""
import os
import threading

import rospy
from workcell_msgs.msg import SimEvent, SimState, TaskCommand, WorkcellMetrics, WorkcellState
from workcell_msgs.srv import MoveObject, ObjectCommand, SpawnObject

from workcell_description import config
from workcell_description.shutdown import quiet_at_shutdown
from disturbance_agent.agents import Action, ExternalAgent, WorldObject
from disturbance_agent.failures import Breakdowns, FailureSampler, FailureSchedule
from disturbance_agent.metrics import Metrics, TruthObject


def default_scenario():
    return os.path.join(config.package_config_dir(), 'scenarios', 'default.yaml')


class SimClient(object):
    """Calls the plant's /sim/ services and publishes every event on /sim/events."""

    def __init__(self):
        for name in ('sim/spawn', 'sim/move', 'sim/remove', 'sim/break'):
            rospy.wait_for_service(name)
        self.spawn = rospy.ServiceProxy('sim/spawn', SpawnObject, persistent=True)
        self.move = rospy.ServiceProxy('sim/move', MoveObject, persistent=True)
        self.remove = rospy.ServiceProxy('sim/remove', ObjectCommand, persistent=True)
        self.brk = rospy.ServiceProxy('sim/break', ObjectCommand, persistent=True)
        self.events = rospy.Publisher('sim/events', SimEvent, queue_size=100)

    @quiet_at_shutdown
    def do(self, action):
        ok, detail = False, action.refused   # a refused action is not done, only said
        if not action.refused:
            try:
                if action.kind == 'spawn':
                    res = self.spawn(type=action.type, x=action.x, y=action.y, theta=action.theta)
                    action.object = res.id
                elif action.kind == 'move':
                    res = self.move(id=action.object, x=action.x, y=action.y, theta=action.theta)
                elif action.kind == 'remove':
                    res = self.remove(id=action.object)
                else:
                    res = self.brk(id=action.object)
                ok, detail = res.ok, res.detail
            except rospy.ServiceException as e:
                ok, detail = False, 'service call failed: %s' % e
        ev = SimEvent(source=action.source, action=action.kind, object=action.object, type=action.type,
                      x=action.x, y=action.y, theta=action.theta, ok=ok, detail=detail)
        ev.header.stamp = rospy.Time.now()
        self.events.publish(ev)
        # a spare that found no room is the supply's ordinary course, not a fault
        (rospy.loginfo if ok or action.refused else rospy.logwarn)('%r: %s' % (action, detail))
        return ok


class ExternalAgentParams(object):
    """external_agent's parameters (private namespace), with their defaults."""

    def __init__(self):
        self.scenario_file = default_scenario()
        self.seed = -1                 # < 0: the scenario's own random stream
        self.period = 0.1              # s between looks at the world
        self.adversarial_delay = 2.0   # s after a command before an adversarial agent acts on its object
        self.start_delay = 0.0         # s before the first random or scripted event
        self.start_time = -1.0         # < 0: when the agent first sees the world


class ComponentFailuresParams(object):
    """component_failures' parameters (private namespace), with their defaults."""

    def __init__(self):
        self.scenario_file = default_scenario()
        self.seed = -1                 # < 0: the scenario's seed
        self.period = 0.1              # s between checks for failures that came due


class WorkcellMetricsParams(object):
    """workcell_metrics' parameters (private namespace), with their defaults."""

    def __init__(self):
        here = config.package_config_dir()
        self.component_types_file = os.path.join(here, 'component_types.yaml')
        self.workcell_file = os.path.join(here, 'workcell.yaml')
        self.scenario_file = ''        # given: its component types and workcell replace the two files
        self.csv_file = os.path.join(os.environ.get('ROS_HOME', os.path.expanduser('~/.ros')), 'workcell_metrics.csv')
        self.period = 1.0              # s between /metrics messages


def load_params(params):
    """Fill every field of a parameter object from the private parameter of the same name."""
    for name, default in vars(params).items():
        setattr(params, name, rospy.get_param('~' + name, default))
    return params


def world_from(msg):
    return [WorldObject(o.id, o.type, o.x, o.y, o.compartment, o.failed, o.held) for o in msg.objects]


def external_agent_main():
    """external_agent: the scenario's scripted, random and adversarial events, and the spare supply."""
    rospy.init_node('external_agent')
    p = load_params(ExternalAgentParams())
    try:
        scenario = config.load_scenario(p.scenario_file)
    except config.ConfigError as e:
        rospy.logfatal('external_agent: %s', e)
        raise SystemExit(1)
    agent = ExternalAgent(scenario, seed=None if p.seed < 0 else p.seed, adversarial_delay=p.adversarial_delay,
                          start_delay=p.start_delay, start_time=None if p.start_time < 0 else p.start_time)
    sim = SimClient()
    lock = threading.Lock()
    state = {'world': None}
    rospy.Subscriber('sim/objects', SimState, lambda m: state.__setitem__('world', world_from(m)))

    def on_command(cmd):
        with lock:
            agent.on_command(cmd.object, rospy.Time.now().to_sec())
    rospy.Subscriber('tlrps/command', TaskCommand, on_command)
    rospy.loginfo('external_agent: scenario %s, %d scripted events, adversarial %s', scenario.name,
                  len(scenario.events), scenario.adversarial)
    rate = rospy.Rate(1.0 / p.period)
    while not rospy.is_shutdown():
        if state['world'] is not None:
            with lock:
                actions = agent.due(rospy.Time.now().to_sec(), state['world'])
            for a in actions:
                sim.do(a)
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


def component_failures_main():
    """component_failures: each installed component fails at a time drawn from its type's distribution."""
    rospy.init_node('component_failures')
    p = load_params(ComponentFailuresParams())
    try:
        scenario = config.load_scenario(p.scenario_file)
    except config.ConfigError as e:
        rospy.logfatal('component_failures: %s', e)
        raise SystemExit(1)
    seed = scenario.seed if p.seed < 0 else p.seed
    schedule = FailureSchedule(FailureSampler(scenario.component_types, seed))
    breakdowns = Breakdowns(schedule, scenario.component_types)
    sim = SimClient()

    latest = {'objects': None}
    lock = threading.Lock()

    @quiet_at_shutdown
    def check(_event=None):
        with lock:
            if latest['objects'] is None:
                return
            now = rospy.Time.now().to_sec()
            announced, to_break = breakdowns.step(latest['objects'], now)
            for oid, fails_at, show in announced:
                # the component stops working now; its flag drops only at the self-test: the metrics
                # count the compartment down from here (action "fail", stamped with the failure time)
                ev = SimEvent(source='failure', action='fail', object=oid, ok=True,
                              detail='hidden until the self-test at %.1f s' % show)
                ev.header.stamp = rospy.Time.from_sec(fails_at)
                sim.events.publish(ev)
                rospy.loginfo('component_failures: %s failed at %.1f s, hidden until the self-test at %.1f s',
                              oid, fails_at, show)
            for oid in to_break:
                if not sim.do(Action(now, 'failure', 'break', oid)):
                    breakdowns.failed_to_break(oid)

    def on_objects(msg):
        latest['objects'] = [(o.id, o.type, o.compartment, o.failed, o.installed_at) for o in msg.objects]
        check()
    rospy.Subscriber('sim/objects', SimState, on_objects, queue_size=1)
    # failure times come due between ground-truth messages too
    rospy.Timer(rospy.Duration(p.period), check)
    rospy.loginfo('component_failures: seed %d', seed)
    rospy.spin()


def workcell_metrics_main():
    """workcell_metrics: the mission's numbers from the ground truth, on /metrics and as CSV at shutdown."""
    rospy.init_node('workcell_metrics')
    p = load_params(WorkcellMetricsParams())
    csv_file = p.csv_file
    try:
        if p.scenario_file:
            sc = config.load_scenario(p.scenario_file)
            p.component_types_file, p.workcell_file = sc.component_types_file, sc.workcell_file
        workcell = config.load_workcell(p.workcell_file, config.load_component_types(p.component_types_file))
    except config.ConfigError as e:
        rospy.logfatal('workcell_metrics: %s', e)
        raise SystemExit(1)
    metrics = Metrics([c.id for c in workcell.compartments], csv_path=csv_file, scrap=workcell.areas['scrap'])
    lock = threading.Lock()
    belief = {'components': None}

    def on_belief(msg):
        # every component CSR believes is somewhere (location '': it left the domain)
        belief['components'] = [(c.type, c.x, c.y) for c in msg.components if c.location]

    def on_objects(msg):
        objs = [TruthObject(o.id, o.type, o.compartment, o.failed, o.x, o.y, o.held) for o in msg.objects]
        with lock:
            metrics.observe(msg.header.stamp.to_sec(), objs, belief['components'])

    pub = rospy.Publisher('metrics', WorkcellMetrics, queue_size=10, latch=True)

    def publish(_event=None):
        if rospy.is_shutdown():
            return
        with lock:
            s = metrics.summary()
        msg = WorkcellMetrics(**s)
        msg.header.stamp = rospy.Time.now()
        try:
            pub.publish(msg)
        except rospy.ROSException:
            # the timer fired as the node stopped: the topic is closed, nothing is lost (the soak's
            # one exception in two simulated hours). rospy closes its topics in its client shutdown
            # hooks, before is_shutdown() turns true: is_shutdown_requested() covers that moment too
            # (session 22: the soak test failed once so in scripts/test)
            if not (rospy.is_shutdown() or rospy.core.is_shutdown_requested()):
                raise

    def write():
        with lock:
            metrics.write_csv(csv_file)
            s = metrics.summary()
        rospy.loginfo('workcell_metrics: %s written; availability %.3f over %.0f s, %d failures, %d repairs, '
                      '%d routine replacements', csv_file, s['availability'], s['elapsed'], s['failures'],
                      s['repairs'], s['routine_replacements'])
    def on_event(ev):
        if ev.source == 'failure' and ev.action == 'fail' and ev.ok:
            with lock:
                metrics.hidden_failure(ev.header.stamp.to_sec(), ev.object)
    rospy.Subscriber('sim/objects', SimState, on_objects, queue_size=10)
    rospy.Subscriber('sim/events', SimEvent, on_event, queue_size=100)
    rospy.Subscriber('csr/workcell', WorkcellState, on_belief, queue_size=1)
    rospy.Timer(rospy.Duration(p.period), publish)
    rospy.on_shutdown(write)
    rospy.spin()
