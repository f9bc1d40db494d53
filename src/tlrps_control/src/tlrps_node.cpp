// tlrps_node: the Task-Level Robot Programming System. A thin node over the ROS-free core: the world
// model (fed by the vision system's workspace descriptions, on LCM by default), the executor (which
// plans, checks one step ahead and drives the arm through /arm/trajectory and /arm/gripper), and the
// interface language with CSR (/tlrps/command, /tlrps/report, /tlrps/update, /tlrps/set_control).
// See README.md for every topic and parameter.
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Float64.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>
#include <workcell_msgs/ArmStatus.h>
#include <workcell_msgs/SetControl.h>
#include <workcell_msgs/TaskCommand.h>
#include <workcell_msgs/TaskReport.h>
#include <workcell_msgs/WorkcellHealth.h>
#include <workcell_msgs/WorkspaceDescription.h>
#include <workcell_msgs/WorldUpdate.h>

#include <lcm/lcm-cpp.hpp>
#include <workcell_lcm/ros.h>

#include "tlrps_control/executor.h"

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

namespace
{
using namespace tlrps_control;

/** @brief Every parameter of tlrps_node (private namespace), with its default. */
struct TlrpsParams
{
  std::string urdf_file;
  std::string component_types_file;
  std::string workcell_file;
  std::string vision = "lcm";                 // lcm: LCM channel; ros: /vision/workspace
  std::string lcm_url;                        // "" = LCM's default (udpm://239.255.76.67:7667?ttl=0)
  std::string lcm_channel = "VISION_WORKSPACE";
  double rate = 100.0;                        // Hz of the executor's loop (ROS time)
  int initial_frames = 4;                     // frames interpreted before the first (full) update
  double marker_rate = 5.0;                   // Hz; 0 = no markers
  bool home_at_start = true;                  // move the arm home before the first full update (false:
                                              // replaying a bag, where no arm answers)
  ExecutorParams executor;
  WorldModelParams world_model;
};

TlrpsParams loadParams(const ros::NodeHandle& pnh)
{
  TlrpsParams p;
  const std::string desc = ros::package::getPath("workcell_description");
  pnh.param("urdf_file", p.urdf_file, desc + "/urdf/alpha1.urdf");
  pnh.param("component_types_file", p.component_types_file, desc + "/config/component_types.yaml");
  pnh.param("workcell_file", p.workcell_file, desc + "/config/workcell.yaml");
  pnh.param("vision", p.vision, p.vision);
  pnh.param("lcm_url", p.lcm_url, p.lcm_url);
  pnh.param("lcm_channel", p.lcm_channel, p.lcm_channel);
  pnh.param("rate", p.rate, p.rate);
  pnh.param("initial_frames", p.initial_frames, p.initial_frames);
  pnh.param("marker_rate", p.marker_rate, p.marker_rate);
  pnh.param("home_at_start", p.home_at_start, p.home_at_start);
  ExecutorParams& e = p.executor;
  pnh.param("control", e.mode, e.mode);
  pnh.param("home", e.home, e.home);
  pnh.param("home_after", e.home_after, e.home_after);
  pnh.param("recovery", e.recovery, e.recovery);
  pnh.param("piece_duration", e.piece_duration, e.piece_duration);
  pnh.param("timeout_margin", e.timeout_margin, e.timeout_margin);
  pnh.param("approach_height", e.pick_place.approach_height, e.pick_place.approach_height);
  pnh.param("grasp_below_top", e.pick_place.grasp_below_top, e.pick_place.grasp_below_top);
  pnh.param("release_gap", e.pick_place.release_gap, e.pick_place.release_gap);
  pnh.param("finger_clearance", e.pick_place.finger_clearance, e.pick_place.finger_clearance);
  pnh.param("planner", e.planner.planner, e.planner.planner);
  pnh.param("planning_timeout", e.planner.timeout, e.planner.timeout);
  int seed = static_cast<int>(e.planner.seed);
  pnh.param("planner_seed", seed, seed);
  e.planner.seed = static_cast<unsigned>(seed);
  WorldModelParams& w = p.world_model;
  pnh.param("gate", w.gate, w.gate);
  pnh.param("move_threshold", w.move_threshold, w.move_threshold);
  pnh.param("move_threshold_deg", w.move_threshold_deg, w.move_threshold_deg);
  pnh.param("add_frames", w.add_frames, w.add_frames);
  pnh.param("delete_frames", w.delete_frames, w.delete_frames);
  pnh.param("min_confidence", w.min_confidence, w.min_confidence);
  return p;
}

WorldModelParams withSymmetry(WorldModelParams p, const workcell_description::ComponentTypes& types)
{
  p.symmetry = symmetries(types);
  return p;
}

class TlrpsNode
{
public:
  TlrpsNode(ros::NodeHandle& nh, const TlrpsParams& p)
    : p_(p)
    , arm_(ArmModel::fromFile(p.urdf_file))
    , types_(workcell_description::loadComponentTypes(p.component_types_file))
    , workcell_(workcell_description::loadWorkcell(p.workcell_file, types_))
    , model_(withSymmetry(p.world_model, types_))
    , exec_(arm_, types_, workcell_, model_, p.executor)
  {
    if (p.vision != "lcm" && p.vision != "ros")
      throw std::runtime_error("vision must be lcm or ros, not '" + p.vision + "'");
    if (!(p.rate > 0.0))
      throw std::runtime_error("rate must be positive");
    update_pub_ = nh.advertise<workcell_msgs::WorldUpdate>(
        "/tlrps/update", 10, [this](const ros::SingleSubscriberPublisher& s) {
          // a new subscriber (a restarted CSR) resynchronises from a full update
          ROS_INFO("tlrps: %s subscribed to /tlrps/update: a full update follows", s.getSubscriberName().c_str());
          resync_ = true;
        });
    report_pub_ = nh.advertise<workcell_msgs::TaskReport>("/tlrps/report", 10);
    traj_pub_ = nh.advertise<trajectory_msgs::JointTrajectory>("/arm/trajectory", 10);
    gripper_pub_ = nh.advertise<std_msgs::Float64>("/arm/gripper", 10);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("/tlrps/markers", 2);
    command_sub_ = nh.subscribe("/tlrps/command", 10, &TlrpsNode::onCommand, this);
    health_sub_ = nh.subscribe("/workcell/health", 10, &TlrpsNode::onHealth, this);
    joints_sub_ = nh.subscribe("/joint_states", 10, &TlrpsNode::onJoints, this);
    status_sub_ = nh.subscribe("/arm/status", 10, &TlrpsNode::onStatus, this);
    control_srv_ = nh.advertiseService("/tlrps/set_control", &TlrpsNode::onSetControl, this);
    if (p.vision == "ros")
      vision_sub_ = nh.subscribe("/vision/workspace", 10, &TlrpsNode::onVisionRos, this);
    else
    {
      lcm_ = std::make_unique<lcm::LCM>(p.lcm_url);
      if (!lcm_->good())
        throw std::runtime_error("LCM could not start on '" + p.lcm_url + "'");
      lcm_->subscribe(p.lcm_channel, &TlrpsNode::onVisionLcm, this);
      lcm_thread_ = std::thread([this] {
        while (running_)
          lcm_->handleTimeout(100);
      });
    }
    timer_ = nh.createTimer(ros::Duration(1.0 / p.rate), &TlrpsNode::onTimer, this);
    if (p.marker_rate > 0.0)
      marker_timer_ = nh.createTimer(ros::Duration(1.0 / p.marker_rate), &TlrpsNode::onMarkers, this);
    // the safe pose as resolved by IK, for tools and tests (the five axes, base to wrist roll)
    ros::NodeHandle("~").setParam("home_joints", exec_.home().q);
  }

