// arm_sim: the hardware stand-in. A thin node over workcell_sim::Plant: it steps the plant on its own
// clock, converts messages and serves the /sim/ ground-truth services. See README.md for the interface.
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <workcell_msgs/ArmStatus.h>
#include <workcell_msgs/MoveObject.h>
#include <workcell_msgs/ObjectCommand.h>
#include <workcell_msgs/SimState.h>
#include <workcell_msgs/SpawnObject.h>
#include <workcell_msgs/WorkcellHealth.h>

#include <ros/callback_queue.h>
#include <ros/master.h>
#include <ros/package.h>

#include "workcell_sim/lockstep.h"
#include "workcell_sim/plant.h"
#include "workcell_sim/start_gate.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

namespace
{
/** @brief Every parameter of arm_sim (private namespace), with its default. */
struct ArmSimParams
{
  std::string urdf_file;
  std::string component_types_file;
  std::string workcell_file;
  std::string scenario_file;      // optional: its initial objects are spawned at start
  double step = 0.005;            // s of plant time per step
  double real_time_factor = 1.0;  // with use_sim_time: plant seconds per wall second; 0 = as fast as possible
  double joint_state_rate = 25.0;  // Hz of plant time: /joint_states, the arm's feedback to TLRPS
  double display_rate = 30.0;      // Hz of wall time, at most: ~display_joint_states (robot_state_publisher's
                                   // input, for rviz): far faster than real time the feedback rate would drown it
  double objects_rate = 2.0;       // Hz of plant time, and at once whenever an object is taken, put or changed
  double health_rate = 1.0;
  double clock_period = 0.005;    // s of wall time between /clock messages, at most: each goes to every node,
                                  // and costs a rospy node a tenth of a core at 2 ms (what TLRPS and CSR do
                                  // is driven by messages, not by the clock)
  double hold = 0.0;              // s of wall time to hold the plant at t = 0 at least (then the start gate)
  // the start gate: after hold, the plant stays at t = 0 until each NODE:TOPIC listed here is up (the
  // node subscribes the topic), for wait_timeout wall seconds at most ("": no gate; start_gate.h)
  std::string wait_for;
  double wait_timeout = 120.0;
  // lockstep: once the arm comes to rest (a motion or the fingers done, or stopped at contact) the
  // plant's clock goes at real time (1 x) until the controller's next trajectory or gripper command, for
  // at most this many wall seconds (0: never). What the controller computes and the round trip of its
  // messages between two motions then cost the plant the milliseconds they take, not those
  // milliseconds times the real-time factor (at 100 x a 3 ms round trip was 0.3 s of plant time, and
  // on a busy machine twice that): the plant's figures do not depend on the machine's load.
  double lockstep = 0.1;
  // after arm/idle (the controller commands nothing more until its next task), the real-time pace
  // lasts this many wall seconds at most: enough for a next task sent at once (CSR answers a report in
  // 1 to 3 ms through ROS, p99), and a task that does not come costs this, not the whole ~lockstep
  double lockstep_idle = 0.02;
  // the plant's state, written at every change and every state_period s of wall time, from which a
  // respawned arm_sim of the same launch (the same /run_id and files) carries on ("": none kept)
  std::string state_file;
  double state_period = 0.5;
};

ArmSimParams loadParams(const ros::NodeHandle& pnh)
{
  ArmSimParams p;
  const std::string desc = ros::package::getPath("workcell_description");
  pnh.param("urdf_file", p.urdf_file, desc + "/urdf/alpha1.urdf");
  pnh.param("component_types_file", p.component_types_file, desc + "/config/component_types.yaml");
  pnh.param("workcell_file", p.workcell_file, desc + "/config/workcell.yaml");
  pnh.param("scenario_file", p.scenario_file, std::string());
  pnh.param("step", p.step, p.step);
  pnh.param("real_time_factor", p.real_time_factor, p.real_time_factor);
  pnh.param("joint_state_rate", p.joint_state_rate, p.joint_state_rate);
  pnh.param("objects_rate", p.objects_rate, p.objects_rate);
  pnh.param("display_rate", p.display_rate, p.display_rate);
  pnh.param("health_rate", p.health_rate, p.health_rate);
  pnh.param("clock_period", p.clock_period, p.clock_period);
  pnh.param("hold", p.hold, p.hold);
  pnh.param("wait_for", p.wait_for, p.wait_for);
  pnh.param("wait_timeout", p.wait_timeout, p.wait_timeout);
  pnh.param("lockstep", p.lockstep, p.lockstep);
  pnh.param("lockstep_idle", p.lockstep_idle, p.lockstep_idle);
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  p.state_file = (ros_home ? std::string(ros_home) : std::string(home ? home : ".") + "/.ros") + "/arm_sim_state";
  pnh.param("state_file", p.state_file, p.state_file);
  pnh.param("state_period", p.state_period, p.state_period);
  return p;
}

class ArmSim
{
public:
  ArmSim(ros::NodeHandle& nh, const ArmSimParams& params, std::unique_ptr<workcell_sim::Plant> plant,
         bool own_clock)
    : params_(params), plant_(std::move(plant)), own_clock_(own_clock)
  {
    key_ = stateKey();
    awaited_ = workcell_sim::parseAwaited(params_.wait_for);   // std::invalid_argument: main says which
    lockstep_ = workcell_sim::Lockstep(params_.lockstep);
    names_ = plant_->model().jointNames();
    joints_pub_ = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
    display_pub_ = ros::NodeHandle("~").advertise<sensor_msgs::JointState>("display_joint_states", 1);
    status_pub_ = nh.advertise<workcell_msgs::ArmStatus>("arm/status", 10, true);
    health_pub_ = nh.advertise<workcell_msgs::WorkcellHealth>("workcell/health", 10, true);
    objects_pub_ = nh.advertise<workcell_msgs::SimState>("sim/objects", 10, true);
    if (own_clock_)
      clock_pub_ = nh.advertise<rosgraph_msgs::Clock>("/clock", 10);
    traj_sub_ = nh.subscribe("arm/trajectory", 10, &ArmSim::onTrajectory, this, ros::TransportHints().tcpNoDelay());
    gripper_sub_ = nh.subscribe("arm/gripper", 10, &ArmSim::onGripper, this, ros::TransportHints().tcpNoDelay());
    idle_sub_ = nh.subscribe("arm/idle", 10, &ArmSim::onIdle, this, ros::TransportHints().tcpNoDelay());
    services_.push_back(nh.advertiseService("sim/spawn", &ArmSim::onSpawn, this));
    services_.push_back(nh.advertiseService("sim/move", &ArmSim::onMove, this));
    services_.push_back(nh.advertiseService("sim/remove", &ArmSim::onRemove, this));
    services_.push_back(nh.advertiseService("sim/break", &ArmSim::onBreak, this));
  }

