"""CSR's policies: how the agenda is ordered and how spares are spent, chosen once by name.

  csr       the paper's agenda manager: priorities (now > asap > normal), then resources, then time;
            a more important task usurps a less important one's spare; an installed component
            gets a routine-replace.
  reactive  as csr, but no routine-replace: a component is replaced only when it fails.
  fifo      no priorities and no usurping: tasks in the order they arose (a naive robot).
  predictive  beyond the paper, as csr but it projects forward (section 4): a routine-replace only for
            a type that wears out, at the age-replacement interval that pays, and only when the spares
            in stock and expected to arrive still cover the failures expected soon; a compartment
            that accepts several types takes the type with the most to spare; with nothing else to
            do, a spare goes from a full staging area to the store, so that deliveries find room, or,
            the store full too and a compartment waiting for a missing type, a surplus one is scrapped.

A new policy is a subclass here and an entry in POLICIES. No ROS here.
"""
import math

from csr_reasoner import agenda as ag


class Policy(object):
    """The choices a policy makes; the paper's own (csr) by default."""

    name = 'csr'
    priorities = True        # tasks keep their priorities (False: every task is normal)
    usurps = True            # a task without a spare may usurp a less important task's
    routine_replace = True   # an installed component is replaced before it wears out
    stows = False            # with nothing else to do, spares go from a full staging area to the store

    def agenda_key(self, task):
        """The agenda's order (paper 3.2.2): status, priority, resources (more constrained first), time."""
        return (ag.STATUS_RANK[task.status], ag.PRIORITY_RANK[task.priority], -task.resource_measure,
                task.timestamp, task.id)

    def routine_due(self, now, comp_type):
        """When a component of comp_type installed now is due for its routine-replace, or None: never."""
        return now + comp_type.replace_after if self.routine_replace else None

    def spend_spare(self, reasoner, task):
        """Whether the routine deinstall `task` may go now and spend its reserved spare."""
        return True

    def choose_spare(self, reasoner, cpt, candidates):
        """Which spare a compartment that accepts several types gets: `candidates` holds the oldest
        free spare of each type it accepts, oldest first. The paper leaves the choice open; the
        oldest."""
        return candidates[0]

    def surplus_spare(self, reasoner, candidates, waiting):
        """A spare among `candidates` (free, in a full staging area) to discard so that a delivery finds
        room for the compartments `waiting` (down, no spare of a type they take is free), or None: keep
        every spare."""
        return None

    def priority(self, priority):
        """The priority a new task gets when it asks for `priority`."""
        return priority if self.priorities else ag.NORMAL

    def __repr__(self):
        return self.name


class Csr(Policy):
    """The paper's CSR."""


class Reactive(Policy):
    """Repair only: no routine-replace."""

    name = 'reactive'
    routine_replace = False


class Fifo(Policy):
    """First come, first served: no priorities, no usurping."""

    name = 'fifo'
    priorities = False
    usurps = False

    def agenda_key(self, task):
        return (ag.STATUS_RANK[task.status], task.timestamp, task.id)