  ~TlrpsNode()
  {
    running_ = false;
    if (lcm_thread_.joinable())
      lcm_thread_.join();
  }

private:
  // ---- vision ----------------------------------------------------------------------------------
  void onVisionLcm(const lcm::ReceiveBuffer* rb, const std::string& channel)
  {
    workcell_lcm::Workspace w;
    std::string why;
    if (!workcell_lcm::decodeWorkspace(rb->data, rb->data_size, &w, &why))
    {
      ++malformed_;
      ROS_ERROR_THROTTLE(5.0, "tlrps: dropped a packet on LCM %s (%lu so far): %s", channel.c_str(),
                         static_cast<unsigned long>(malformed_), why.c_str());
      return;
    }
    frame(w);
  }

  void onVisionRos(const workcell_msgs::WorkspaceDescription& msg)
  {
    frame(workcell_lcm::fromMsg(msg));
  }

  void frame(const workcell_lcm::Workspace& msg)
  {
    std::vector<Detection> dets;
    for (const auto& d : msg.detections)
    {
      if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.theta))
      {
        ROS_ERROR_THROTTLE(5.0, "tlrps: frame %u: a %s detection has a non-finite pose; ignored", msg.frame,
                           d.type.c_str());
        continue;
      }
      if (d.type != "unknown" && !types_.count(d.type))
      {
        ROS_ERROR_THROTTLE(5.0, "tlrps: frame %u: unknown component type '%s'; ignored", msg.frame, d.type.c_str());
        continue;
      }
      dets.push_back(d);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const auto changes = model_.update(dets, exec_.occluders(feedback_.state));
    for (const auto& c : changes)
      if (c.kind == Change::ADD)
        ROS_INFO("tlrps: world model: %s added at (%.3f, %.3f)", c.object.c_str(), c.x, c.y);
      else if (c.kind == Change::DELETE)
        ROS_INFO("tlrps: world model: %s deleted (not seen for %d frames)", c.object.c_str(), p_.world_model.delete_frames);
    pending_.insert(pending_.end(), changes.begin(), changes.end());
    snapshot_.fromNSec(static_cast<std::uint64_t>(msg.utime) * 1000);
    ++frames_;
  }

