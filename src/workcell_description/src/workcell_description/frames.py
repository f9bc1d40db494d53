"""The static frames and the workcell's marker geometry, computed from the description (no ROS).

The node scripts/workcell_publisher turns these into tf2 static transforms and rviz markers.
"""
import math


def quaternion_from_rpy(roll, pitch, yaw):
    """(x, y, z, w) of the rotation Rz(yaw) * Ry(pitch) * Rx(roll), as URDF and tf define rpy."""
    cr, sr = math.cos(roll / 2.0), math.sin(roll / 2.0)
    cp, sp = math.cos(pitch / 2.0), math.sin(pitch / 2.0)
    cy, sy = math.cos(yaw / 2.0), math.sin(yaw / 2.0)
    return (sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


class Frame(object):
    """A static transform: child's pose in parent, translation (m) and quaternion (x, y, z, w)."""

    def __init__(self, parent, child, xyz, quaternion):
        self.parent = parent
        self.child = child
        self.xyz = tuple(xyz)
        self.quaternion = tuple(quaternion)


def static_frames(workcell, camera):
    """The static frames of the workcell: table -> base_link, workcell, camera, and each compartment."""
    frames = [
        Frame('table', 'base_link', (workcell.base_x, workcell.base_y, 0.0),
              quaternion_from_rpy(0.0, 0.0, math.radians(workcell.base_theta))),
        Frame('table', 'workcell', (workcell.x, workcell.y, 0.0),
              quaternion_from_rpy(0.0, 0.0, math.radians(workcell.theta))),
        Frame('table', 'camera', (camera.x, camera.y, camera.z),
              quaternion_from_rpy(camera.roll, camera.pitch, camera.yaw)),
    ]
    for c in workcell.compartments:
        frames.append(Frame('table', c.id, (c.x, c.y, 0.0),
                            quaternion_from_rpy(0.0, 0.0, math.radians(workcell.theta))))
    return frames


class Box(object):
    """An axis-aligned box in a frame: centre, size, an RGBA colour and a namespace for rviz."""

    def __init__(self, ns, frame, centre, size, rgba):
        self.ns = ns
        self.frame = frame
        self.centre = tuple(centre)
        self.size = tuple(size)
        self.rgba = tuple(rgba)


WALL_THICKNESS_MIN = 0.002


def workcell_boxes(workcell):
    """The bin floor, its walls (in the workcell frame) and the areas (in the table frame) as boxes."""
    boxes = []
    depth = workcell.depth
    length_x, length_y = workcell.cols * workcell.pitch_x, workcell.rows * workcell.pitch_y
    wall_x = max(workcell.pitch_x - workcell.size_x, WALL_THICKNESS_MIN)
    wall_y = max(workcell.pitch_y - workcell.size_y, WALL_THICKNESS_MIN)
    grey = (0.6, 0.6, 0.65, 1.0)
    boxes.append(Box('bin_floor', 'workcell', (0.0, 0.0, -0.001), (length_x, length_y, 0.002), (0.3, 0.3, 0.35, 1.0)))
    # walls between and around the compartments: cols+1 walls along y, rows+1 along x
    for i in range(workcell.cols + 1):
        u = -length_x / 2.0 + i * workcell.pitch_x
        boxes.append(Box('bin_walls', 'workcell', (u, 0.0, depth / 2.0), (wall_x, length_y + wall_y, depth), grey))
    for j in range(workcell.rows + 1):
        v = -length_y / 2.0 + j * workcell.pitch_y
        boxes.append(Box('bin_walls', 'workcell', (0.0, v, depth / 2.0), (length_x + wall_x, wall_y, depth), grey))
    colours = {'staging': (0.2, 0.7, 0.3, 0.5), 'scrap': (0.8, 0.2, 0.2, 0.5), 'store': (0.2, 0.4, 0.8, 0.5)}
    for name, area in sorted(workcell.areas.items()):
        boxes.append(Box('area_' + name, 'table', (area.x, area.y, 0.0005), (area.size_x, area.size_y, 0.001),
                         colours.get(name, (0.5, 0.5, 0.5, 0.5))))
    return boxes


def compartment_labels(workcell):
    """(compartment id, x, y, text) for a text marker over each compartment: its id and its label."""
    return [(c.id, c.x, c.y, '%s\n%s' % (c.id.replace('compartment-', ''), ' '.join(c.accepts)))
            for c in workcell.compartments]
