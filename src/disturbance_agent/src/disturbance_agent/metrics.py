"""Ground-truth metrics of the mission (no ROS): availability, failures, repairs, routine
replacements, the time from a failure to the compartment operating again, spares used, spares
discarded (never installed, working, taken away from the scrap area), and the objects that CSR's
belief does not account for.

A compartment is up when it holds an installed (so accepted), operating component. Availability is
the time-average of the fraction of compartments up, each interval weighted by its length. A hidden
failure (hidden_failure(), the failure agent's "fail" event) takes its compartment down at once,
though the plant shows it failed only at the component's next self-test.
"""
import csv
import os
import math

FIELDS = ('elapsed', 'availability', 'failures', 'repairs', 'routine_replacements', 'mean_time_to_repair',
          'spares_used', 'lost_track', 'operating', 'spares_discarded')


class TruthObject(object):
    def __init__(self, oid, type_name, compartment='', failed=False, x=0.0, y=0.0, held=False):
        self.id = oid
        self.type = type_name
        self.compartment = compartment
        self.failed = failed
        self.x = x
        self.y = y
        self.held = held


def lost_track(objects, belief, distance):
    """How many of objects (not held) have no belief entry (type, x, y) of their type within distance:
    by a grid of cells `distance` wide, each object against the entries of its own cell and the eight
    around it (a large workcell: 100 objects against 100 entries, twice a second of plant time)."""
    cells = {}
    for t, x, y in belief:
        cells.setdefault((t, int(math.floor(x / distance)), int(math.floor(y / distance))), []).append((x, y))
    lost = 0
    for o in objects:
        if o.held:
            continue
        i, j = int(math.floor(o.x / distance)), int(math.floor(o.y / distance))
        if not any(math.hypot(x - o.x, y - o.y) <= distance
                   for di in (-1, 0, 1) for dj in (-1, 0, 1)
                   for x, y in cells.get((o.type, i + di, j + dj), ())):
            lost += 1
    return lost