  // ---- the arm and the workcell ----------------------------------------------------------------
  void onJoints(const sensor_msgs::JointState& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (msg.name.size() != msg.position.size())
    {
      ROS_ERROR_THROTTLE(5.0, "tlrps: /joint_states has %zu names and %zu positions; ignored", msg.name.size(),
                         msg.position.size());
      return;
    }
    const auto& axes = arm_.axes();
    int found = 0;
    for (std::size_t i = 0; i < msg.name.size(); ++i)
    {
      if (!std::isfinite(msg.position[i]))
        return;
      for (std::size_t j = 0; j < axes.size(); ++j)
        if (msg.name[i] == axes[j].name)
        {
          feedback_.state.q[j] = msg.position[i];
          ++found;
        }
      if (msg.name[i] == arm_.finger().name)
        feedback_.state.finger = msg.position[i];
    }
    have_joints_ = have_joints_ || found == static_cast<int>(axes.size());
  }

  void onStatus(const workcell_msgs::ArmStatus& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    feedback_.moving = msg.moving;
    feedback_.force_switch = msg.force_switch;
    feedback_.stopped_by = msg.stopped_by;
    feedback_.trajectories = msg.trajectories;
    feedback_.gripper_commands = msg.gripper_commands;
    have_status_ = true;
  }

  void onHealth(const workcell_msgs::WorkcellHealth& msg)
  {
    if (msg.compartments.size() != msg.operating.size())
    {
      ROS_ERROR("tlrps: /workcell/health has %zu compartments and %zu flags; ignored", msg.compartments.size(),
                msg.operating.size());
      return;
    }
    std::map<std::string, bool> operating;
    for (std::size_t i = 0; i < msg.compartments.size(); ++i)
    {
      if (!workcell_.compartment(msg.compartments[i]))
      {
        ROS_ERROR_THROTTLE(5.0, "tlrps: /workcell/health names unknown compartment '%s'; ignored",
                           msg.compartments[i].c_str());
        continue;
      }
      operating[msg.compartments[i]] = msg.operating[i];
    }
    std::lock_guard<std::mutex> lock(mutex_);
    const auto changes = model_.health(operating);
    pending_.insert(pending_.end(), changes.begin(), changes.end());
    for (const auto& c : changes)
      ROS_INFO("tlrps: the component in %s stopped operating", c.object.c_str());
  }

  // ---- commands ---------------------------------------------------------------------------------
  static TaskCommand fromMsg(const workcell_msgs::TaskCommand& m)
  {
    TaskCommand c;
    c.id = m.id;
    c.source = m.source;
    c.verb = m.verb;
    c.object = m.object;
    c.compartment = m.compartment;
    c.x = m.x;
    c.y = m.y;
    return c;
  }

  void onCommand(const workcell_msgs::TaskCommand& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ArmFeedback fb = feedback_;
    fb.valid = have_joints_ && have_status_ && homed_ && traj_pub_.getNumSubscribers() > 0 &&
               gripper_pub_.getNumSubscribers() > 0;
    TaskReport r;
    ROS_INFO("tlrps: command %u from %s: %s %s %s", msg.id, msg.source.c_str(), verbName(msg.verb).c_str(),
             msg.object.c_str(), msg.verb == TaskCommand::PUT_IN ? msg.compartment.c_str() : "");
    if (exec_.submit(fromMsg(msg), fb, ros::Time::now().toSec(), &r))
      report(r);
  }

  bool onSetControl(workcell_msgs::SetControl::Request& req, workcell_msgs::SetControl::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    res.ok = exec_.setMode(req.mode, &res.detail);
    if (res.ok)
      ROS_INFO("tlrps: %s", res.detail.c_str());
    else
      ROS_ERROR("tlrps: set_control refused: %s", res.detail.c_str());
    return true;
  }