  /** @brief Step the plant and publish, until shutdown. */
  void run()
  {
    const double dt = params_.step;
    // hold the plant at its start while the rest of the system connects (like a simulator started paused)
    const ros::WallTime held_at = ros::WallTime::now();
    const ros::WallTime hold_until = held_at + ros::WallDuration(carried_on_ ? 0.0 : params_.hold);
    const ros::WallTime wait_until = hold_until + ros::WallDuration(params_.wait_timeout);
    // a respawned arm_sim carries on at once: the others are up, and its clock must not stand still
    std::vector<workcell_sim::Awaited> waiting = carried_on_ ? std::vector<workcell_sim::Awaited>() : awaited_;
    ros::WallTime next_check = held_at;
    while (ros::ok())
    {
      const ros::WallTime wall = ros::WallTime::now();
      if (!waiting.empty() && wall >= next_check)
      {
        waiting = workcell_sim::notUp(waiting, subscribers());
        next_check = wall + ros::WallDuration(0.1);
      }
      if (wall >= hold_until && waiting.empty())
      {
        if (!awaited_.empty() && !carried_on_)
          ROS_INFO("arm_sim: every node waited for is up after %.1f s of wall time: the plant's clock starts",
                   (wall - held_at).toSec());
        break;
      }
      if (wall >= wait_until)
      {
        ROS_WARN("arm_sim: the plant's clock starts after %.0f s of wall time (~wait_timeout) without %s",
                 (wall - held_at).toSec(), workcell_sim::describe(waiting).c_str());
        break;
      }
      ros::getGlobalCallbackQueue()->callAvailable();
      if (own_clock_)
      {
        rosgraph_msgs::Clock c;
        c.clock = stamp();
        clock_pub_.publish(c);
      }
      publishObjects();
      ros::WallDuration(0.05).sleep();
    }
    ros::WallTime wall_start = ros::WallTime::now();
    double plant_start = plant_->time();
    double next_joints = 0.0, next_objects = 0.0, next_health = 0.0;
    publishAll();
    while (ros::ok())
    {
      ros::getGlobalCallbackQueue()->callAvailable();
      plant_->step(dt);
      const double t = plant_->time();
      // /clock at most once per wall millisecond: far faster than real time every rospy node with
      // use_sim_time would otherwise receive tens of thousands of messages a second
      const ros::WallTime wall = ros::WallTime::now();
      if (own_clock_ && (wall - last_clock_).toSec() >= params_.clock_period)
      {
        rosgraph_msgs::Clock c;
        c.clock = stamp();
        clock_pub_.publish(c);
        last_clock_ = wall;
      }
      if (t >= next_joints)
      {
        publishJoints();
        next_joints = std::max(next_joints + 1.0 / params_.joint_state_rate, t);  // no drift, no bursts
      }
      if (t >= next_objects || changed_)
      {
        changed_ = false;
        publishObjects();
        next_objects = std::max(next_objects + 1.0 / params_.objects_rate, t);
      }
      const auto health = plant_->health();
      if (t >= next_health || health != last_health_)
      {
        publishHealth(health);
        if (t >= next_health)
          next_health = std::max(next_health + 1.0 / params_.health_rate, t);
      }
      const bool was_moving = last_status_.moving;
      if (was_moving && !(plant_->moving() || plant_->fingersMoving()))
        publishJoints();   // where it came to rest, before the status that says so: the controller acts on both
      publishStatusIfChanged();
      if (lockstep_.step(wall.toSec(), t, was_moving, last_status_.moving))
      {
        wall_start = wall;   // a change of pace starts its own reckoning
        plant_start = t;
      }
      if (!params_.state_file.empty() && (dirty_ || (wall - last_save_).toSec() >= params_.state_period))
        saveState(wall);
      // pace: real time without sim time; real_time_factor x real time with it (0: no pacing)
      const double factor = own_clock_ ? lockstep_.factor(params_.real_time_factor) : 1.0;
      if (factor > 0.0)
      {
        const ros::WallTime due = wall_start + ros::WallDuration((t - plant_start) / factor);
        const ros::WallTime now = ros::WallTime::now();
        if (due > now && lockstep_.active())
        {
          // at real time, waiting for the controller: its command ends the wait when it comes, not at
          // the end of the step (5 ms of wall time), so the plant goes on at full pace at once; other
          // callbacks (its own /clock among them) are served and the wait goes on
          ros::WallTime w = now;
          while (w < due && lockstep_.awaiting(w.toSec()) && ros::ok())
          {
            ros::getGlobalCallbackQueue()->callAvailable(due - w);
            w = ros::WallTime::now();
          }
        }
        else if (due > now)
          (due - now).sleep();
        else if ((now - due).toSec() > 1.0)
        {
          // fell behind by more than a second: do not try to catch up in a burst
          wall_start = now;
          plant_start = t;
        }
      }
    }
    if (lockstep_.waits() > 0)
      std::fprintf(stderr, "arm_sim: the arm came to rest %lu times, %lu of them answered by the controller within "
                   "~lockstep (%.3f s), %lu cut to ~lockstep_idle (%.3f s) by arm/idle; the plant went at real "
                   "time for %.1f s of its %.1f s (%.1f s of wall time)\n",
                   static_cast<unsigned long>(lockstep_.waits()), static_cast<unsigned long>(lockstep_.answered()),
                   params_.lockstep, static_cast<unsigned long>(lockstep_.idles()), params_.lockstep_idle,
                   lockstep_.plantSeconds(), plant_->time(), lockstep_.wallSeconds());
  }