class Predictive(Policy):
    """Beyond the paper: projects the component space forward (paper, section 4). A routine
    replacement is scheduled only for a type whose hazard grows with age (Weibull shape above 1; an
    exponential component is as good as new at any age, so replacing it only spends a spare), at the
    age-replacement interval that maximises a compartment's expected operating fraction by
    renewal-reward (Barlow and Proschan), an unplanned repair costing `failure_delay` s more than a
    planned one, and half the type's self-test period more when its failures are hidden. When it
    comes due it spends a spare only if, after it, the spares of that type in stock and those
    expected to arrive in the next `lookahead` s (at the rate seen so far, over no less than
    `rate_window` s) still cover the failures the installed components of that type are expected to
    have in that time (from each one's age) and the compartments already waiting: a scarce spare
    goes to a repair, not to a working component."""

    name = 'predictive'
    stows = True           # the spare supply's next delivery needs a free place (Reasoner._stow)
    failure_delay = 60.0   # s more a failure costs than a planned replacement: detection, a busy arm, a spare
                           # to wait for (demo runs: mean time to repair 25 to 140 s against a 30 s cycle)
    replace_cycle = 30.0   # s the arm takes to deinstall and install
    lookahead = 300.0      # s ahead that expected failures claim spares
    rate_window = 600.0    # s: the spare arrival rate is what arrived over at least this long

    def __init__(self):
        self._interval = {}

    def interval(self, t):
        """The age-replacement interval of type t (s), or None: never before failure."""
        if t.name not in self._interval:
            # a type that fails hidden shows it only at the next self-test: half its period more
            hidden = 0.5 * getattr(t, 'self_test', 0.0)
            self._interval[t.name] = age_replacement_interval(t, self.replace_cycle,
                                                              self.replace_cycle + self.failure_delay + hidden)
        return self._interval[t.name]

    def routine_due(self, now, comp_type):
        t0 = self.interval(comp_type)
        return None if t0 is None else now + t0

    def choose_spare(self, reasoner, cpt, candidates):
        """A compartment that accepts several types takes the one with the most to spare: the spares
        of the type in stock and expected to arrive within the lookahead, less what the other
        compartments that accept it are expected to claim in that time (one that is down and has no
        spare claims one; a working one, its component's chance of failing; a compartment that
        accepts k types claims a k-th of that from each). Spending the plentiful type keeps the scarce
        one for the compartments that take nothing else, and the staging area from filling with the
        plentiful one while the spares of a scarce type find no room (busy: 22 to 35 of 94 spares a
        run). Ties go to the oldest."""
        best = candidates[0]
        best_surplus = self._surplus(reasoner, cpt, best.type)
        for spare in candidates[1:]:
            s = self._surplus(reasoner, cpt, spare.type)
            if s > best_surplus + 1e-9:
                best, best_surplus = spare, s
        return best

    def _surplus(self, reasoner, cpt, type_name):
        """The free spares of the type and those expected within the lookahead, less what the
        compartments that accept it (but cpt) are expected to claim in that time."""
        stock = len(reasoner.spares.get(type_name, ()))
        claims = 0.0
        for other in reasoner.compartments.values():
            if (cpt is not None and other.id == cpt.id) or type_name not in other.accepts:
                continue
            inside = reasoner.components.get(other.component) if other.component else None
            if inside is None or inside.failed:
                claim = 0.0 if other.reserved else 1.0
            elif inside.install_time is not None:
                claim = failure_probability(reasoner.types[inside.type], reasoner.now - inside.install_time,
                                            self.lookahead)
            else:
                claim = 0.0
            claims += claim / len(other.accepts)
        return stock + self.arrivals_expected(reasoner, type_name) - claims

    def surplus_spare(self, reasoner, candidates, waiting):
        """The newest spare of the type with the most to spare (choose_spare's measure), if that type
        keeps at least one more free spare and still has one to spare after it: a spare of a type
        that is arriving anyway is worth less than the room for a type that is missing."""
        best, best_surplus = None, None
        for spare in sorted(candidates, key=lambda c: -c.seq):
            if len(reasoner.spares.get(spare.type, ())) < 2:
                continue
            s = self._surplus(reasoner, None, spare.type)
            if s >= 2.0 and (best is None or s > best_surplus + 1e-9):
                best, best_surplus = spare, s
        return best

    def spend_spare(self, reasoner, task):
        comp = reasoner.components.get(task.component)
        if comp is None:
            return True
        t = reasoner.types[comp.type]

        def down(cpt):
            inside = reasoner.components.get(cpt.component) if cpt.component else None
            return inside is None or inside.failed
        cpts = reasoner.compartments
        # spares of the type in stock, but for those a repair or an empty compartment has reserved
        stock = sum(1 for c in reasoner.components.values()
                    if c.type == comp.type and c.usable and not (c.reserved_for and c.reserved_for != task.compartment
                                                                 and c.reserved_for in cpts
                                                                 and down(cpts[c.reserved_for])))
        waiting, expected = 0, 0.0
        for cpt in cpts.values():
            if comp.type not in cpt.accepts or cpt.id == task.compartment:
                continue
            if down(cpt):
                waiting += 0 if cpt.reserved else 1   # failed or empty, no spare yet: it will claim one
                continue
            inside = reasoner.components[cpt.component]
            if inside.type == comp.type and inside.install_time is not None:
                expected += failure_probability(t, reasoner.now - inside.install_time, self.lookahead)
        return stock - 1 + self.arrivals_expected(reasoner, comp.type) >= waiting + expected

    def arrivals_expected(self, reasoner, type_name):
        """Spares of the type expected to arrive within the lookahead, at the rate seen so far."""
        if reasoner.watch_since is None:
            return 0.0
        seen = max(reasoner.now - reasoner.watch_since, self.rate_window)
        return reasoner.arrivals.get(type_name, 0) * self.lookahead / seen


def failure_probability(t, age, horizon):
    """P(a component of type t, working at `age`, fails within `horizon` s)."""
    def survival(x):
        if t.distribution == 'weibull':
            scale = t.mttf / math.gamma(1.0 + 1.0 / t.weibull_shape)
            return math.exp(-(max(x, 0.0) / scale) ** t.weibull_shape)
        return math.exp(-max(x, 0.0) / t.mttf)
    r = survival(age)
    return 1.0 - survival(age + horizon) / r if r > 0.0 else 1.0


def age_replacement_interval(t, tau_planned, tau_failed, steps=2000):
    """The age t0 maximising m(t0) / (m(t0) + tau_planned R(t0) + tau_failed F(t0)) (renewal-reward:
    m(t0) = int_0^t0 R), or None when replacing before failure never pays (a hazard that does not grow)."""
    if t.distribution != 'weibull' or t.weibull_shape <= 1.0:
        return None
    scale = t.mttf / math.gamma(1.0 + 1.0 / t.weibull_shape)
    k = t.weibull_shape
    dt = 4.0 * t.mttf / steps
    m, best, best_t = 0.0, None, None
    r_prev = 1.0
    for i in range(1, steps + 1):
        x = i * dt
        r = math.exp(-(x / scale) ** k)
        m += 0.5 * (r + r_prev) * dt
        r_prev = r
        a = m / (m + tau_planned * r + tau_failed * (1.0 - r))
        if best is None or a > best:
            best, best_t = a, x
    # at the far end the interval means "at failure": no gain over never replacing
    never = t.mttf / (t.mttf + tau_failed)
    return best_t if best > never + 1e-9 and best_t < 4.0 * t.mttf - dt else None


POLICIES = dict((p.name, p) for p in (Csr, Reactive, Fifo, Predictive))


def policy(name):
    """The policy called `name`; ValueError naming the known ones for any other."""
    try:
        return POLICIES[name]()
    except (KeyError, TypeError):
        raise ValueError("unknown policy '%s' (expected %s)" % (name, ', '.join(sorted(POLICIES))))
