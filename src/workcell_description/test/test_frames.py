"""Static frames and workcell marker geometry computed from the shipped description (no ROS)."""
import math
import os
import unittest

from workcell_description import config, frames

CONFIG = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'config'))


def rotate(q, v):
    """Rotate vector v by unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    # v' = v + 2w (q x v) + 2 q x (q x v)
    qv = (x, y, z)

    def cross(a, b):
        return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])
    t = tuple(2.0 * c for c in cross(qv, v))
    u = cross(qv, t)
    return tuple(v[i] + w * t[i] + u[i] for i in range(3))


class TestFrames(unittest.TestCase):

    def setUp(self):
        types = config.load_component_types(os.path.join(CONFIG, 'component_types.yaml'))
        self.wc = config.load_workcell(os.path.join(CONFIG, 'workcell.yaml'), types)
        self.cam = config.load_camera(os.path.join(CONFIG, 'camera.yaml'))
        self.frames = dict((f.child, f) for f in frames.static_frames(self.wc, self.cam))

    def test_frames_exist_with_table_as_root(self):
        for child in ('base_link', 'workcell', 'camera', 'compartment-2-2'):
            self.assertIn(child, self.frames)
            self.assertEqual(self.frames[child].parent, 'table')

    def test_workcell_frame_is_bin_centre(self):
        self.assertEqual(self.frames['workcell'].xyz, (0.24, 0.0, 0.0))

    def test_camera_looks_straight_down_with_image_right_along_minus_y(self):
        q = self.frames['camera'].quaternion
        self.assertAlmostEqual(sum(c * c for c in q), 1.0)
        z = rotate(q, (0.0, 0.0, 1.0))
        x = rotate(q, (1.0, 0.0, 0.0))
        y = rotate(q, (0.0, 1.0, 0.0))
        for got, want in ((z, (0, 0, -1)), (x, (0, -1, 0)), (y, (-1, 0, 0))):
            for a, b in zip(got, want):
                self.assertAlmostEqual(a, b)

    def test_quaternion_from_rpy_matches_yaw(self):
        q = frames.quaternion_from_rpy(0.0, 0.0, math.pi / 2)
        self.assertAlmostEqual(q[2], math.sin(math.pi / 4))
        self.assertAlmostEqual(q[3], math.cos(math.pi / 4))

    def test_boxes_cover_floor_walls_and_areas(self):
        boxes = frames.workcell_boxes(self.wc)
        walls = [b for b in boxes if b.ns == 'bin_walls']
        self.assertEqual(len(walls), (self.wc.rows + 1) + (self.wc.cols + 1))
        self.assertEqual(sorted(b.ns for b in boxes if b.ns.startswith('area_')), ['area_scrap', 'area_staging', 'area_store'])
        floor = [b for b in boxes if b.ns == 'bin_floor'][0]
        self.assertAlmostEqual(floor.size[0], 0.18)

    def test_compartment_labels_name_accepted_types(self):
        labels = dict((cid, text) for cid, _, _, text in frames.compartment_labels(self.wc))
        self.assertIn('cylinder box', labels['compartment-1-2'])


if __name__ == '__main__':
    unittest.main()
