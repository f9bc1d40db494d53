"""Loaders for the workcell description files: component types, the workcell, scenarios.

Every problem raises ConfigError naming the file, the key (a dotted path) and the problem. The C++
loader (include/workcell_description/config.h) validates the same things with the same words; both
are tested against the files in test/bad_configs/ (cases.yaml lists what each must say).
"""
import enum
import math
import os
import re

import yaml



class Shape(enum.Enum):
    """The shapes a component type can have, by their names in the description files. A new shape is
    added here, in ComponentType's geometry below, in the C++ loader's Shape (config.h) and in the
    classifier's training data."""

    CYLINDER = 'cylinder'   # size: [diameter, height]
    BOX = 'box'             # size: [x, y, z]
    TRIANGLE = 'triangle'   # an equilateral prism, size: [side, height]

    @property
    def size_length(self):
        """How many numbers a type's size holds."""
        return 3 if self is Shape.BOX else 2


SHAPES = tuple(s.value for s in Shape)
DISTRIBUTIONS = ('exponential', 'weibull')
ACTIONS = ('add', 'move', 'remove', 'break')
AREAS = ('staging', 'scrap')
OPTIONAL_AREAS = ('store',)   # where CSR may keep spares out of the way of deliveries (none: it keeps none)
TYPE_NAME = re.compile(r'^[a-z][a-z0-9_]*$')
COMPARTMENT_ID = re.compile(r'^compartment-([0-9]+)-([0-9]+)$')
OBJECT_ID = re.compile(r'^([a-z][a-z0-9_]*)-([1-9][0-9]*)$')


class ConfigError(ValueError):
    """A description file is malformed: names the file, the key and the problem."""

    def __init__(self, path, key, problem):
        self.file = path
        self.key = key
        self.problem = problem
        super().__init__('%s: %s: %s' % (path, key, problem))


class ComponentType(object):
    """One component type: shape, size (metres), MTTF (s), failure distribution, replace_after (s)."""

    def __init__(self, name, shape, size, mttf, distribution, weibull_shape, replace_after, self_test=0.0):
        self.name = name
        self.shape = shape
        self.size = tuple(size)
        self.mttf = mttf
        self.distribution = distribution
        self.weibull_shape = weibull_shape
        self.replace_after = replace_after
        self.self_test = self_test    # s between self-tests: a failure shows only at the next (0: at once)

    @property
    def height(self):
        return self.size[-1]

    @property
    def footprint(self):
        """Diameter of the smallest circle that holds the type's outline seen from above."""
        if self.shape is Shape.CYLINDER:
            return self.size[0]
        if self.shape is Shape.BOX:
            return math.hypot(self.size[0], self.size[1])
        return 2.0 * self.size[0] / math.sqrt(3.0)

    @property
    def area(self):
        """Area of the outline seen from above (m^2)."""
        if self.shape is Shape.CYLINDER:
            return math.pi * self.size[0] ** 2 / 4.0
        if self.shape is Shape.BOX:
            return self.size[0] * self.size[1]
        return math.sqrt(3.0) / 4.0 * self.size[0] ** 2

    @property
    def symmetry(self):
        """Degrees after which the outline repeats: box 180, triangle 120, cylinder 0 (any turn)."""
        return {Shape.CYLINDER: 0.0, Shape.BOX: 180.0, Shape.TRIANGLE: 120.0}[self.shape]

    def __repr__(self):
        return 'ComponentType(%r, %r, size=%r, mttf=%r)' % (self.name, self.shape.value, self.size, self.mttf)


class Compartment(object):
    """One compartment of the bin: id, row, column, centre (table frame) and its label."""

    def __init__(self, cid, row, col, x, y, accepts):
        self.id = cid
        self.row = row
        self.col = col
        self.x = x
        self.y = y
        self.accepts = tuple(accepts)


class Area(object):
    """An axis-aligned rectangle on the tabletop, centred at (x y)."""

    def __init__(self, name, x, y, size_x, size_y):
        self.name = name
        self.x = x
        self.y = y
        self.size_x = size_x
        self.size_y = size_y

    def contains(self, x, y, margin=0.0):
        return (abs(x - self.x) <= self.size_x / 2.0 - margin and abs(y - self.y) <= self.size_y / 2.0 - margin)

    def corners(self):
        hx, hy = self.size_x / 2.0, self.size_y / 2.0
        return [(self.x + sx * hx, self.y + sy * hy) for sx in (-1, 1) for sy in (-1, 1)]