  /** @brief Carry on from the state file if the last arm_sim of this launch left one (a respawn). */
  void carryOn()
  {
    if (params_.state_file.empty())
      return;
    std::ifstream in(params_.state_file);
    if (!in)
      return;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try
    {
      workcell_sim::SavedState saved;
      if (!workcell_sim::savedStateFromText(text, key_, &saved))
      {
        ROS_INFO("arm_sim: %s is not this launch's: the scenario's world", params_.state_file.c_str());
        return;
      }
      const double now = ros::WallTime::now().toSec();
      const double away = std::max(0.0, now - saved.saved_wall);
      // the clock goes on from where it would be had the plant not stopped: never back
      saved.plant.time = workcell_sim::carriedOnTime(saved, now, own_clock_ ? params_.real_time_factor : 0.0);
      plant_->restore(saved.plant);
      trajectories_ = static_cast<std::uint32_t>(saved.trajectories);
      gripper_commands_ = static_cast<std::uint32_t>(saved.gripper_commands);
      carried_on_ = true;
      ROS_WARN("arm_sim: carried on from %s, written %.1f s of wall time ago: %zu objects, %s in the hand, the "
               "clock at %.3f s (the arm stands where it was; a motion under way was lost)",
               params_.state_file.c_str(), away, plant_->objects().size(),
               plant_->held().empty() ? "nothing" : plant_->held().c_str(), plant_->time());
    }
    catch (const workcell_sim::PlantError& e)
    {
      ROS_ERROR("arm_sim: cannot carry on from %s (%s): the scenario's world", params_.state_file.c_str(), e.what());
    }
  }

private:
  /** @brief Each topic's subscribing nodes, from the master (none known if it does not answer). */
  static std::map<std::string, std::set<std::string>> subscribers()
  {
    std::map<std::string, std::set<std::string>> out;
    XmlRpc::XmlRpcValue request, response, payload;
    request[0] = ros::this_node::getName();
    if (!ros::master::execute("getSystemState", request, response, payload, false) ||
        payload.getType() != XmlRpc::XmlRpcValue::TypeArray || payload.size() < 2)
      return out;
    XmlRpc::XmlRpcValue& subs = payload[1];
    for (int i = 0; i < subs.size(); ++i)
    {
      XmlRpc::XmlRpcValue& entry = subs[i];
      if (entry.getType() != XmlRpc::XmlRpcValue::TypeArray || entry.size() < 2)
        continue;
      auto& nodes = out[static_cast<std::string>(entry[0])];
      for (int j = 0; j < entry[1].size(); ++j)
        nodes.insert(static_cast<std::string>(entry[1][j]));
    }
    return out;
  }