  void report(const TaskReport& r)
  {
    workcell_msgs::TaskReport m;
    m.header.stamp = ros::Time::now();
    m.command_id = r.command_id;
    m.outcome = static_cast<std::uint8_t>(r.outcome);
    m.object = r.object;
    m.object_in_path = r.object_in_path;
    m.x = r.x;
    m.y = r.y;
    m.detail = r.detail;
    report_pub_.publish(m);
    if (r.outcome == TaskReport::DONE)
      ROS_INFO("tlrps: command %u DONE: %s", r.command_id, r.detail.c_str());
    else if (r.outcome == TaskReport::REJECTED)
      ROS_ERROR("tlrps: command %u REJECTED: %s", r.command_id, r.detail.c_str());
    else
      ROS_WARN("tlrps: command %u %s: %s", r.command_id, outcomeName(r.outcome).c_str(), r.detail.c_str());
  }

  // ---- the loop ---------------------------------------------------------------------------------
  void onTimer(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ArmFeedback fb = feedback_;
    // the arm must hear us too: a message published before its subscription connects is lost
    fb.valid = have_joints_ && have_status_ && traj_pub_.getNumSubscribers() > 0 && gripper_pub_.getNumSubscribers() > 0;
    // at start the arm goes home first, out of the camera's view: the first full update is of the
    // scene as the camera sees it then
    if (!p_.home_at_start && !homing_started_)
      homing_started_ = true;  // nothing to wait for
    else if (!homing_started_ && fb.valid && exec_.goHome(fb, ros::Time::now().toSec()))
    {
      homing_started_ = true;
      ROS_INFO("tlrps: the arm goes to its home pose");
    }
    if (homing_started_ && !homed_ && !exec_.busy())
    {
      homed_ = true;
      frames_at_home_ = frames_;
      ROS_INFO("tlrps: the arm is home");
    }
    std::vector<ArmCommand> out;
    TaskReport r;
    std::vector<Change> own;
    const bool ended = exec_.tick(fb, ros::Time::now().toSec(), &out, &r, &own);
    for (const auto& c : out)
      send(c);
    for (const auto& c : own)
      if (!c.object.empty())
        pending_.push_back(c);
    publishUpdate();
    if (ended)
      report(r);
    if (frames_ == 0)
      ROS_WARN_THROTTLE(10.0, "tlrps: no workspace description yet on %s",
                        p_.vision == "lcm" ? ("LCM " + p_.lcm_channel).c_str() : "/vision/workspace");
  }

  void send(const ArmCommand& c)
  {
    if (c.kind == ArmCommand::GRIPPER)
    {
      std_msgs::Float64 g;
      g.data = c.opening;
      gripper_pub_.publish(g);
      return;
    }
    trajectory_msgs::JointTrajectory t;
    t.header.stamp = ros::Time::now();
    for (const auto& a : arm_.axes())
      t.joint_names.push_back(a.name);
    for (const auto& p : c.points)  // none for a stop
    {
      trajectory_msgs::JointTrajectoryPoint pt;
      pt.positions = p.q;
      pt.time_from_start = ros::Duration(p.time);
      t.points.push_back(pt);
    }
    traj_pub_.publish(t);
  }

  void publishUpdate()
  {
    if (!homed_ || frames_ < frames_at_home_ + static_cast<unsigned long>(p_.initial_frames))
      return;  // the first update waits until the world model has seen the scene with the arm home
    workcell_msgs::WorldUpdate u;
    const bool full = !sent_full_ || resync_;
    if (!full && pending_.empty())
      return;
    u.header.stamp = snapshot_.isZero() ? ros::Time::now() : snapshot_;
    u.header.frame_id = "table";
    u.header.seq = ++seq_;
    u.full = full;
    const std::vector<Change> changes =
        full ? model_.full(workcell_.x, workcell_.y, workcell_.theta,
                           [this](double x, double y) {
                             const auto* c = workcell_.compartmentAt(x, y);
                             return c ? c->id : std::string();
                           }) :
               pending_;
    for (const auto& c : changes)
    {
      workcell_msgs::ObjectChange m;
      m.kind = static_cast<std::uint8_t>(c.kind);
      m.object = c.object;
      m.type = c.type;
      m.x = c.x;
      m.y = c.y;
      m.theta = c.theta;
      u.changes.push_back(m);
    }
    update_pub_.publish(u);
    if (full)
      ROS_INFO("tlrps: full update %u: the workcell and %zu objects", seq_, model_.objects().size());
    sent_full_ = true;
    resync_ = false;
    pending_.clear();
  }

