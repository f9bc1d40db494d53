#!/usr/bin/python3
"""Part of scripts/demo: prints the scenario's workcell as the loaders read it and, with --live, what
the running description nodes publish (tf frames, markers, joints)."""
import argparse
import sys

from workcell_description import config


def print_scenario(path):
    sc = config.load_scenario(path)
    wc = sc.workcell
    print('Scenario %s: %s' % (sc.name, sc.description))
    print('  files: %s, %s' % (sc.component_types_file, sc.workcell_file))
    print('  seed %d, duration %.0f s of ROS time' % (sc.seed, sc.duration))
    print('  component types:')
    for t in sc.component_types.values():
        print('    %-9s %-8s size %-22s MTTF %6.0f s (%s%s), replace after %.0f s' % (
            t.name, t.shape.value, ' x '.join('%.3f' % v for v in t.size), t.mttf, t.distribution,
            ', k=%.1f' % t.weibull_shape if t.distribution == 'weibull' else '', t.replace_after))
    print('  workcell: %d x %d bin at (%.3f, %.3f), pitch %.3f m; arm reach %.2f to %.2f m' % (
        wc.rows, wc.cols, wc.x, wc.y, wc.pitch_x, wc.reach_min, wc.reach_max))
    inside = dict((o.compartment, o.id) for o in sc.initial_objects if o.compartment)
    for row in range(1, wc.rows + 1):
        cells = []
        for col in range(1, wc.cols + 1):
            c = wc.compartment('compartment-%d-%d' % (row, col))
            cells.append('%-26s' % ('%s<%s>' % (inside.get(c.id, '(empty)'), ','.join(a[:3] for a in c.accepts))))
        print('    row %d: %s' % (row, ' '.join(cells)))
    spares = [o for o in sc.initial_objects if not o.compartment]
    print('  on the table: %s' % ', '.join('%s at (%.3f, %.3f)' % (o.id, o.x, o.y) for o in spares))
    print('  spare supply: %.4f per s into the %s area; scripted events: %s' % (
        sc.spare_rate, sc.spare_area, ', '.join('%s %s at %.0f s' % (e.action, e.object or e.type, e.t)
                                                  for e in sc.events)))


def print_live():
    import rospy
    import tf2_ros
    from sensor_msgs.msg import JointState
    from visualization_msgs.msg import MarkerArray
    rospy.init_node('demo_description', anonymous=True)
    buf = tf2_ros.Buffer()
    tf2_ros.TransformListener(buf)
    markers = rospy.wait_for_message('/workcell/markers', MarkerArray, timeout=20.0)
    joints = rospy.wait_for_message('/joint_states', JointState, timeout=20.0)
    print('Live: /workcell/markers has %d markers; /joint_states names %s' % (len(markers.markers),
                                                                              ', '.join(joints.name)))
    for child in ('base_link', 'workcell', 'camera', 'tool_link'):
        t = buf.lookup_transform('table', child, rospy.Time(0), rospy.Duration(10.0)).transform.translation
        print('  tf table -> %-10s (%.3f, %.3f, %.3f)' % (child, t.x, t.y, t.z))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('scenario')
    parser.add_argument('--live', action='store_true', help='report what the running nodes publish')
    args = parser.parse_args()
    try:
        if args.live:
            print_live()
        else:
            print_scenario(args.scenario)
    except config.ConfigError as e:
        print('demo: %s' % e, file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
