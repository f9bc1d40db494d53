"""The Python loader accepts the shipped files and refuses every bad file as cases.yaml says."""
import math
import os
import unittest

import yaml

from workcell_description import config

HERE = os.path.dirname(os.path.abspath(__file__))
CONFIG = os.path.normpath(os.path.join(HERE, '..', 'config'))
BAD = os.path.join(HERE, 'bad_configs')


def load(kind, path):
    if kind == 'component_types':
        return config.load_component_types(path)
    if kind == 'workcell':
        return config.load_workcell(path, config.load_component_types(os.path.join(CONFIG, 'component_types.yaml')))
    return config.load_scenario(path)


class TestShippedFiles(unittest.TestCase):

    def test_default_files_load(self):
        types = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
        self.assertEqual(set(types), {'cylinder', 'box', 'triangle'})
        self.assertEqual(types['box'].replace_after, 900.0)
        wc = config.load_workcell(os.path.join(CONFIG, 'workcell.yaml'), types)
        self.assertEqual((wc.rows, wc.cols), (3, 3))
        self.assertEqual(len(wc.compartments), 9)
        # centre formula of interface.md: row 1 lies at +y, column 1 at -x of the bin centre
        c = wc.compartment('compartment-1-1')
        self.assertAlmostEqual(c.x, 0.18)
        self.assertAlmostEqual(c.y, 0.06)
        self.assertEqual(wc.compartment_at(0.30 + 0.02, -0.06 - 0.02).id, 'compartment-3-3')
        self.assertIsNone(wc.compartment_at(0.21, 0.03))   # on a wall between compartments
        self.assertIsNone(wc.compartment_at(0.10, 0.22))   # on the staging area
        self.assertTrue(wc.areas['staging'].contains(0.10, 0.22))

    def test_replace_after_defaults_to_mttf(self):
        types = config.load_component_types(os.path.join(CONFIG, 'component_types_small.yaml'))
        self.assertEqual(types['chip'].replace_after, types['chip'].mttf)

    def test_rotated_bin_centres_follow_the_formula(self):
        types = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
        wc = config.load_workcell(os.path.join(CONFIG, 'workcell.yaml'), types)
        wc.theta = 90.0
        x, y = wc.compartment_center(1, 1)
        self.assertAlmostEqual(x, 0.24 - 0.06)
        self.assertAlmostEqual(y, -0.06)

    def test_default_scenario(self):
        sc = config.load_scenario(os.path.join(CONFIG, 'scenarios', 'default.yaml'))
        ids = [o.id for o in sc.initial_objects]
        self.assertEqual(ids[:3], ['cylinder-1', 'box-1', 'box-2'])
        self.assertEqual(len(set(ids)), len(ids))
        self.assertEqual(sum(1 for o in sc.initial_objects if o.compartment), 7)
        self.assertEqual([e.action for e in sc.events], ['break', 'move', 'add', 'remove'])
        self.assertGreater(sc.spare_rate, 0.0)

    def test_large_scenario_is_ten_by_ten(self):
        sc = config.load_scenario(os.path.join(CONFIG, 'scenarios', 'large.yaml'))
        self.assertEqual(len(sc.workcell.compartments), 100)
        self.assertEqual(sum(1 for o in sc.initial_objects if o.compartment), 90)
        for comp in sc.workcell.compartments:
            self.assertTrue(sc.workcell.in_reach(comp.x, comp.y), comp.id)

    def test_footprints(self):
        types = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
        self.assertAlmostEqual(types['cylinder'].footprint, 0.030)
        self.assertAlmostEqual(types['box'].footprint, math.hypot(0.030, 0.024))
        self.assertAlmostEqual(types['triangle'].footprint, 2 * 0.034 / math.sqrt(3))

    def test_shapes_are_an_enum_with_their_geometry_on_the_type(self):
        types = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
        self.assertIs(types['box'].shape, config.Shape.BOX)
        self.assertEqual(config.SHAPES, ('cylinder', 'box', 'triangle'))
        self.assertEqual([s.size_length for s in config.Shape], [2, 3, 2])
        self.assertAlmostEqual(types['box'].area, 0.030 * 0.024)
        self.assertAlmostEqual(types['cylinder'].area, math.pi * 0.030 ** 2 / 4)
        self.assertEqual((types['cylinder'].symmetry, types['box'].symmetry, types['triangle'].symmetry),
                         (0.0, 180.0, 120.0))


class TestBadFiles(unittest.TestCase):

    def test_every_bad_file_is_refused_naming_file_key_and_problem(self):
        with open(os.path.join(BAD, 'cases.yaml')) as f:
            cases = yaml.safe_load(f)['cases']
        self.assertGreaterEqual(len(cases), 25)
        listed = set(c['file'] for c in cases)
        on_disk = set(n for n in os.listdir(BAD) if n.endswith('.yaml') and n != 'cases.yaml')
        self.assertEqual(listed, on_disk, 'cases.yaml and the bad files disagree')
        for case in cases:
            path = os.path.join(BAD, case['file'])
            with self.assertRaises(config.ConfigError, msg=case['file']) as ctx:
                load(case['kind'], path)
            err = ctx.exception
            self.assertEqual(os.path.basename(err.file), case['file'], str(err))
            self.assertEqual(err.key, case['key'], str(err))
            self.assertIn(case['problem'], err.problem, str(err))
            self.assertIn(case['file'], str(err))

    def test_missing_file(self):
        with self.assertRaises(config.ConfigError) as ctx:
            config.load_component_types(os.path.join(BAD, 'no_such_file.yaml'))
        self.assertIn('file not found', str(ctx.exception))


if __name__ == '__main__':
    unittest.main()
