"""Ground-truth metrics from synthetic sequences of snapshots (no ROS)."""
import csv
import math
import os
import random
import tempfile
import unittest

from disturbance_agent.metrics import Metrics, TruthObject as T, lost_track

C = ['c1', 'c2']


class TestMetrics(unittest.TestCase):

    def test_availability_is_time_weighted(self):
        m = Metrics(C)
        m.observe(0.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])
        m.observe(10.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2', failed=True)])    # both up for 10 s
        m.observe(40.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2', failed=True)])    # one up for 30 s
        s = m.summary()
        self.assertAlmostEqual(s['availability'], (10 * 1.0 + 30 * 0.5) / 40.0)
        self.assertEqual(s['failures'], 1)

    def test_failure_repair_and_time_to_repair(self):
        m = Metrics(C)
        m.observe(0.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])
        m.observe(5.0, [T('a', 'x', 'c1', failed=True), T('b', 'x', 'c2')])
        m.observe(8.0, [T('a', 'x', '', failed=True), T('b', 'x', 'c2')])        # deinstalled
        m.observe(12.0, [T('a', 'x', '', failed=True), T('b', 'x', 'c2'), T('s', 'x', 'c1')])
        s = m.summary()
        self.assertEqual((s['failures'], s['repairs'], s['spares_used']), (1, 1, 1))
        self.assertAlmostEqual(s['mean_time_to_repair'], 7.0)
        self.assertEqual(s['routine_replacements'], 0)

    def test_a_new_part_taken_away_from_the_scrap_area_is_a_spare_discarded(self):
        class Scrap(object):
            def contains(self, x, y):
                return y < -0.1
        m = Metrics(C, scrap=Scrap())
        start = [T('a', 'x', 'c1'), T('b', 'x', 'c2')]
        m.observe(0.0, start + [T('s1', 'x', x=0.1, y=0.2), T('s2', 'x', x=0.1, y=0.2), T('s3', 'x', x=0.1, y=0.2)])
        # s1 is carried to the scrap area (held on the way); a's failure takes it out to the scrap area too
        m.observe(5.0, start + [T('s1', 'x', x=0.1, y=0.2, held=True), T('s2', 'x', x=0.1, y=0.2),
                                T('s3', 'x', x=0.1, y=0.2)])
        m.observe(8.0, [T('a', 'x', '', failed=True, x=0.1, y=-0.2), T('b', 'x', 'c2'),
                        T('s1', 'x', x=0.1, y=-0.2), T('s2', 'x', x=0.1, y=0.2), T('s3', 'x', 'c1')])
        self.assertEqual(m.summary()['spares_discarded'], 0)
        # whoever brings spares takes what lies in the scrap area; a person takes s2 from the staging area
        m.observe(20.0, [T('b', 'x', 'c2'), T('s3', 'x', 'c1')])
        s = m.summary()
        self.assertEqual(s['spares_discarded'], 1, 's1 only: a failed, s2 not in the scrap area, s3 installed')
        self.assertEqual(s['spares_used'], 1)
        # without the area, none is counted
        m2 = Metrics(C)
        m2.observe(0.0, [T('s1', 'x', x=0.1, y=-0.2)])
        m2.observe(1.0, [])
        self.assertEqual(m2.summary()['spares_discarded'], 0)

    def test_a_hidden_failure_is_down_from_when_it_happened_not_when_it_shows(self):
        m = Metrics(C)
        m.observe(0.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])
        m.observe(10.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])
        m.hidden_failure(12.0, 'b')                                              # b stops working at 12 s
        m.observe(20.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])                 # its flag still up
        m.observe(30.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2', failed=True)])    # the self-test shows it
        m.observe(34.0, [T('a', 'x', 'c1'), T('b', 'x', '', failed=True)])
        m.observe(40.0, [T('a', 'x', 'c1'), T('b', 'x', '', failed=True), T('s', 'x', 'c2')])
        s = m.summary()
        self.assertAlmostEqual(s['availability'], (12 * 1.0 + 28 * 0.5) / 40.0)
        self.assertEqual((s['failures'], s['repairs'], s['routine_replacements']), (1, 1, 0))
        self.assertAlmostEqual(s['mean_time_to_repair'], 40.0 - 12.0)

    def test_a_hidden_failure_taken_out_as_routine_counts_as_a_failure_repaired(self):
        # the arm lifts out a component that has failed unseen: a repair, not a routine replacement
        m = Metrics(C)
        m.observe(0.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])
        m.hidden_failure(5.0, 'b')
        m.observe(8.0, [T('a', 'x', 'c1'), T('b', 'x', '')])
        m.observe(9.0, [T('a', 'x', 'c1'), T('b', 'x', ''), T('s', 'x', 'c2')])
        s = m.summary()
        self.assertEqual((s['failures'], s['repairs'], s['routine_replacements']), (1, 1, 0))
        self.assertAlmostEqual(s['availability'], (5 * 1.0 + 4 * 0.5) / 9.0)

    def test_routine_replacement(self):
        m = Metrics(C)
        m.observe(0.0, [T('a', 'x', 'c1'), T('b', 'x', 'c2')])
        m.observe(5.0, [T('a', 'x', ''), T('b', 'x', 'c2')])                     # a worn one taken out
        m.observe(9.0, [T('a', 'x', ''), T('b', 'x', 'c2'), T('s', 'x', 'c1')])
        s = m.summary()
        self.assertEqual((s['failures'], s['repairs'], s['routine_replacements'], s['spares_used']), (0, 0, 1, 1))

    def test_lost_track_counts_objects_csr_does_not_account_for(self):
        m = Metrics(C)
        truth = [T('a', 'cylinder', 'c1', x=0.1, y=0.1), T('b', 'box', x=0.3, y=0.3), T('h', 'box', x=0.0, y=0.0,
                                                                                        held=True)]
        m.observe(0.0, truth, belief=[('cylinder', 0.105, 0.1), ('cylinder', 0.3, 0.3)])
        self.assertEqual(m.summary()['lost_track'], 1)     # the box at (0.3, 0.3): CSR thinks it a cylinder

    def test_csv_has_a_header_and_rows(self):
        m = Metrics(C)
        for t in range(0, 5):
            m.observe(float(t), [T('a', 'x', 'c1')])
        path = os.path.join(tempfile.mkdtemp(), 'metrics.csv')
        m.write_csv(path)
        with open(path) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 5)
        self.assertAlmostEqual(float(rows[-1]['availability']), 0.5)
        self.assertEqual(float(rows[-1]['elapsed']), 4.0)

    def test_the_time_series_streams_to_its_file_and_is_not_kept(self):
        # hours of snapshots at 10 Hz: a row a second goes to the file as it comes, none stays in memory
        path = os.path.join(tempfile.mkdtemp(), 'metrics.csv')
        m = Metrics(C, csv_path=path)
        for k in range(1000):
            m.observe(k * 0.1, [T('a', 'x', 'c1')])
        self.assertEqual(m.rows, [])
        m.write_csv(path)
        with open(path) as f:
            rows = list(csv.DictReader(f))
        self.assertEqual(len(rows), 101)   # 0, 1, ..., 99 s and the last, 99.9 s
        self.assertAlmostEqual(float(rows[-1]['elapsed']), 99.9)
        m.observe(100.5, [T('a', 'x', 'c1')])   # a snapshot after the end (the node stopping) changes no file
        with open(path) as f:
            self.assertEqual(len(list(csv.DictReader(f))), 101)


