"""Component failures drawn from each type's MTTF (no ROS).

A type with a `self_test` period fails hidden: the component stops working at its failure time, but
its breadboard flag drops (the plant's break, what vision sees) only at the next self-test, at a
multiple of the period in ROS time. Breakdowns says which failures to announce as hidden and which
components to break in the plant.

Exponential: rate 1 / MTTF. Weibull with shape k: scale MTTF / Gamma(1 + 1/k), so that the mean is
the MTTF. Every draw has its own generator seeded from (seed, component id, which installation of that
id it is: 1 for its first) and counts from the plant's install time, so a run is reproducible whatever
order and delay installs are seen with; and runs of one seed under different policies give a component
the same life whenever it is installed (common random numbers: a policy comparison seed by seed is
then of the policies, not of lives drawn anew because an install came a second later. Until session
14 the key was the id and the install time).
"""
import hashlib
import math
import random


def weibull_scale(mttf, shape):
    """The Weibull scale whose mean is mttf for this shape."""
    return mttf / math.gamma(1.0 + 1.0 / shape)


def cdf(component_type, t):
    """P(time to failure <= t) for the type's distribution (for tests and the KS check)."""
    if t <= 0.0:
        return 0.0
    if component_type.distribution == 'exponential':
        return 1.0 - math.exp(-t / component_type.mttf)
    lam = weibull_scale(component_type.mttf, component_type.weibull_shape)
    return 1.0 - math.exp(-((t / lam) ** component_type.weibull_shape))


class FailureSampler(object):
    """Time to failure of a component of a type, reproducibly from a seed."""

    def __init__(self, types, seed):
        self.types = types
        self.seed = seed

    def _rng(self, key):
        digest = hashlib.sha256(('%d|%s' % (self.seed, key)).encode()).digest()
        return random.Random(int.from_bytes(digest[:8], 'big'))

    def draw(self, type_name, key):
        """Seconds until a component of type_name fails; key names the installation (installation_key)."""
        t = self.types[type_name]
        rng = self._rng(key)
        if t.distribution == 'exponential':
            return rng.expovariate(1.0 / t.mttf)
        return rng.weibullvariate(weibull_scale(t.mttf, t.weibull_shape), t.weibull_shape)


def installation_key(oid, n):
    """The key of the life drawn for the n-th installation (1, 2, ...) of component oid."""
    return '%s#%d' % (oid, n)


class FailureSchedule(object):
    """Watches the ground truth; each newly installed component gets a failure time; due ones are returned."""

    def __init__(self, sampler):
        self.sampler = sampler
        self.installed = {}   # id -> (compartment, fails_at)
        self.installs = {}    # id -> how many installations of it so far (its draws' keys)

    def observe(self, objects, now):
        """objects: iterable of (id, type, compartment, failed, installed_at); installed_at is the plant's
        time of the installation (None: now). Returns the ids whose failure time has come."""
        seen = set()
        due = []
        for oid, type_name, compartment, failed, installed_at in objects:
            if not compartment or failed:
                continue
            seen.add(oid)
            entry = self.installed.get(oid)
            if entry is None or entry[0] != compartment:
                # keyed by the installation's number, timed by the install time: the run does not
                # depend on when it was seen
                since = now if installed_at is None else installed_at
                n = self.installs[oid] = self.installs.get(oid, 0) + 1
                fails_at = since + self.sampler.draw(type_name, installation_key(oid, n))
                self.installed[oid] = (compartment, fails_at)
                entry = self.installed[oid]
            if now >= entry[1]:
                due.append(oid)
        for oid in list(self.installed):
            if oid not in seen:
                del self.installed[oid]   # removed, moved out, or failed: its clock stops
        return sorted(due)


def shows_at(fails_at, self_test):
    """When a failure at fails_at shows: at once, or at the next self-test (a multiple of self_test)."""
    if self_test <= 0.0:
        return fails_at
    return math.ceil(fails_at / self_test - 1e-9) * self_test


class Breakdowns(object):
    """component_failures' decisions each check: step() returns the failures that just happened
    hidden, as (id, failure time, when it shows), and the ids to break in the plant now. A hidden
    failure is broken at its self-test wherever the component is by then (taken out, in the scrap);
    it is announced once and broken once."""

    def __init__(self, schedule, types):
        self.schedule = schedule
        self.types = types
        self.hidden = {}       # id -> (failure time, when it shows)
        self.done = set()      # broken in the plant, or hidden and waiting: never drawn again

    def step(self, objects, now):
        objects = list(objects)
        type_of = dict((oid, t) for oid, t, _c, _f, _i in objects)
        due = self.schedule.observe(objects, now)
        announced, to_break = [], []
        for oid in due:
            if oid in self.done:
                continue
            t = self.types.get(type_of.get(oid))
            fails_at = self.schedule.installed[oid][1]
            show = shows_at(fails_at, t.self_test if t is not None else 0.0)
            if show > now:
                self.hidden[oid] = (fails_at, show)
                announced.append((oid, fails_at, show))
            else:
                to_break.append(oid)
            self.done.add(oid)
        for oid, (_t, show) in list(self.hidden.items()):
            if now >= show:
                del self.hidden[oid]
                if oid in type_of:
                    to_break.append(oid)
        return announced, sorted(to_break)

    def failed_to_break(self, oid):
        """The plant refused to break oid (it may have left the domain): try it again at the next step."""
        self.done.discard(oid)
