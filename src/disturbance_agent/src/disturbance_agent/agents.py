"""The external agents of the paper's domain: people who add, move, remove and break components,
and the supply of new spares (no ROS). The node turns each Action into a /sim/ service call.

- scripted: the scenario's events, at their times;
- random: a Poisson process per action (rates per second from the scenario), seeded;
- adversarial: when a command names an object, that object is moved away shortly after, as if a
  person took it from under the arm (the scenario's random_events.adversarial);
- spares: Poisson arrivals of new spares into the scenario's area, while fewer than max_spares lie there
  (one that finds no room is an Action all the same, with `refused` saying why, not done);
  and, every collect_scrap s, whoever brings them takes away what lies in the scrap area (else, over
  hours, the scrap fills, failed components go into the staging area and no spare can come).
"""
import math
import random


class Action(object):
    """One external event: spawn a type at a pose, or move, remove or break an object."""

    def __init__(self, t, source, kind, obj='', type_name='', x=0.0, y=0.0, theta=0.0, refused=''):
        self.t = t
        self.source = source      # scripted | random | adversarial | spares
        self.kind = kind          # spawn | move | remove | break
        self.object = obj
        self.type = type_name
        self.x = x
        self.y = y
        self.theta = theta
        self.refused = refused    # not done, and why (a spare that came and found no room): an event all the same

    def __repr__(self):
        what = self.type if self.kind == 'spawn' else self.object
        where = ' at (%.3f, %.3f, %.0f)' % (self.x, self.y, self.theta) if self.kind in ('spawn', 'move') else ''
        return '%s %s %s%s' % (self.source, self.kind, what, where)


class WorldObject(object):
    """What the agents see of an object in the ground truth."""

    def __init__(self, oid, type_name, x, y, compartment='', failed=False, held=False):
        self.id = oid
        self.type = type_name
        self.x = x
        self.y = y
        self.compartment = compartment
        self.failed = failed
        self.held = held