  // ---- rviz -------------------------------------------------------------------------------------
  void onMarkers(const ros::TimerEvent&)
  {
    visualization_msgs::MarkerArray arr;
    std::lock_guard<std::mutex> lock(mutex_);
    const ros::Time now = ros::Time::now();
    visualization_msgs::Marker clear;
    clear.action = visualization_msgs::Marker::DELETEALL;
    arr.markers.push_back(clear);
    int id = 0;
    for (const auto& kv : model_.objects())
    {
      const auto& o = kv.second;
      const auto& ty = types_.at(o.type);
      visualization_msgs::Marker m;
      m.header.frame_id = "table";
      m.header.stamp = now;
      m.ns = "world_model";
      m.id = id++;
      m.type = ty.shape == "box" ? visualization_msgs::Marker::CUBE : visualization_msgs::Marker::CYLINDER;
      m.pose.position.x = o.x;
      m.pose.position.y = o.y;
      m.pose.position.z = ty.height() / 2.0;
      m.pose.orientation.z = std::sin(o.theta * M_PI / 360.0);
      m.pose.orientation.w = std::cos(o.theta * M_PI / 360.0);
      m.scale.x = ty.size[0];
      m.scale.y = ty.shape == "box" ? ty.size[1] : ty.size[0];
      m.scale.z = ty.height();
      m.color.r = o.held ? 1.0f : 0.2f;
      m.color.g = 0.6f;
      m.color.b = 1.0f;
      m.color.a = 0.5f;
      arr.markers.push_back(m);
      visualization_msgs::Marker t = m;
      t.ns = "world_model_ids";
      t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
      t.text = kv.first;
      t.pose.position.z = ty.height() + 0.02;
      t.scale.x = t.scale.y = 0;
      t.scale.z = 0.012;
      t.color.r = t.color.g = t.color.b = t.color.a = 1.0f;
      arr.markers.push_back(t);
    }
    if (!exec_.path().empty())
    {
      visualization_msgs::Marker path;
      path.header.frame_id = "table";
      path.header.stamp = now;
      path.ns = "planned_path";
      path.type = visualization_msgs::Marker::LINE_STRIP;
      path.scale.x = 0.003;
      path.color.g = 1.0f;
      path.color.a = 1.0f;
      const auto& wp = exec_.path();
      for (std::size_t i = 0; i + 1 < wp.size(); ++i)
        for (int k = 0; k < 10; ++k)
        {
          ArmState s = wp[i];
          for (std::size_t j = 0; j < s.q.size(); ++j)
            s.q[j] += (wp[i + 1].q[j] - wp[i].q[j]) * k / 10.0;
          const auto t = exec_.world().scene().linkPoses(s).at("tool_link").translation();
          geometry_msgs::Point p;
          p.x = t.x();
          p.y = t.y();
          p.z = t.z();
          path.points.push_back(p);
        }
      arr.markers.push_back(path);
    }
    marker_pub_.publish(arr);
  }

  TlrpsParams p_;
  ArmModel arm_;
  workcell_description::ComponentTypes types_;
  workcell_description::Workcell workcell_;
  WorldModel model_;
  Executor exec_;
  std::mutex mutex_;  // the LCM thread and the ROS callbacks
  ArmFeedback feedback_;
  bool have_joints_ = false, have_status_ = false;
  std::vector<Change> pending_;
  ros::Time snapshot_;
  unsigned long frames_ = 0;
  std::uint32_t seq_ = 0;
  bool sent_full_ = false;
  bool homing_started_ = false, homed_ = false;
  unsigned long frames_at_home_ = 0;
  std::atomic<bool> resync_{ false };
  unsigned long malformed_ = 0;
  ros::Publisher update_pub_, report_pub_, traj_pub_, gripper_pub_, marker_pub_;
  ros::Subscriber command_sub_, health_sub_, joints_sub_, status_sub_, vision_sub_;
  ros::ServiceServer control_srv_;
  ros::Timer timer_, marker_timer_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::thread lcm_thread_;
  std::atomic<bool> running_{ true };
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "tlrps");
  ros::NodeHandle nh, pnh("~");
  try
  {
    const TlrpsParams p = loadParams(pnh);
    TlrpsNode node(nh, p);
    ROS_INFO("tlrps: ready; vision from %s, under %s control",
             p.vision == "lcm" ? ("LCM " + p.lcm_channel).c_str() : "/vision/workspace", p.executor.mode.c_str());
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("tlrps: %s", e.what());
    return 1;
  }
  return 0;
}