class Workcell(object):
    """The N x M bin, the tabletop, its areas and the arm's reach band."""

    def __init__(self):
        self.rows = 0
        self.cols = 0
        self.x = self.y = self.theta = 0.0
        self.pitch_x = self.pitch_y = 0.0
        self.size_x = self.size_y = self.depth = 0.0
        self.compartments = []          # row-major order
        self.table = None               # Area
        self.areas = {}                 # name -> Area
        self.base_x = self.base_y = self.base_theta = 0.0
        self.reach_min = self.reach_max = 0.0
        self._by_id = {}

    def index_compartments(self):
        """Rebuild the id lookup after compartments were added (the loader does this itself)."""
        self._by_id = dict((c.id, c) for c in self.compartments)

    def compartment(self, cid):
        """The compartment with this id, or None."""
        return self._by_id.get(cid)

    def compartment_center(self, row, col):
        """Centre of compartment-row-col in the table frame (interface.md)."""
        u = (col - (self.cols + 1) / 2.0) * self.pitch_x
        v = ((self.rows + 1) / 2.0 - row) * self.pitch_y
        c, s = math.cos(math.radians(self.theta)), math.sin(math.radians(self.theta))
        return self.x + c * u - s * v, self.y + s * u + c * v

    def to_bin(self, x, y):
        """Table-frame point in the bin's frame (origin at the bin centre, axes along rows and columns)."""
        c, s = math.cos(math.radians(self.theta)), math.sin(math.radians(self.theta))
        dx, dy = x - self.x, y - self.y
        return c * dx + s * dy, -s * dx + c * dy

    def compartment_at(self, x, y):
        """The compartment whose inner area holds the point (x y), or None."""
        u, v = self.to_bin(x, y)
        col = int(round(u / self.pitch_x + (self.cols + 1) / 2.0))
        row = int(round((self.rows + 1) / 2.0 - v / self.pitch_y))
        if not (1 <= row <= self.rows and 1 <= col <= self.cols):
            return None
        cx = (col - (self.cols + 1) / 2.0) * self.pitch_x
        cy = ((self.rows + 1) / 2.0 - row) * self.pitch_y
        if abs(u - cx) > self.size_x / 2.0 or abs(v - cy) > self.size_y / 2.0:
            return None
        return self.compartment('compartment-%d-%d' % (row, col))

    def in_bin(self, x, y, margin=0.0):
        """True if (x y) lies over the bin's outer footprint (walls included), grown by margin."""
        u, v = self.to_bin(x, y)
        return abs(u) <= self.cols * self.pitch_x / 2.0 + margin and abs(v) <= self.rows * self.pitch_y / 2.0 + margin

    def on_table(self, x, y):
        return self.table.contains(x, y)

    def distance_from_base(self, x, y):
        return math.hypot(x - self.base_x, y - self.base_y)

    def in_reach(self, x, y):
        return self.reach_min <= self.distance_from_base(x, y) <= self.reach_max


class ScenarioObject(object):
    """An object present at the start: in a compartment, or on the table at (x y theta)."""

    def __init__(self, oid, type_name, compartment=None, x=0.0, y=0.0, theta=0.0):
        self.id = oid
        self.type = type_name
        self.compartment = compartment
        self.x = x
        self.y = y
        self.theta = theta


class ScenarioEvent(object):
    """A scripted external-agent event at time t: add, move, remove or break."""

    def __init__(self, t, action, obj='', type_name='', x=0.0, y=0.0, theta=0.0):
        self.t = t
        self.action = action
        self.object = obj
        self.type = type_name
        self.x = x
        self.y = y
        self.theta = theta