  std::string stateKey() const
  {
    std::string run_id;
    ros::param::get("/run_id", run_id);
    return run_id + " " + params_.scenario_file + " " + params_.workcell_file + " " + params_.component_types_file;
  }

  void saveState(const ros::WallTime& wall)
  {
    dirty_ = false;
    last_save_ = wall;
    const std::string tmp = params_.state_file + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      workcell_sim::SavedState state;
      state.key = key_;
      state.saved_wall = wall.toSec();
      state.trajectories = trajectories_;
      state.gripper_commands = gripper_commands_;
      state.plant = plant_->snapshot();
      out << workcell_sim::savedStateToText(state);
      if (!out)
      {
        ROS_ERROR_THROTTLE(10.0, "arm_sim: cannot write %s", tmp.c_str());
        return;
      }
    }
    if (std::rename(tmp.c_str(), params_.state_file.c_str()) != 0)
      ROS_ERROR_THROTTLE(10.0, "arm_sim: cannot write %s", params_.state_file.c_str());
  }

  ros::Time stamp() const
  {
    return own_clock_ ? ros::Time(start_offset_ + plant_->time()) : ros::Time::now();
  }

  /** @brief The controller commands nothing more until its next task: the lockstep ends soon. */
  void onIdle(const std_msgs::Empty&)
  {
    lockstep_.idle(ros::WallTime::now().toSec(), params_.lockstep_idle);
  }

  void onTrajectory(const trajectory_msgs::JointTrajectory& msg)
  {
    ++trajectories_;
    dirty_ = true;
    lockstep_.commanded();   // the controller has answered: full speed again
    if (msg.points.empty())
    {
      // as ros_control's trajectory controllers do: an empty trajectory stops the arm where it is
      plant_->stop();
      return;
    }
    const auto& axes = plant_->model().axes();
    std::vector<int> index;
    for (const auto& a : axes)
    {
      const auto it = std::find(msg.joint_names.begin(), msg.joint_names.end(), a.name);
      if (it == msg.joint_names.end())
      {
        ROS_ERROR("arm_sim: trajectory ignored: it does not name joint %s", a.name.c_str());
        return;
      }
      index.push_back(static_cast<int>(it - msg.joint_names.begin()));
    }
    std::vector<workcell_sim::TrajectoryPoint> points;
    for (std::size_t i = 0; i < msg.points.size(); ++i)
    {
      const auto& p = msg.points[i];
      if (p.positions.size() != msg.joint_names.size())
      {
        ROS_ERROR("arm_sim: trajectory ignored: point %zu has %zu positions for %zu joints", i, p.positions.size(),
                  msg.joint_names.size());
        return;
      }
      workcell_sim::TrajectoryPoint tp;
      for (int k : index)
        tp.q.push_back(p.positions[k]);
      tp.time = p.time_from_start.toSec();
      points.push_back(tp);
    }
    try
    {
      plant_->followTrajectory(points);
    }
    catch (const workcell_sim::PlantError& e)
    {
      ROS_ERROR("arm_sim: trajectory ignored: %s", e.what());
    }
  }