class TestLostTrack(unittest.TestCase):
    """lost_track (by a grid of cells) counts what the plain all-pairs test counts."""

    def test_against_all_pairs_on_random_scenes(self):
        rng = random.Random(3)
        for _ in range(500):
            d = rng.choice([0.01, 0.02, 0.05])
            objs = [T('o%d' % k, rng.choice('abc'), '', False, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3),
                      rng.random() < 0.1) for k in range(rng.randint(0, 40))]
            belief = [(o.type, o.x + rng.gauss(0, d), o.y + rng.gauss(0, d)) for o in objs if rng.random() < 0.8]
            belief += [(rng.choice('abc'), rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3)) for _ in range(5)]
            plain = sum(1 for o in objs if not o.held and not any(
                t == o.type and math.hypot(x - o.x, y - o.y) <= d for t, x, y in belief))
            self.assertEqual(lost_track(objs, belief, d), plain)

    def test_an_entry_just_within_the_distance_across_a_cell_border(self):
        # the object at the left edge of its cell, the entry in the next cell to the left
        o = T('b1', 'box', '', False, 0.0401, 0.0, False)
        self.assertEqual(lost_track([o], [('box', 0.0401 - 0.0199, 0.0)], 0.02), 0)
        self.assertEqual(lost_track([o], [('box', 0.0401 - 0.0201, 0.0)], 0.02), 1)
        self.assertEqual(lost_track([o], [('cylinder', 0.0401, 0.0)], 0.02), 1)   # another type


if __name__ == '__main__':
    unittest.main()