class ExternalAgent(object):
    """Decides the external events due at each time, from a scenario and a seed."""

    def __init__(self, scenario, seed=None, adversarial_delay=2.0, start_delay=0.0, start_time=None):
        self.scenario = scenario
        self.seed = scenario.seed if seed is None else seed
        # one generator per process, so that how events of different kinds interleave between calls
        # cannot change any of them
        self.rngs = dict((k, random.Random('%d|%s' % (self.seed, k)))
                         for k in ('add', 'move', 'remove', 'break', 'spares', 'adversarial'))
        self.scripted = list(scenario.events)
        self.adversarial = scenario.adversarial
        self.adversarial_delay = adversarial_delay
        self.pending = []         # adversarial actions waiting for their time
        area = scenario.workcell.areas[scenario.spare_area]
        self.area = area
        self.scrap = scenario.workcell.areas.get('scrap')
        self.next_collection = None
        self.recent = []          # (x, y, time) of the spots given out lately
        self.recent_for = 60.0    # s at most a spot given out counts as taken before the world shows it
        self.clearance = max(t.footprint for t in scenario.component_types.values()) + 0.01
        self.spots = self._grid(area)
        self.next_random = {}
        self.start = None
        self.start_delay = start_delay   # s after the first look at the world before the scenario begins
        self.start_time = start_time     # or: the scenario's t = 0 at this ROS time (events due are caught up)

    def _grid(self, area):
        c = self.clearance
        nx = max(1, int((area.size_x - c) / c) + 1)
        ny = max(1, int((area.size_y - c) / c) + 1)
        return [(area.x - (nx - 1) * c / 2.0 + i * c, area.y - (ny - 1) * c / 2.0 + j * c)
                for j in range(ny) for i in range(nx)]

    def _exp(self, kind, rate):
        return self.rngs[kind].expovariate(rate) if rate > 0.0 else float('inf')

    def _free_spot(self, world, now=None):
        # a spot a spare was put at in the last few seconds is taken though the world seen may not show
        # it yet (far faster than real time a snapshot is some plant seconds old: two spares were put at
        # one spot, the second on top of the first)
        if now is not None:
            # until the world seen shows something there (the snapshot caught up), or for long
            # enough that a refused spawn frees it again
            self.recent = [(x, y, t) for x, y, t in self.recent if now - t < self.recent_for and not any(
                math.hypot(x - o.x, y - o.y) < 0.5 * self.clearance for o in world)]
        taken = [(o.x, o.y) for o in world] + [(x, y) for x, y, _t in self.recent]
        for x, y in self.spots:
            if all(math.hypot(x - ox, y - oy) >= self.clearance for ox, oy in taken):
                return x, y
        return None

    def _take(self, spot, now):
        self.recent.append((spot[0], spot[1], now))

    def on_command(self, obj, now):
        """A command names obj: in adversarial mode, someone moves it away before the arm gets there."""
        if self.adversarial and obj:
            self.pending.append(Action(now + self.adversarial_delay, 'adversarial', 'move', obj))

    def due(self, now, world):
        """The actions due at time now (seconds since the start of the scenario), given the world."""
        if self.start is None:
            self.start = (now if self.start_time is None else self.start_time) + self.start_delay
            for kind, rate in sorted(self.scenario.random_rates.items()):
                self.next_random[kind] = self.start + self._exp(kind, rate)
            self.next_random['spares'] = self.start + self._exp('spares', self.scenario.spare_rate)
            period = getattr(self.scenario, 'collect_scrap', 0.0)
            self.next_collection = self.start + period if period > 0.0 and self.scrap is not None else None
        if now < self.start:
            return []
        t = now - self.start
        out = []
        while self.scripted and self.scripted[0].t <= t:
            e = self.scripted.pop(0)
            kind = 'spawn' if e.action == 'add' else e.action
            out.append(Action(now, 'scripted', kind, e.object, e.type, e.x, e.y, e.theta))
        loose = [o for o in world if not o.held]
        for kind in sorted(self.scenario.random_rates):
            while self.next_random[kind] <= now:
                self.next_random[kind] += self._exp(kind, self.scenario.random_rates[kind])
                action = self._random(kind, now, loose, world)
                if action is not None:
                    out.append(action)
        while self.next_random['spares'] <= now:
            due_at = self.next_random['spares']
            self.next_random['spares'] += self._exp('spares', self.scenario.spare_rate)
            in_area = [o for o in world if self.area.contains(o.x, o.y) and not o.compartment]
            # timed by when it came due, not when the agent was called: a run does not depend on that
            spot = self._free_spot(world, due_at)
            fresh = [r for r in self.recent if self.area.contains(r[0], r[1])
                     and not any(math.hypot(r[0] - o.x, r[1] - o.y) < self.clearance for o in in_area)]
            # every arrival draws its type, also one that finds the area full: the k-th arrival is of
            # the same type under every policy (a policy that keeps more spares in stock does not
            # shift the types of all later ones)
            type_name = self._pick_type() if self.scenario.spare_types else None
            held = len(in_area) + len(fresh)
            if held < self.scenario.max_spares and spot is not None and type_name:
                out.append(Action(now, 'spares', 'spawn', type_name=type_name, x=spot[0], y=spot[1]))
                self._take(spot, due_at)
            elif type_name:
                # it came all the same, and went back: the bounds count it (a policy that kept the area
                # from filling would have had it), so every policy of a seed has the same arrivals
                why = ('the %s area holds %d parts (max_spares %d)' % (self.scenario.spare_area, held,
                                                                       self.scenario.max_spares)
                       if held >= self.scenario.max_spares else 'no free place in the %s area' % self.scenario.spare_area)
                out.append(Action(now, 'spares', 'spawn', type_name=type_name, refused='no room: ' + why))
        if self.next_collection is not None and self.next_collection <= now:
            while self.next_collection <= now:
                self.next_collection += self.scenario.collect_scrap
            for o in loose:
                if not o.compartment and self.scrap.contains(o.x, o.y):
                    out.append(Action(now, 'spares', 'remove', o.id))
        for a in [a for a in self.pending if a.t <= now]:
            self.pending.remove(a)
            target = [o for o in loose if o.id == a.object]
            spot = self._free_spot(world)
            if target and spot is not None:
                a.x, a.y, a.theta = spot[0], spot[1], self.rngs['adversarial'].uniform(0.0, 90.0)
                out.append(a)
        return out

    def _pick_type(self):
        names = sorted(self.scenario.spare_types)
        weights = [self.scenario.spare_types[n] for n in names]
        return self.rngs['spares'].choices(names, weights=weights)[0]

    def _random(self, kind, now, loose, world):
        rng = self.rngs[kind]
        if kind == 'add':
            spot = self._free_spot(world)
            if spot is None:
                return None
            names = sorted(self.scenario.component_types)
            return Action(now, 'random', 'spawn', type_name=rng.choice(names), x=spot[0], y=spot[1],
                          theta=rng.uniform(0.0, 90.0))
        candidates = sorted(loose, key=lambda o: o.id)
        if kind == 'break':
            candidates = [o for o in candidates if o.compartment and not o.failed]
        if not candidates:
            return None
        target = rng.choice(candidates)
        if kind == 'move':
            spot = self._free_spot(world)
            if spot is None:
                return None
            return Action(now, 'random', 'move', target.id, x=spot[0], y=spot[1], theta=rng.uniform(0.0, 90.0))
        return Action(now, 'random', kind, target.id)