class Scenario(object):
    """A scenario: its files, initial objects, seed, duration, spare supply and events."""

    def __init__(self):
        self.path = ''
        self.name = ''
        self.description = ''
        self.component_types_file = ''
        self.workcell_file = ''
        self.component_types = {}
        self.workcell = None
        self.seed = 0
        self.duration = 0.0
        self.initial_objects = []
        self.spare_rate = 0.0
        self.spare_types = {}
        self.spare_area = 'staging'
        self.max_spares = 0
        self.collect_scrap = 0.0      # s between the scrap area's emptying (0: never)
        self.events = []
        self.random_rates = dict((a, 0.0) for a in ACTIONS)
        self.adversarial = False


class _Reader(object):
    """Typed access to a parsed YAML tree that names the file and the dotted key in every error."""

    def __init__(self, path):
        self.path = path

    def fail(self, key, problem):
        raise ConfigError(self.path, key, problem)

    def mapping(self, node, key):
        if not isinstance(node, dict):
            self.fail(key, 'must be a mapping')
        return node

    def child(self, node, name, key):
        self.mapping(node, key)
        full = '%s.%s' % (key, name) if key else name
        if name not in node or node[name] is None:
            self.fail(full, 'missing key')
        return node[name], full

    def number(self, node, name, key, positive=False, non_negative=False, default=None):
        full = '%s.%s' % (key, name) if key else name
        if default is not None and (name not in self.mapping(node, key) or node[name] is None):
            return float(default)
        value, full = self.child(node, name, key)
        return self.check_number(value, full, positive, non_negative)

    def check_number(self, value, full, positive=False, non_negative=False):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(full, 'must be a number')
        value = float(value)
        if not math.isfinite(value):
            self.fail(full, 'must be a finite number')
        if positive and value <= 0.0:
            self.fail(full, 'must be positive')
        if non_negative and value < 0.0:
            self.fail(full, 'must not be negative')
        return value

    def integer(self, node, name, key, minimum):
        value, full = self.child(node, name, key)
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(full, 'must be an integer')
        if value < minimum:
            self.fail(full, 'must be at least %d' % minimum)
        return value

    def string(self, node, name, key):
        value, full = self.child(node, name, key)
        if not isinstance(value, str) or not value:
            self.fail(full, 'must be a non-empty string')
        return value


