"""Tasks and the agenda manager (paper, section 3.2.2). No ROS here.

The agenda is kept in decreasing order of importance by merging new tasks and re-merging tasks whose
parameters change, never by re-sorting it whole. The paper's pairwise tests become one sort key:

  1. status     executable > pending        (active tasks, in progress, stand first)
  2. priority   now > asap > normal
  3. resources  prefer more constrained     (larger resource_measure first)
  4. time       prefer older tasks
  5. arbitrary  the task id, a fixed tie-break, so that equal inputs give equal orders

The order itself is the policy's (policies.py): under `fifo` only status, time and id count.
"""
import bisect
import heapq
import itertools

PENDING, EXECUTABLE, ACTIVE, DONE = 'pending', 'executable', 'active', 'done'
NOW, ASAP, NORMAL = 'now', 'asap', 'normal'
STATUS_RANK = {ACTIVE: 0, EXECUTABLE: 1, PENDING: 2, DONE: 3}
PRIORITY_RANK = {NOW: 0, ASAP: 1, NORMAL: 2}

ROUTINE_REPLACE = 'routine-replace'
IMMEDIATE_REPAIR = 'immediate-repair'
AWAIT_COMPONENT = 'await-component'
INSTALL_COMPONENT = 'install-component'
DEINSTALL_COMPONENT = 'deinstall-component'
MOVE_COMPONENT = 'move-component'
ABSTRACT = (ROUTINE_REPLACE, IMMEDIATE_REPAIR, AWAIT_COMPONENT)
PRIMITIVE = (INSTALL_COMPONENT, DEINSTALL_COMPONENT, MOVE_COMPONENT)
NEEDS_RESOURCE = (ROUTINE_REPLACE, IMMEDIATE_REPAIR, AWAIT_COMPONENT)


class Task(object):
    """A task with the paper's properties. Abstract kinds have a test; every kind has an act (both in
    agenda_manager.AgendaManager; a primitive's act is the command reasoner.Reasoner issues)."""

    def __init__(self, tid, kind, priority, timestamp, compartment='', component='', x=0.0, y=0.0,
                 supertask=None, resource_measure=0.0, due=None):
        self.id = tid
        self.kind = kind
        self.status = PENDING
        self.priority = priority
        self.resource_measure = resource_measure
        self.timestamp = timestamp
        self.supertask = supertask
        self.subtasks = []
        self.compartment = compartment
        self.component = component
        self.new_component = ''     # the resource allocated to the task (a spare)
        self.x = x
        self.y = y
        self.due = due              # routine-replace: replace-time
        self.command_id = 0         # primitive: the TaskCommand id while active
        self.blocked_until = None   # primitive: not issued before this time (retries)
        self.waiting_for_update = False  # FAILED_GRASP: wait until an update mentions the object
        self.retries = 0
        self.after = None           # move-component: the task the moved component goes back to
        self._key = None

    @property
    def abstract(self):
        return self.kind in ABSTRACT

    @property
    def needs_resource(self):
        return self.kind in NEEDS_RESOURCE

    def __repr__(self):
        return '%s#%d(%s%s%s)' % (self.kind, self.id, self.component or self.new_component,
                                  ' ' + self.compartment if self.compartment else '',
                                  ' <- ' + self.new_component if self.new_component and self.component else '')


class Agenda(object):
    """The agenda manager's ordered collection of tasks, with a timer heap for time-based tests."""

    def __init__(self, policy=None):
        if policy is None:
            from csr_reasoner.policies import Csr  # policies.py builds its keys from this module's ranks
            policy = Csr()
        self.policy = policy
        self._keys = []          # sorted keys, parallel to _tasks
        self._tasks = []
        self._by_id = {}
        self._timers = []        # heap of (due, id): routine-replace tests that depend only on time
        self._ids = itertools.count(1)
        self.listeners = []      # called with a task whose key changed (the reasoner's indexes)

    def new_id(self):
        return next(self._ids)

    def key(self, task):
        return self.policy.agenda_key(task)

    def __len__(self):
        return len(self._tasks)

    def __iter__(self):
        """Tasks in decreasing importance."""
        return iter(list(self._tasks))

    def head(self):
        """Tasks in decreasing importance without a copy: stop iterating before changing the agenda."""
        return iter(self._tasks)

    def __contains__(self, task):
        return task.id in self._by_id

    def get(self, tid):
        return self._by_id.get(tid)

    def add(self, task):
        """Merge a new task into the agenda."""
        task._key = self.key(task)
        i = bisect.bisect_left(self._keys, task._key)
        self._keys.insert(i, task._key)
        self._tasks.insert(i, task)
        self._by_id[task.id] = task
        if task.due is not None:
            heapq.heappush(self._timers, (task.due, task.id))

    def _index(self, task):
        i = bisect.bisect_left(self._keys, task._key)
        while self._tasks[i] is not task:
            i += 1
        return i

    def remove(self, task):
        if task.id not in self._by_id:
            return
        i = self._index(task)
        del self._keys[i]
        del self._tasks[i]
        del self._by_id[task.id]

    def remerge(self, task):
        """Re-merge a task whose status, priority, resource measure or timestamp changed."""
        if task.id not in self._by_id:
            return
        new_key = self.key(task)
        if new_key == task._key:
            return
        i = self._index(task)
        del self._keys[i]
        del self._tasks[i]
        task._key = new_key
        j = bisect.bisect_left(self._keys, new_key)
        self._keys.insert(j, new_key)
        self._tasks.insert(j, task)
        for listener in self.listeners:
            listener(task)

    def set_status(self, task, status):
        task.status = status
        self.remerge(task)

    def due(self, now):
        """Pop the tasks whose timer has come (their time-based test is due), in due order."""
        out = []
        while self._timers and self._timers[0][0] <= now:
            _, tid = heapq.heappop(self._timers)
            task = self._by_id.get(tid)
            if task is not None:
                out.append(task)
        return out

    def rearm(self, task, due):
        task.due = due
        heapq.heappush(self._timers, (due, task.id))

    def before(self, a, b):
        """True if task a is more important than task b."""
        return a._key < b._key

    def reversed(self):
        """Tasks in increasing importance (back to front), for usurping."""
        return reversed(list(self._tasks))