  void onGripper(const std_msgs::Float64& msg)
  {
    dirty_ = true;
    lockstep_.commanded();
    if (!std::isfinite(msg.data))
    {
      ROS_ERROR("arm_sim: gripper command ignored: the opening is not finite");
      ++gripper_commands_;
      return;
    }
    ++gripper_commands_;
    plant_->setGripper(msg.data);
  }

  // Each /sim/ service: do it on the plant; a PlantError is refused with its reason and changes nothing.
  template <typename Res, typename Do>
  bool serve(Res& res, const std::string& verb, Do&& action)
  {
    try
    {
      res.detail = action();
      res.ok = true;
      changed_ = true;
      dirty_ = true;
      ROS_INFO("arm_sim: %s", res.detail.c_str());
    }
    catch (const workcell_sim::PlantError& e)
    {
      res.ok = false;
      res.detail = verb + " refused: " + e.what();
      ROS_ERROR("arm_sim: %s", res.detail.c_str());
    }
    return true;
  }

  bool onSpawn(workcell_msgs::SpawnObject::Request& req, workcell_msgs::SpawnObject::Response& res)
  {
    return serve(res, "spawn", [&] {
      res.id = plant_->addObject(req.type, req.x, req.y, req.theta);
      return "spawned " + res.id;
    });
  }

  bool onMove(workcell_msgs::MoveObject::Request& req, workcell_msgs::MoveObject::Response& res)
  {
    return serve(res, "move", [&] {
      plant_->moveObject(req.id, req.x, req.y, req.theta);
      return "moved " + req.id;
    });
  }

  bool onRemove(workcell_msgs::ObjectCommand::Request& req, workcell_msgs::ObjectCommand::Response& res)
  {
    return serve(res, "remove", [&] {
      plant_->removeObject(req.id);
      return "removed " + req.id;
    });
  }

  bool onBreak(workcell_msgs::ObjectCommand::Request& req, workcell_msgs::ObjectCommand::Response& res)
  {
    return serve(res, "break", [&] {
      plant_->breakObject(req.id);
      return "broke " + req.id;
    });
  }

  void publishAll()
  {
    publishJoints();
    publishObjects();
    publishHealth(plant_->health());
    publishStatusIfChanged(true);
  }

  void publishJoints()
  {
    sensor_msgs::JointState js;
    js.header.stamp = stamp();
    js.name = names_;
    js.position = plant_->model().jointPositions(plant_->arm());
    joints_pub_.publish(js);
    const ros::WallTime wall = ros::WallTime::now();
    if (params_.display_rate > 0.0 && (wall - last_display_).toSec() >= 1.0 / params_.display_rate)
    {
      display_pub_.publish(js);
      last_display_ = wall;
    }
  }

  void publishObjects()
  {
    workcell_msgs::SimState s;
    s.header.stamp = stamp();
    s.header.frame_id = "table";
    for (const auto& kv : plant_->objects())
    {
      workcell_msgs::SimObject o;
      o.id = kv.second.id;
      o.type = kv.second.type;
      o.x = kv.second.position.x();
      o.y = kv.second.position.y();
      o.z = kv.second.position.z();
      o.theta = kv.second.theta;
      o.held = kv.second.held;
      o.failed = kv.second.failed;
      o.compartment = kv.second.compartment;
      o.installed_at = kv.second.compartment.empty() ? 0.0 : start_offset_ + kv.second.installed_at;
      s.objects.push_back(o);
    }
    objects_pub_.publish(s);
  }

  void publishHealth(const std::vector<std::pair<std::string, bool>>& health)
  {
    workcell_msgs::WorkcellHealth h;
    h.header.stamp = stamp();
    for (const auto& c : health)
    {
      h.compartments.push_back(c.first);
      h.operating.push_back(c.second);
    }
    health_pub_.publish(h);
    last_health_ = health;
  }

