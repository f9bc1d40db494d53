#!/usr/bin/python3
"""arm_sim's real-time factor as a node: real_time_factor 0 (as fast as it can), the default
scenario, the arm kept moving between two poses; plant seconds per wall second, and the /clock rate."""
import json
import os
import subprocess
import sys
import time

from runs import free_port


def main(out):
    port = free_port()
    os.environ['ROS_MASTER_URI'] = 'http://127.0.0.1:%d' % port
    procs = [subprocess.Popen(['roscore', '-p', str(port)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        import rosgraph
        while not rosgraph.is_master_online():
            time.sleep(0.1)
        subprocess.run(['rosparam', 'set', '/use_sim_time', 'true'], check=True)
        scenario = os.path.join(os.path.dirname(__file__), '..', '..', 'src', 'workcell_description', 'config',
                                'scenarios', 'default.yaml')
        procs.append(subprocess.Popen(['rosrun', 'workcell_sim', 'arm_sim', '_real_time_factor:=0.0',
                                       '_scenario_file:=' + os.path.abspath(scenario)],
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        import rospy
        from rosgraph_msgs.msg import Clock
        from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint
        from workcell_msgs.msg import ArmStatus
        rospy.init_node('bench_arm_sim')
        n = {'clock': 0, 'last': 0.0, 'moving': False}
        rospy.Subscriber('/clock', Clock, lambda m: (n.__setitem__('clock', n['clock'] + 1),
                                                      n.__setitem__('last', m.clock.to_sec())))
        rospy.Subscriber('/arm/status', ArmStatus, lambda m: n.__setitem__('moving', m.moving))
        traj = rospy.Publisher('/arm/trajectory', JointTrajectory, queue_size=1)
        names = ['base_joint', 'shoulder_joint', 'elbow_joint', 'wrist_pitch_joint', 'wrist_roll_joint']
        poses = [[-0.6, 0.9, -1.2, -1.0, 0.0], [0.6, 0.9, -1.2, -1.0, 0.5]]
        deadline = time.time() + 20
        while n['clock'] == 0 and time.time() < deadline:
            time.sleep(0.1)
        k = 0
        w0, t0, c0 = time.time(), n['last'], n['clock']
        moving_samples = samples = 0
        while time.time() - w0 < 5.0:
            if not n['moving']:
                # one long back-and-forth trajectory keeps the arm moving between messages
                traj.publish(JointTrajectory(joint_names=names,
                                             points=[JointTrajectoryPoint(positions=poses[i % 2]) for i in range(400)]))
                k += 1
            moving_samples += 1 if n['moving'] else 0
            samples += 1
            time.sleep(0.01)
        wall = time.time() - w0
        row = {'plant_s_per_wall_s': (n['last'] - t0) / wall, 'clock_msgs_per_s': (n['clock'] - c0) / wall,
               'trajectories': k, 'moving_fraction': moving_samples / float(samples)}
        print('%-28s %10s %16s %14s' % ('arm_sim (rtf 0, arm moving)', 'x real', '/clock msgs/s', 'moving share'))
        print('%-28s %10.0f %16.0f %14.2f' % ('', row['plant_s_per_wall_s'], row['clock_msgs_per_s'],
                                              row['moving_fraction']))
        with open(out, 'w') as f:
            json.dump({'arm_sim_node': row}, f, indent=2)
        print('written %s' % out)
    finally:
        for p in reversed(procs):
            p.terminate()
            p.wait()


if __name__ == '__main__':
    main(sys.argv[1] if len(sys.argv) > 1 else 'bench_arm_sim.json')