class _UniqueKeyLoader(yaml.SafeLoader):
    """A safe loader that refuses duplicate keys (PyYAML keeps the last silently, yaml-cpp the first)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            if key in seen:
                raise _DuplicateKey(key)
            seen.add(key)
        return super().construct_mapping(node, deep)


class _DuplicateKey(Exception):
    pass


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _UniqueKeyLoader.construct_mapping)


def _parse(path):
    if not os.path.isfile(path):
        raise ConfigError(path, '(file)', 'file not found')
    try:
        with open(path) as f:
            tree = yaml.load(f, Loader=_UniqueKeyLoader)
    except _DuplicateKey as e:
        raise ConfigError(path, '(file)', "duplicate key '%s'" % e.args[0])
    except yaml.YAMLError as e:
        raise ConfigError(path, '(file)', 'not valid YAML: %s' % str(e).replace('\n', ' '))
    return tree


def load_component_types(path):
    """Load and validate a component types file; returns {name: ComponentType} in file order."""
    r = _Reader(path)
    tree = _parse(path)
    if not isinstance(tree, dict):
        r.fail('component_types', 'missing key')
    types_node, key = r.child(tree, 'component_types', '')
    r.mapping(types_node, key)
    if not types_node:
        r.fail(key, 'must list at least one type')
    types = {}
    for name, node in types_node.items():
        tkey = '%s.%s' % (key, name)
        if not isinstance(name, str) or not TYPE_NAME.match(name) or name == 'workcell':
            r.fail(tkey, 'invalid type name (lower case letters, digits and _, not "workcell")')
        r.mapping(node, tkey)
        name_of_shape = r.string(node, 'shape', tkey)
        if name_of_shape not in SHAPES:
            r.fail(tkey + '.shape', "unknown shape '%s' (expected %s or %s)"
                   % (name_of_shape, ', '.join(SHAPES[:-1]), SHAPES[-1]))
        shape = Shape(name_of_shape)
        size_node, skey = r.child(node, 'size', tkey)
        if not isinstance(size_node, list) or len(size_node) != shape.size_length:
            r.fail(skey, 'expected %d numbers for a %s' % (shape.size_length, shape.value))
        size = [r.check_number(v, '%s[%d]' % (skey, i), positive=True) for i, v in enumerate(size_node)]
        mttf = r.number(node, 'mttf', tkey, positive=True)
        failure, fkey = r.child(node, 'failure', tkey)
        distribution = r.string(failure, 'distribution', fkey)
        if distribution not in DISTRIBUTIONS:
            r.fail(fkey + '.distribution', "unknown distribution '%s' (expected exponential or weibull)"
                   % distribution)
        weibull_shape = r.number(failure, 'shape', fkey, positive=True) if distribution == 'weibull' else 1.0
        self_test = r.number(failure, 'self_test', fkey, non_negative=True, default=0.0)
        replace_after = r.number(node, 'replace_after', tkey, positive=True, default=mttf)
        types[name] = ComponentType(name, shape, size, mttf, distribution, weibull_shape, replace_after, self_test)
    return types


def _area(r, node, key):
    x = r.number(node, 'x', key)
    y = r.number(node, 'y', key)
    size_node, skey = r.child(node, 'size', key)
    if not isinstance(size_node, list) or len(size_node) != 2:
        r.fail(skey, 'expected 2 numbers')
    sx, sy = [r.check_number(v, '%s[%d]' % (skey, i), positive=True) for i, v in enumerate(size_node)]
    return Area(key.split('.')[-1], x, y, sx, sy)


def _overlaps(a, b):
    return abs(a.x - b.x) < (a.size_x + b.size_x) / 2.0 and abs(a.y - b.y) < (a.size_y + b.size_y) / 2.0


def _reach_problem(wc, points):
    d = [wc.distance_from_base(x, y) for x, y in points]
    if max(d) > wc.reach_max or min(d) < wc.reach_min:
        far = max(d) if max(d) > wc.reach_max else min(d)
        return "out of the arm's reach: %.3f m from the base (reach %.3f to %.3f m)" % (far, wc.reach_min,
                                                                                         wc.reach_max)
    return None


def load_workcell(path, types):
    """Load and validate a workcell file against the component types; returns a Workcell."""
    r = _Reader(path)
    tree = _parse(path)
    if not isinstance(tree, dict):
        r.fail('workcell', 'missing key')
    wc = Workcell()
    w, wkey = r.child(tree, 'workcell', '')
    r.mapping(w, wkey)
    wc.rows = r.integer(w, 'rows', wkey, 1)
    wc.cols = r.integer(w, 'cols', wkey, 1)
    pose, pkey = r.child(w, 'pose', wkey)
    wc.x = r.number(pose, 'x', pkey)
    wc.y = r.number(pose, 'y', pkey)
    wc.theta = r.number(pose, 'theta', pkey)
    pitch, ptkey = r.child(w, 'pitch', wkey)
    wc.pitch_x = r.number(pitch, 'x', ptkey, positive=True)
    wc.pitch_y = r.number(pitch, 'y', ptkey, positive=True)
    csize, ckey = r.child(w, 'compartment_size', wkey)
    wc.size_x = r.number(csize, 'x', ckey, positive=True)
    wc.size_y = r.number(csize, 'y', ckey, positive=True)
    wc.depth = r.number(csize, 'depth', ckey, positive=True)
    if wc.size_x > wc.pitch_x:
        r.fail(ckey + '.x', 'compartments overlap: size %.3f m exceeds pitch %.3f m' % (wc.size_x, wc.pitch_x))
    if wc.size_y > wc.pitch_y:
        r.fail(ckey + '.y', 'compartments overlap: size %.3f m exceeds pitch %.3f m' % (wc.size_y, wc.pitch_y))

    table, tkey = r.child(tree, 'table', '')
    x_min, x_max = r.number(table, 'x_min', tkey), r.number(table, 'x_max', tkey)
    y_min, y_max = r.number(table, 'y_min', tkey), r.number(table, 'y_max', tkey)
    if x_min >= x_max:
        r.fail(tkey + '.x_max', 'must be greater than x_min')
    if y_min >= y_max:
        r.fail(tkey + '.y_max', 'must be greater than y_min')
    wc.table = Area('table', (x_min + x_max) / 2.0, (y_min + y_max) / 2.0, x_max - x_min, y_max - y_min)

    robot, rkey = r.child(tree, 'robot', '')
    base, bkey = r.child(robot, 'base', rkey)
    wc.base_x = r.number(base, 'x', bkey)
    wc.base_y = r.number(base, 'y', bkey)
    wc.base_theta = r.number(base, 'theta', bkey)
    reach, rchkey = r.child(robot, 'reach', rkey)
    wc.reach_min = r.number(reach, 'min', rchkey, non_negative=True)
    wc.reach_max = r.number(reach, 'max', rchkey, positive=True)
    if wc.reach_min >= wc.reach_max:
        r.fail(rchkey + '.max', 'must be greater than min')
    if not wc.on_table(wc.base_x, wc.base_y):
        r.fail(bkey, 'off the table')

    labels, lkey = r.child(w, 'compartments', wkey)
    r.mapping(labels, lkey)
    for cid in labels:
        m = COMPARTMENT_ID.match(str(cid))
        if not m or not (1 <= int(m.group(1)) <= wc.rows and 1 <= int(m.group(2)) <= wc.cols):
            r.fail('%s.%s' % (lkey, cid), 'not a compartment of a %d x %d bin' % (wc.rows, wc.cols))
    for row in range(1, wc.rows + 1):
        for col in range(1, wc.cols + 1):
            cid = 'compartment-%d-%d' % (row, col)
            label, ikey = r.child(labels, cid, lkey)
            if not isinstance(label, list):
                r.fail(ikey, 'must be a list of component types')
            if not label:
                r.fail(ikey, 'label is empty')
            for t in label:
                if t not in types:
                    r.fail(ikey, "unknown type '%s'" % t)
                if types[t].footprint > min(wc.size_x, wc.size_y):
                    r.fail(ikey, "type '%s' (footprint %.3f m) does not fit the compartment (%.3f m)"
                           % (t, types[t].footprint, min(wc.size_x, wc.size_y)))
            x, y = wc.compartment_center(row, col)
            wc.compartments.append(Compartment(cid, row, col, x, y, label))
    wc.index_compartments()

    hx, hy = wc.cols * wc.pitch_x / 2.0, wc.rows * wc.pitch_y / 2.0
    c, s = math.cos(math.radians(wc.theta)), math.sin(math.radians(wc.theta))
    outline = [(wc.x + c * u - s * v, wc.y + s * u + c * v) for u in (-hx, hx) for v in (-hy, hy)]
    if not all(wc.on_table(x, y) for x, y in outline):
        r.fail(wkey + '.pose', 'the bin does not lie on the table')
    for comp in wc.compartments:
        hx, hy = wc.size_x / 2.0, wc.size_y / 2.0
        pts = [(comp.x + c * u - s * v, comp.y + s * u + c * v) for u in (-hx, hx) for v in (-hy, hy)]
        problem = _reach_problem(wc, pts)
        if problem:
            r.fail('%s.%s' % (lkey, comp.id), problem)

    areas, akey = r.child(tree, 'areas', '')
    r.mapping(areas, akey)
    for name in AREAS:
        node, nkey = r.child(areas, name, akey)
        wc.areas[name] = _area(r, node, nkey)
    for name in OPTIONAL_AREAS:
        if name in areas:
            node, nkey = r.child(areas, name, akey)
            wc.areas[name] = _area(r, node, nkey)
    for name in [n for n in AREAS + OPTIONAL_AREAS if n in wc.areas]:
        area, nkey = wc.areas[name], '%s.%s' % (akey, name)
        if not all(wc.on_table(x, y) for x, y in area.corners()):
            r.fail(nkey, 'off the table')
        problem = _reach_problem(wc, area.corners() + [(area.x, area.y)])
        if problem:
            r.fail(nkey, problem)
        hx, hy = wc.cols * wc.pitch_x / 2.0, wc.rows * wc.pitch_y / 2.0
        bin_box = Area('bin', wc.x, wc.y, 2 * (abs(c) * hx + abs(s) * hy), 2 * (abs(s) * hx + abs(c) * hy))
        if _overlaps(area, bin_box):
            r.fail(nkey, 'overlaps the bin')
    if _overlaps(wc.areas['staging'], wc.areas['scrap']):
        r.fail(akey + '.scrap', 'overlaps the staging area')
    if 'store' in wc.areas:
        for other in AREAS:
            if _overlaps(wc.areas['store'], wc.areas[other]):
                r.fail(akey + '.store', 'overlaps the %s area' % other)
    return wc


def _resolve(base_file, name):
    """A path named in a file, relative to where that file really is (links resolved)."""
    if os.path.isabs(name):
        return name
    return os.path.normpath(os.path.join(os.path.dirname(os.path.realpath(base_file)), name))


def load_scenario(path):
    """Load and validate a scenario and the two files it names; returns a Scenario."""
    r = _Reader(path)
    tree = _parse(path)
    if not isinstance(tree, dict):
        r.fail('scenario', 'missing key')
    sc = Scenario()
    sc.path = path
    s, skey = r.child(tree, 'scenario', '')
    r.mapping(s, skey)
    sc.name = r.string(s, 'name', skey)
    sc.description = str(s.get('description', ''))
    sc.component_types_file = _resolve(path, r.string(s, 'component_types', skey))
    sc.workcell_file = _resolve(path, r.string(s, 'workcell', skey))
    for name, file_path in (('component_types', sc.component_types_file), ('workcell', sc.workcell_file)):
        if not os.path.isfile(file_path):
            r.fail('%s.%s' % (skey, name), 'file not found: %s' % file_path)
    sc.component_types = load_component_types(sc.component_types_file)
    sc.workcell = load_workcell(sc.workcell_file, sc.component_types)
    sc.seed = r.integer(s, 'seed', skey, 0)
    sc.duration = r.number(s, 'duration', skey, positive=True)
    types, wc = sc.component_types, sc.workcell

    counters = dict((t, 0) for t in types)

    def new_id(t):
        counters[t] += 1
        return '%s-%d' % (t, counters[t])

    objects, okey = r.child(s, 'initial_objects', skey)
    if not isinstance(objects, list):
        r.fail(okey, 'must be a list')
    used = {}
    for i, node in enumerate(objects):
        ikey = '%s[%d]' % (okey, i)
        r.mapping(node, ikey)
        t = r.string(node, 'type', ikey)
        if t not in types:
            r.fail(ikey + '.type', "unknown type '%s'" % t)
        if 'compartment' in node:
            cid = r.string(node, 'compartment', ikey)
            comp = wc.compartment(cid)
            if comp is None:
                r.fail(ikey + '.compartment', "unknown compartment '%s'" % cid)
            if cid in used:
                r.fail(ikey + '.compartment', '%s already holds %s' % (cid, used[cid]))
            oid = new_id(t)
            used[cid] = oid
            sc.initial_objects.append(ScenarioObject(oid, t, compartment=cid, x=comp.x, y=comp.y))
        else:
            x, y = r.number(node, 'x', ikey), r.number(node, 'y', ikey)
            theta = r.number(node, 'theta', ikey, default=0.0)
            if not wc.on_table(x, y):
                r.fail(ikey, 'off the table at (%.3f, %.3f)' % (x, y))
            sc.initial_objects.append(ScenarioObject(new_id(t), t, x=x, y=y, theta=theta))

    supply = s.get('spare_supply')
    if supply is not None:
        sup_key = skey + '.spare_supply'
        r.mapping(supply, sup_key)
        sc.spare_rate = r.number(supply, 'rate', sup_key, non_negative=True)
        mix, mkey = r.child(supply, 'types', sup_key)
        r.mapping(mix, mkey)
        for t, w in mix.items():
            if t not in types:
                r.fail('%s.%s' % (mkey, t), "unknown type '%s'" % t)
            sc.spare_types[t] = r.check_number(w, '%s.%s' % (mkey, t), non_negative=True)
        if sum(sc.spare_types.values()) <= 0.0:
            r.fail(mkey, 'weights must add up to more than zero')
        sc.spare_area = r.string(supply, 'area', sup_key)
        if sc.spare_area not in wc.areas:
            r.fail(sup_key + '.area', "unknown area '%s'" % sc.spare_area)
        sc.max_spares = r.integer(supply, 'max_spares', sup_key, 0)
        sc.collect_scrap = r.number(supply, 'collect_scrap', sup_key, non_negative=True, default=0.0)

    events = s.get('events') or []
    ekey = skey + '.events'
    if not isinstance(events, list):
        r.fail(ekey, 'must be a list')
    for i, node in enumerate(events):
        ikey = '%s[%d]' % (ekey, i)
        r.mapping(node, ikey)
        t = r.number(node, 't', ikey, non_negative=True)
        if t > sc.duration:
            r.fail(ikey + '.t', 'after the end of the scenario (%.1f s)' % sc.duration)
        action = r.string(node, 'action', ikey)
        if action not in ACTIONS:
            r.fail(ikey + '.action', "unknown action '%s' (expected add, move, remove or break)" % action)
        ev = ScenarioEvent(t, action)
        if action == 'add':
            ev.type = r.string(node, 'type', ikey)
            if ev.type not in types:
                r.fail(ikey + '.type', "unknown type '%s'" % ev.type)
        else:
            ev.object = r.string(node, 'object', ikey)
            m = OBJECT_ID.match(ev.object)
            if not m or m.group(1) not in types:
                r.fail(ikey + '.object', "unknown object id '%s'" % ev.object)
        if action in ('add', 'move'):
            ev.x, ev.y = r.number(node, 'x', ikey), r.number(node, 'y', ikey)
            ev.theta = r.number(node, 'theta', ikey, default=0.0)
            if not wc.on_table(ev.x, ev.y):
                r.fail(ikey, 'off the table at (%.3f, %.3f)' % (ev.x, ev.y))
        sc.events.append(ev)
    sc.events.sort(key=lambda e: e.t)

    rnd = s.get('random_events')
    if rnd is not None:
        rkey = skey + '.random_events'
        r.mapping(rnd, rkey)
        rates = rnd.get('rates') or {}
        r.mapping(rates, rkey + '.rates')
        for a, v in rates.items():
            if a not in ACTIONS:
                r.fail('%s.rates.%s' % (rkey, a), "unknown action '%s' (expected add, move, remove or break)" % a)
            sc.random_rates[a] = r.check_number(v, '%s.rates.%s' % (rkey, a), non_negative=True)
        adv = rnd.get('adversarial', False)
        if not isinstance(adv, bool):
            r.fail(rkey + '.adversarial', 'must be true or false')
        sc.adversarial = adv
    return sc


def package_config_dir():
    """The config/ directory of this package in the source tree (found from this file or rospkg)."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidate = os.path.normpath(os.path.join(here, '..', '..', 'config'))
    if os.path.isdir(candidate):
        return candidate
    import rospkg  # only when installed elsewhere; the core itself needs no ROS
    return os.path.join(rospkg.RosPack().get_path('workcell_description'), 'config')


