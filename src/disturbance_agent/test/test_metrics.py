"""Ground-truth metrics from synthetic sequences of snapshots (no ROS)."""
import csv
import os
import tempfile
import unittest

from disturbance_agent.metrics import Metrics, TruthObject as T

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


if __name__ == '__main__':
    unittest.main()
