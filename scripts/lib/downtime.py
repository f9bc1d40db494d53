"""Where the compartments' down time goes (issue #11: how far a policy is from its bound, and why).

From the ground truth (/sim/objects) and the interface (/tlrps/update's Fails, /tlrps/command and
/tlrps/report), every second a compartment is down is given to one cause, the first that holds:

  unseen         its component failed where it is and CSR has not been told (no Fail since; a hidden
                 failure is unseen until the breadboard's self-test shows it and TLRPS reports it)
  arm on it      a command under way works for it: the deinstall of its component, or an install into it
  no spare       it is empty and no working spare of a type it accepts lies in the staging area or the store
  arm elsewhere  it could be served (failed and told, or empty with a spare there) and the arm is under
                 another command
  arm idle       it could be served and no command is under way: the controller's time between
                 commands, or a decision to wait

The shares add up to the run's down time (one less availability, over the compartments and the
run). No ROS here: workcell_run.py feeds it as the run goes; test/test_downtime_lib.py tests it.
"""

CAUSES = ('unseen', 'arm on it', 'no spare', 'arm elsewhere', 'arm idle')


class Downtime(object):
    """Feed it in time order; seconds[cause] is the compartment-seconds given to each cause so far."""

    def __init__(self, accepts, spare_areas):
        """accepts: compartment id -> the types it accepts; spare_areas: where spares wait (objects
        with contains(x, y): the staging area and the store)."""
        self.accepts = dict((c, frozenset(t)) for c, t in accepts.items())
        self.areas = list(spare_areas)
        self.seconds = dict((c, 0.0) for c in CAUSES)
        self.first = None         # the first time given (the run's start as seen)
        self.last = None          # the time everything before is counted to
        self.objects = []         # the latest ground truth
        self.dead = set()         # components failed hidden, not yet shown failed by the plant
        self.told = {}            # compartment -> when CSR was told of it (a Fail), until it operates again
        self.under_way = {}       # command id -> the compartment it works for ('' none)
        self._now = {}            # causes() as of the last change

    def _count_to(self, t):
        if self.last is None:
            self.first = self.last = t
            return
        dt = t - self.last
        if dt <= 0.0:
            return
        for cause in self._now.values():
            self.seconds[cause] += dt
        self.last = t

    def causes(self):
        """compartment -> its cause, for each compartment down now."""
        inside = {}
        spares = []
        for o in self.objects:
            failed = o.failed or o.id in self.dead
            if o.compartment and not o.held:
                inside[o.compartment] = failed
            elif not o.held and not failed and any(a.contains(o.x, o.y) for a in self.areas):
                spares.append(o.type)
        served = set(self.under_way.values())
        busy = bool(self.under_way)
        out = {}
        for c, types in self.accepts.items():
            failed = inside.get(c)
            if failed is False:
                continue  # operating
            if failed and c not in self.told:
                out[c] = 'unseen'
            elif c in served:
                out[c] = 'arm on it'
            elif failed is None and not any(t in types for t in spares):
                out[c] = 'no spare'
            else:
                out[c] = 'arm elsewhere' if busy else 'arm idle'
        return out

    def observe(self, t, objects):
        """The ground truth at t: objects with id, type, x, y, held, failed, compartment."""
        self._count_to(t)
        self.objects = list(objects)
        for o in self.objects:
            if (o.compartment and not o.held and not (o.failed or o.id in self.dead) and
                    self.told.get(o.compartment, t) < t):
                del self.told[o.compartment]      # operating after the Fail: a later failure is unseen until told
            if o.failed:
                self.dead.discard(o.id)           # the plant shows it now
        self._now = self.causes()

    def hidden_failure(self, t, oid):
        """oid stopped working at t though the plant still shows it working (a hidden failure)."""
        self._count_to(t)
        self.dead.add(oid)
        self._now = self.causes()

    def fail(self, t, compartment):
        """TLRPS told CSR that the component in `compartment` failed."""
        self._count_to(t)
        self.told[compartment] = t
        self._now = self.causes()

    def command(self, t, command_id, compartment):
        """A command went out at t, working for `compartment` ('' for none: a spare to the store, a part
        off the table)."""
        self._count_to(t)
        self.under_way[command_id] = compartment
        self._now = self.causes()

    def report(self, t, command_id):
        """The command's report came (whatever its outcome): the arm is free of it."""
        self._count_to(t)
        self.under_way.pop(command_id, None)
        self._now = self.causes()

    def finish(self, t):
        self._count_to(t)

    def shares(self):
        """Each cause's share of the compartment-time counted (every compartment, first to last)."""
        total = len(self.accepts) * (self.last - self.first) if self.first is not None else 0.0
        return dict((c, round(self.seconds[c] / total, 4) if total > 0 else 0.0) for c in CAUSES)