class Camera(object):
    """The fixed overhead camera: pinhole intrinsics, image size, rate and its optical-frame pose."""

    def __init__(self):
        self.width = self.height = 0
        self.fx = self.fy = self.cx = self.cy = 0.0
        self.rate = 0.0
        self.x = self.y = self.z = 0.0
        self.roll = self.pitch = self.yaw = 0.0


def load_camera(path):
    """Load and validate the camera file; returns a Camera."""
    r = _Reader(path)
    tree = _parse(path)
    if not isinstance(tree, dict):
        r.fail('camera', 'missing key')
    node, key = r.child(tree, 'camera', '')
    cam = Camera()
    cam.width = r.integer(node, 'width', key, 1)
    cam.height = r.integer(node, 'height', key, 1)
    for name in ('fx', 'fy', 'rate'):
        setattr(cam, name, r.number(node, name, key, positive=True))
    for name in ('cx', 'cy'):
        setattr(cam, name, r.number(node, name, key))
    pose, pkey = r.child(node, 'pose', key)
    for name in ('x', 'y', 'z', 'roll', 'pitch', 'yaw'):
        setattr(cam, name, r.number(pose, name, pkey))
    if cam.z <= 0.0:
        r.fail(pkey + '.z', 'must be above the table (positive)')
    return cam