class Metrics(object):
    """Feed it snapshots of the ground truth in time order; read summary() at any time. The time series
    has a row per `every` s of ROS time: streamed to csv_path as it goes when given (memory stays flat
    over hours), else kept for write_csv()."""

    def __init__(self, compartment_ids, match_distance=0.02, csv_path=None, every=1.0, scrap=None):
        self.compartments = list(compartment_ids)
        self.scrap = scrap          # the scrap area (contains(x, y)): a new part taken from it was discarded
        self.spares_discarded = 0
        self._unused = {}           # id -> (x, y) of the working parts on the table never installed
        self.every = every
        self.csv_path = csv_path
        self._csv = None            # (file, writer) while streaming
        self._next_row = 0.0        # elapsed s at which the next row is due
        self._latest = None         # the last row computed, and whether it went out
        self._latest_out = False
        self._closed = False
        self.match_distance = match_distance
        self.start = None
        self.last = None
        self.up_time = 0.0          # integral of the fraction up
        self.state = {}             # compartment -> (component id or '', failed)
        self.down_since = {}        # compartment -> (time, cause: 'failure' | 'routine')
        self.failures = 0
        self.repairs = 0
        self.routine = 0
        self.repair_times = []
        self.ever_installed = set()
        self.spares_used = 0
        self.lost = 0
        self.rows = []
        self.dead = set()           # components failed hidden: failed, whatever the plant shows yet

    def _fraction_up(self):
        return sum(1 for c in self.compartments if self.state.get(c, ('', False))[0]
                   and not self.state[c][1]) / float(len(self.compartments))

    def hidden_failure(self, now, oid):
        """oid stopped working at `now` (ROS time) though its flag still shows it operating: its
        compartment is down from then (from the last snapshot, if that is later)."""
        self.dead.add(oid)
        if self.start is None:
            return
        now = max(now, self.last)
        for c, (cid, failed) in list(self.state.items()):
            if cid == oid and not failed:
                self.up_time += self._fraction_up() * (now - self.last)
                self.last = now
                self._transition(c, self.state[c], (oid, True), now)
                self.state[c] = (oid, True)

    def observe(self, now, objects, belief=None):
        """objects: TruthObjects of the ground truth; belief: (type, x, y) of CSR's components, if known."""
        if self.dead:
            objects = [o if o.failed or o.id not in self.dead else
                       TruthObject(o.id, o.type, o.compartment, True, o.x, o.y, o.held) for o in objects]
        if self.start is None:
            self.start = self.last = now
            for c in self.compartments:
                self.state[c] = ('', False)
            for o in objects:
                if o.compartment:
                    self.state[o.compartment] = (o.id, o.failed)
                    self.ever_installed.add(o.id)
            for c in self.compartments:
                if not self.state[c][0] or self.state[c][1]:
                    self.down_since[c] = (now, 'failure' if self.state[c][1] else 'empty')
        else:
            self.up_time += self._fraction_up() * (now - self.last)
            self.last = now
            new = dict((c, ('', False)) for c in self.compartments)
            for o in objects:
                if o.compartment:
                    new[o.compartment] = (o.id, o.failed)
            for c in self.compartments:
                self._transition(c, self.state[c], new[c], now)
            self.state = new
        if self.scrap is not None:
            self._count_discarded(objects)
        if belief is not None:
            self.lost = lost_track(objects, belief, self.match_distance)
        row = self.summary()
        self._latest, self._latest_out = row, False
        if row['elapsed'] >= self._next_row:
            self._emit(row)
            self._next_row = row['elapsed'] + self.every

    def _count_discarded(self, objects):
        unused = {}
        for o in objects:
            if not o.compartment and not o.failed and not o.held and o.id not in self.ever_installed:
                unused[o.id] = (o.x, o.y)
            elif o.held and o.id in self._unused and o.id not in self.ever_installed and not o.failed:
                unused[o.id] = self._unused[o.id]   # in the hand: where it lay last
        present = set(o.id for o in objects)
        for oid, (x, y) in self._unused.items():
            if oid not in present and self.scrap.contains(x, y):
                self.spares_discarded += 1
        self._unused = unused

    def _emit(self, row):
        self._latest_out = row is self._latest
        if self._closed:
            return  # a snapshot that came after the file was finished (the node is stopping)
        if self.csv_path is None:
            self.rows.append(row)
            return
        if self._csv is None:
            f = open(self.csv_path, 'w', newline='')
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            self._csv = (f, w)
        self._csv[1].writerow(row)
        self._csv[0].flush()

    def _transition(self, c, old, new, now):
        (old_id, old_failed), (new_id, new_failed) = old, new
        old_up, new_up = bool(old_id) and not old_failed, bool(new_id) and not new_failed
        if old_up and not new_up:
            if new_id == old_id and new_failed:
                self.failures += 1
                self.down_since[c] = (now, 'failure')
            else:
                self.down_since[c] = (now, 'routine')   # a working component was taken out
        if new_id and new_id != old_id and new_id not in self.ever_installed:
            self.ever_installed.add(new_id)
            self.spares_used += 1
        if not old_up and new_up:
            since = self.down_since.pop(c, None)
            if since is not None:
                if since[1] == 'failure':
                    self.repairs += 1
                    self.repair_times.append(now - since[0])
                elif since[1] == 'routine':
                    self.routine += 1

    def summary(self):
        elapsed = (self.last - self.start) if self.start is not None else 0.0
        return {
            'elapsed': elapsed,
            'availability': self.up_time / elapsed if elapsed > 0 else (self._fraction_up() if self.state else 0.0),
            'failures': self.failures,
            'repairs': self.repairs,
            'routine_replacements': self.routine,
            'mean_time_to_repair': sum(self.repair_times) / len(self.repair_times) if self.repair_times else 0.0,
            'spares_used': self.spares_used,
            'lost_track': self.lost,
            'operating': int(round(self._fraction_up() * len(self.compartments))) if self.state else 0,
            'spares_discarded': self.spares_discarded,
        }

    def write_csv(self, path):
        """The time series (a row per `every` s of ROS time, and the last) as CSV: when streaming to
        path, its last row and the end of the file."""
        if self._latest is not None and not self._latest_out:
            self._emit(self._latest)
        if self.csv_path is not None and os.path.abspath(path) == os.path.abspath(self.csv_path):
            if self._csv is None:
                self._emit(self.summary())
            self._csv[0].close()
            self._csv = None
            self._closed = True
            return
        with open(path, 'w', newline='') as f:
            w = csv.DictWriter(f, fieldnames=FIELDS)
            w.writeheader()
            for row in self.rows:
                w.writerow(row)
