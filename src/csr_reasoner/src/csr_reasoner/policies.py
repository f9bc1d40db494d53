"""CSR's policies: how the agenda is ordered and how spares are spent, chosen once by name.

  csr       the paper's agenda manager: priorities (now > asap > normal), then resources, then time;
            a more important task usurps a less important one's spare; an installed component
            gets a routine-replace.
  reactive  as csr, but no routine-replace: a component is replaced only when it fails.
  fifo      no priorities and no usurping: tasks in the order they arose (a naive robot).

A new policy is a subclass here and an entry in POLICIES. No ROS here.
"""
from csr_reasoner import agenda as ag


class Policy(object):
    """The choices a policy makes; the paper's own (csr) by default."""

    name = 'csr'
    priorities = True        # tasks keep their priorities (False: every task is normal)
    usurps = True            # a task without a spare may usurp a less important task's
    routine_replace = True   # an installed component is replaced before it wears out

    def agenda_key(self, task):
        """The agenda's order (paper 3.2.2): status, priority, resources (more constrained first), time."""
        return (ag.STATUS_RANK[task.status], ag.PRIORITY_RANK[task.priority], -task.resource_measure,
                task.timestamp, task.id)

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


POLICIES = dict((p.name, p) for p in (Csr, Reactive, Fifo))


def policy(name):
    """The policy called `name`; ValueError naming the known ones for any other."""
    try:
        return POLICIES[name]()
    except (KeyError, TypeError):
        raise ValueError("unknown policy '%s' (expected %s)" % (name, ', '.join(sorted(POLICIES))))
