"""The state of CSR's active objects (paper, section 3.2.1): the compartments and the components,
and the tabletop's occupancy and free spots.

The messages that updates are translated into (on_add, on_move, on_delete, on_fail) are answered in
active_objects.ActiveObjects, which asks the agenda manager (agenda_manager.AgendaManager) to
generate or remove tasks. No ROS here.
"""
import heapq
import math

NEW, OPERATING, FAILED, REMOVED, HELD, UNREACHABLE = 'new', 'operating', 'failed', 'removed', 'held', 'unreachable'
TABLE = 'table'
MOVED_FAR = 0.02   # m: a move this large is a new situation (grasp failures and refusals are forgotten)


class Component(object):
    """A physical component: type, status, pose, location, install time and the task that holds it."""

    def __init__(self, cid, type_name, x, y, theta):
        self.id = cid
        self.type = type_name
        self.status = NEW
        self.x = x
        self.y = y
        self.theta = theta
        self.location = TABLE
        self.install_time = None
        self.task = 0                 # id of the task the component is allocated to (0 = none)
        self.grasp_failures = 0
        self.refused = False          # a command on it was REJECTED: not offered until it moves
        self.worn = False             # removed by a routine replacement (still working, but worn)
        self.failed = False           # has failed at least once: never offered as a spare again
        self.present = True           # False once TLRPS has deleted it from the domain
        self.reserved_for = ''        # the compartment that reserved it
        self.before_held = NEW        # its status before the arm took it
        self.seq = 0                  # arrival order: spares are offered oldest first
        self.tidy_tries = 0           # moves from the staging area to the scrap area tried (Reasoner._tidy)
        self.room_tries = 0           # moves out of a full staging area tried (Reasoner._stow, _make_room)
        self.discarded = False        # a surplus spare CSR put into the scrap area to make room (Reasoner._make_room)

    @property
    def usable(self):
        """Can be installed: a new component on the table, not held, refused, failed, worn or discarded."""
        return (self.present and self.status == NEW and self.location == TABLE and not self.refused
                and not self.failed and not self.worn and not self.discarded)

    @property
    def available(self):
        """Offered as a resource: usable, and neither allocated to a task nor reserved."""
        return self.usable and self.task == 0 and not self.reserved_for

    def moved(self, x, y, theta):
        """New pose; if it moved far, its grasp failures, refusal and unreachability are forgotten."""
        far = math.hypot(x - self.x, y - self.y) > MOVED_FAR
        self.x, self.y, self.theta = x, y, theta
        if not far:
            return
        self.grasp_failures = 0
        self.refused = False
        if self.status == UNREACHABLE:
            self.status = NEW if self.location == TABLE else (FAILED if self.failed else OPERATING)


class Compartment(object):
    """A compartment: its label, installed component, reserved component and the time it became empty."""

    def __init__(self, cfg, reserving=None, order=0):
        self._reserving = reserving if reserving is not None else {}   # id -> order of every reserving compartment
        self.order = order            # row-major place in the workcell
        self._reserved = ''
        self.id = cfg.id
        self.x = cfg.x
        self.y = cfg.y
        self.accepts = tuple(cfg.accepts)
        self.component = ''           # installed component id
        self.reserved = ''            # spare reserved for it by routine-replace / immediate-repair (indexed)
        self.reserved_priority = None
        self.reserved_timestamp = None
        self.empty_since = None       # time it became empty; None while filled
        self.task = 0                 # the abstract task serving it (routine-replace, repair, await)
        self.unreachable = 0          # installs refused in a row as UNREACHABLE_LOCATION
        self.unreachable_until = None  # no install is sent before this time (after such a refusal)

    @property
    def reserved(self):
        return self._reserved

    @reserved.setter
    def reserved(self, spare_id):
        self._reserved = spare_id
        if spare_id:
            self._reserving[self.id] = self.order
        else:
            self._reserving.pop(self.id, None)

    def accepts_type(self, type_name):
        return type_name in self.accepts

    @property
    def resource_measure(self):
        """Larger is more constrained: a compartment that accepts one type is harder to fill than one of three."""
        return 1.0 / len(self.accepts)


class Occupancy(object):
    """A spatial hash of the present components' positions, so that a free place is found by looking
    only at the cells around it instead of at every component."""

    def __init__(self, cell):
        self.cell = cell
        self._cells = {}
        self._where = {}    # component id -> (cell, x, y)
        self.vacated = []   # called with (x, y) when a component leaves that place

    def _key(self, x, y):
        return (int(math.floor(x / self.cell)), int(math.floor(y / self.cell)))

    def place(self, comp):
        """Record the component at its current pose (or forget it if it left the domain)."""
        self.remove(comp)
        if comp.present:
            key = self._key(comp.x, comp.y)
            self._cells.setdefault(key, set()).add(comp.id)
            self._where[comp.id] = (key, comp.x, comp.y)

    def remove(self, comp):
        entry = self._where.pop(comp.id, None)
        if entry is not None:
            ids = self._cells[entry[0]]
            ids.discard(comp.id)
            if not ids:
                del self._cells[entry[0]]
            for listener in self.vacated:
                listener(entry[1], entry[2])

    def clear_of(self, x, y, clearance, ignore=''):
        """True if no recorded component other than ignore lies within clearance of (x y)."""
        reach = int(math.ceil(clearance / self.cell))
        cx, cy = self._key(x, y)
        for i in range(cx - reach, cx + reach + 1):
            for j in range(cy - reach, cy + reach + 1):
                for cid in self._cells.get((i, j), ()):
                    if cid == ignore:
                        continue
                    _, ox, oy = self._where[cid]
                    if math.hypot(x - ox, y - oy) < clearance:
                        return False
        return True


class Spots(object):
    """Free places in a table area (staging or scrap) on a regular grid, first in a fixed order.

    Candidates wait in a heap by their place in that order; a spot found taken leaves the heap and
    comes back only when something leaves its neighbourhood, so a search never rescans a full area.
    """

    def __init__(self, area, pitch, margin):
        self.area = area
        self.pitch = pitch
        self.spots = []
        nx = max(1, int(math.floor((area.size_x - 2 * margin) / pitch)) + 1)
        ny = max(1, int(math.floor((area.size_y - 2 * margin) / pitch)) + 1)
        x0 = area.x - (nx - 1) * pitch / 2.0
        y0 = area.y - (ny - 1) * pitch / 2.0
        for j in range(ny):
            for i in range(nx):
                self.spots.append((round(x0 + i * pitch, 6), round(y0 + j * pitch, 6)))
        self.unusable = set()
        self._candidates = list(range(len(self.spots)))   # already a heap: sorted
        self._queued = set(self._candidates)

    def free(self, is_clear):
        """The first spot not marked unusable for which is_clear(x, y) holds."""
        while self._candidates:
            i = self._candidates[0]
            spot = self.spots[i]
            if spot not in self.unusable and is_clear(spot[0], spot[1]):
                return spot
            heapq.heappop(self._candidates)
            self._queued.discard(i)
        return None

    def vacated(self, x, y, clearance):
        """Something left (x y): the spots within clearance of it may be free again."""
        if not self.area.contains(x, y, margin=-clearance):
            return
        for i, (sx, sy) in enumerate(self.spots):
            if i not in self._queued and math.hypot(sx - x, sy - y) < clearance + 1e-9:
                heapq.heappush(self._candidates, i)
                self._queued.add(i)

    def mark_unusable(self, x, y, tolerance):
        for spot in self.spots:
            if math.hypot(spot[0] - x, spot[1] - y) <= tolerance:
                self.unusable.add(spot)
                return True
        return False