  void publishStatusIfChanged(bool force = false)
  {
    workcell_msgs::ArmStatus s;
    s.moving = plant_->moving() || plant_->fingersMoving();
    s.gripper_closed = plant_->gripperClosed();
    s.force_switch = plant_->forceSwitch();
    s.stopped_by = plant_->stoppedBy().object;
    s.stopped_link = plant_->stoppedBy().link;
    s.trajectories = trajectories_;
    s.gripper_commands = gripper_commands_;
    if (!force && s.moving == last_status_.moving && s.gripper_closed == last_status_.gripper_closed &&
        s.force_switch == last_status_.force_switch && s.stopped_by == last_status_.stopped_by &&
        s.stopped_link == last_status_.stopped_link && s.trajectories == last_status_.trajectories &&
        s.gripper_commands == last_status_.gripper_commands)
      return;
    if (s.force_switch != last_status_.force_switch || s.moving != last_status_.moving)
      changed_ = true;  // an object was picked up or put down
      dirty_ = true;
    s.header.stamp = stamp();
    status_pub_.publish(s);
    last_status_ = s;
    if (!s.stopped_by.empty() && s.stopped_by != last_reported_stop_)
      ROS_WARN("arm_sim: the arm stopped: %s ran into %s", s.stopped_link.c_str(), s.stopped_by.c_str());
    last_reported_stop_ = s.stopped_by;
  }

  ArmSimParams params_;
  std::unique_ptr<workcell_sim::Plant> plant_;
  bool own_clock_;
  double start_offset_ = 0.0;
  ros::WallTime last_clock_;
  ros::WallTime last_display_;
  std::vector<std::string> names_;
  ros::Publisher joints_pub_, display_pub_, status_pub_, health_pub_, objects_pub_, clock_pub_;
  ros::Subscriber idle_sub_, traj_sub_, gripper_sub_;
  std::vector<ros::ServiceServer> services_;
  std::vector<std::pair<std::string, bool>> last_health_;
  workcell_msgs::ArmStatus last_status_;
  std::string last_reported_stop_;
  std::uint32_t trajectories_ = 0;      // received, for /arm/status
  std::uint32_t gripper_commands_ = 0;
  bool changed_ = true;  // the ground truth changed: publish it now rather than at the next tick
  bool dirty_ = true;    // the plant changed since the state file was written
  bool carried_on_ = false;
  std::vector<workcell_sim::Awaited> awaited_;   // ~wait_for
  workcell_sim::Lockstep lockstep_{ 0.0 };   // (its limit set from ~lockstep in the constructor)
  ros::WallTime last_save_;
  std::string key_;      // this launch's key in the state file
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "arm_sim");
  ros::NodeHandle nh, pnh("~");
  const ArmSimParams params = loadParams(pnh);
  std::unique_ptr<workcell_sim::Plant> plant;
  try
  {
    const auto arm = workcell_sim::ArmModel::fromFile(params.urdf_file);
    workcell_description::ComponentTypes types;
    workcell_description::Workcell workcell;
    std::vector<workcell_description::ScenarioObject> initial;
    if (!params.scenario_file.empty())
    {
      const auto scenario = workcell_description::loadScenario(params.scenario_file);
      types = scenario.component_types;
      workcell = scenario.workcell;
      initial = scenario.initial_objects;
    }
    else
    {
      types = workcell_description::loadComponentTypes(params.component_types_file);
      workcell = workcell_description::loadWorkcell(params.workcell_file, types);
    }
    plant = std::make_unique<workcell_sim::Plant>(arm, types, workcell);
    for (const auto& o : initial)
    {
      const std::string id = plant->addObject(o.type, o.x, o.y, o.theta);
      if (id != o.id)
        ROS_WARN("arm_sim: scenario object %s got the id %s", o.id.c_str(), id.c_str());
    }
    ROS_INFO("arm_sim: %zu objects, %d x %d workcell, step %.4f s", plant->objects().size(), workcell.rows,
             workcell.cols, params.step);
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("arm_sim: %s", e.what());
    return 1;
  }
  bool sim_time = false;
  ros::param::param("/use_sim_time", sim_time, false);
  std::unique_ptr<ArmSim> sim_ptr;
  try
  {
    sim_ptr = std::make_unique<ArmSim>(nh, params, std::move(plant), sim_time);
  }
  catch (const std::invalid_argument& e)
  {
    ROS_FATAL("arm_sim: ~%s", e.what());
    return 1;
  }
  ArmSim& sim = *sim_ptr;
  sim.carryOn();
  sim.run();
  return 0;
}
