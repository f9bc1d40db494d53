// tlrps_node: the Task-Level Robot Programming System. A thin node over the ROS-free core (Tlrps:
// the world model, the executor and the update protocol): it converts the vision system's workspace
// descriptions (LCM by default, or /vision/workspace), the arm's feedback and CSR's commands into the
// core's types, runs the core's loop on a timer, and publishes what it returns: /arm/trajectory and
// /arm/gripper, /tlrps/update, /tlrps/report, rviz markers. See README.md for every topic and parameter.
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_msgs/Empty.h>
#include <std_msgs/Float64.h>
#include <std_msgs/String.h>
#include <trajectory_msgs/JointTrajectory.h>
#include <visualization_msgs/MarkerArray.h>
#include <workcell_msgs/ArmStatus.h>
#include <workcell_msgs/CycleTime.h>
#include <workcell_msgs/SetControl.h>
#include <workcell_msgs/TaskCommand.h>
#include <workcell_msgs/TaskReport.h>
#include <workcell_msgs/WorkcellHealth.h>
#include <workcell_msgs/WorkspaceDescription.h>
#include <workcell_msgs/WorldUpdate.h>

#include <lcm/lcm-cpp.hpp>
#include <workcell_lcm/codec.h>
#include <workcell_lcm/ros.h>
#include <workcell_lcm/udpm_reader.h>

#include "markers.h"
#include "tlrps_control/tlrps.h"

#include <atomic>
#include <set>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace
{
using namespace tlrps_control;

/** @brief Every parameter of tlrps_node (private namespace), with its default. */
struct TlrpsNodeParams
{
  std::string urdf_file;
  std::string component_types_file;
  std::string workcell_file;
  std::string scenario_file;                  // given: its component types and workcell replace the two files
  std::string camera_file;                    // the overhead camera's viewpoint ("": none, the arm hides straight down)
  std::string vision = "lcm";                 // lcm: LCM channel; ros: /vision/workspace
  std::string lcm_url;                        // "" = LCM's default (udpm://239.255.76.67:7667?ttl=0)
  std::string lcm_channel = "VISION_WORKSPACE";
  // who reads LCM: "direct" (workcell_lcm::UdpmReader, one thread on the multicast socket: one thread
  // wake-up a message, where liblcm 1.3's udpm has two), or "liblcm"; a URL that is not udpm:// is
  // always liblcm's
  std::string lcm_reader = "direct";
  double rate = 100.0;                        // Hz of the executor's loop (ROS time)
  double marker_rate = 5.0;                   // Hz; 0 = no markers
  std::string csr_node = "csr";               // the one node whose commands may say source "csr" ("": any)
  std::string state_file;                     // what a restarted tlrps_node carries on from ("": nothing kept)
  double state_max_age = 0.0;                 // s; an older state file is not this run's (0: any age)
  TlrpsParams core;                           // initial_frames, home_at_start, executor, world model
};

TlrpsNodeParams loadParams(const ros::NodeHandle& pnh)
{
  TlrpsNodeParams p;
  // every parameter read goes through read(), which remembers its name: a private parameter that no
  // read() names (a misspelt one on a command line or in a YAML file) is reported below
  std::set<std::string> known;
  auto read = [&](const std::string& name, auto& value, const auto& fallback) {
    known.insert(name);
    pnh.param(name, value, fallback);
  };
  const std::string desc = ros::package::getPath("workcell_description");
  read("urdf_file", p.urdf_file, desc + "/urdf/alpha1.urdf");
  read("component_types_file", p.component_types_file, desc + "/config/component_types.yaml");
  read("workcell_file", p.workcell_file, desc + "/config/workcell.yaml");
  read("scenario_file", p.scenario_file, p.scenario_file);
  workcell_description::useScenarioFiles(p.scenario_file, &p.component_types_file, &p.workcell_file);
  read("vision", p.vision, p.vision);
  read("lcm_url", p.lcm_url, p.lcm_url);
  read("lcm_channel", p.lcm_channel, p.lcm_channel);
  read("lcm_reader", p.lcm_reader, p.lcm_reader);
  read("rate", p.rate, p.rate);
  read("marker_rate", p.marker_rate, p.marker_rate);
  read("csr_node", p.csr_node, p.csr_node);
  const char* ros_home = std::getenv("ROS_HOME");
  const char* home = std::getenv("HOME");
  p.state_file = (ros_home ? std::string(ros_home) : std::string(home ? home : ".") + "/.ros") + "/tlrps_state";
  read("state_file", p.state_file, p.state_file);
  read("state_max_age", p.state_max_age, p.state_max_age);
  if (!p.csr_node.empty())
    p.csr_node = ros::names::resolve(p.csr_node);
  read("full_update_period", p.core.full_update_period, p.core.full_update_period);
  read("initial_frames", p.core.initial_frames, p.core.initial_frames);
  read("occlusion_before", p.core.occlusion_before, p.core.occlusion_before);
  read("occlusion_after", p.core.occlusion_after, p.core.occlusion_after);
  read("home_at_start", p.core.home_at_start, p.core.home_at_start);
  ExecutorParams& e = p.core.executor;
  read("control", e.mode, e.mode);
  read("home", e.home, e.home);
  read("home_after", e.home_after, e.home_after);
  read("home_idle", e.home_idle, e.home_idle);
  read("recovery", e.recovery, e.recovery);
  // the overhead camera's viewpoint, for what the arm hides from it ("" = straight down)
  read("camera_file", p.camera_file, desc + "/config/camera.yaml");
  if (!p.camera_file.empty())
  {
    const auto cam = workcell_description::loadCameraViewpoint(p.camera_file);
    e.camera = { cam.x, cam.y, cam.z };
  }
  read("piece_duration", e.piece_duration, e.piece_duration);
  read("lookahead", e.lookahead, e.lookahead);
  read("check_step", e.check_step, e.check_step);
  read("timeout_margin", e.timeout_margin, e.timeout_margin);
  read("resend_after", e.resend_after, e.resend_after);
  read("blend", e.blend, e.blend);
  read("unseen_radius", e.unseen_radius, e.unseen_radius);
  read("unseen_life", e.unseen_life, e.unseen_life);
  read("contact_reach", e.contact_reach, e.contact_reach);
  read("target_reach", e.target_reach, e.target_reach);
  read("rise_after_contact", e.rise_after_contact, e.rise_after_contact);
  read("approach_height", e.pick_place.approach_height, e.pick_place.approach_height);
  read("grasp_below_top", e.pick_place.grasp_below_top, e.pick_place.grasp_below_top);
  read("grasp_below_top_min", e.pick_place.grasp_below_top_min, e.pick_place.grasp_below_top_min);
  read("release_gap", e.pick_place.release_gap, e.pick_place.release_gap);
  read("finger_clearance", e.pick_place.finger_clearance, e.pick_place.finger_clearance);
  read("planner", e.planner.planner, e.planner.planner);
  read("planning_timeout", e.planner.timeout, e.planner.timeout);
  int seed = static_cast<int>(e.planner.seed);
  read("planner_seed", seed, seed);
  e.planner.seed = static_cast<unsigned>(seed);
  WorldModelParams& w = p.core.world_model;
  read("gate", w.gate, w.gate);
  read("move_threshold", w.move_threshold, w.move_threshold);
  read("move_threshold_deg", w.move_threshold_deg, w.move_threshold_deg);
  read("add_frames", w.add_frames, w.add_frames);
  read("delete_frames", w.delete_frames, w.delete_frames);
  read("stack_frames", w.stack_frames, w.stack_frames);
  read("blob_frames", w.blob_frames, w.blob_frames);
  read("refine_frames", w.refine_frames, w.refine_frames);
  read("min_confidence", w.min_confidence, w.min_confidence);
  std::vector<std::string> names;
  ros::param::getParamNames(names);
  const std::string prefix = pnh.getNamespace() + "/";
  std::set<std::string> unknown;
  for (const auto& n : names)
    if (n.compare(0, prefix.size(), prefix) == 0)
    {
      const std::string first = n.substr(prefix.size(), n.find('/', prefix.size()) - prefix.size());
      if (!first.empty() && !known.count(first))
        unknown.insert(first);
    }
  for (const auto& n : unknown)
    ROS_WARN("tlrps: ~%s is not a parameter of tlrps_node and is ignored (its parameters are listed in "
             "tlrps_control/README.md)", n.c_str());
  return p;
}

TlrpsLog rosLog()
{
  TlrpsLog log;
  log.info = [](const std::string& s) { ROS_INFO("tlrps: %s", s.c_str()); };
  log.error = [](const std::string& s) { ROS_ERROR_THROTTLE(5.0, "tlrps: %s", s.c_str()); };
  return log;
}

TaskCommand fromMsg(const workcell_msgs::TaskCommand& m)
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

workcell_msgs::TaskReport toMsg(const TaskReport& r)
{
  workcell_msgs::TaskReport m;
  m.header.stamp = ros::Time::now();
  m.command_id = r.command_id;
  m.source = r.source;
  m.outcome = static_cast<std::uint8_t>(r.outcome);
  m.object = r.object;
  m.object_in_path = r.object_in_path;
  m.x = r.x;
  m.y = r.y;
  m.detail = r.detail;
  m.rejection = static_cast<std::uint8_t>(r.rejection);
  m.held = r.held;
  return m;
}

workcell_msgs::WorldUpdate toMsg(const UpdateOut& u)
{
  workcell_msgs::WorldUpdate m;
  if (u.stamp_utime)
    m.header.stamp.fromNSec(static_cast<std::uint64_t>(u.stamp_utime) * 1000);
  else
    m.header.stamp = ros::Time::now();
  m.header.frame_id = "table";
  m.header.seq = u.seq;
  m.full = u.full;
  for (const auto& c : u.changes)
  {
    workcell_msgs::ObjectChange oc;
    oc.kind = static_cast<std::uint8_t>(c.kind);
    oc.object = c.object;
    oc.type = c.type;
    oc.x = c.x;
    oc.y = c.y;
    oc.theta = c.theta;
    m.changes.push_back(oc);
  }
  return m;
}

class TlrpsNode
{
public:
  TlrpsNode(ros::NodeHandle& nh, const TlrpsNodeParams& p)
    : p_(p)
    , types_(workcell_description::loadComponentTypes(p.component_types_file))
    , tlrps_(ArmModel::fromFile(p.urdf_file), types_, workcell_description::loadWorkcell(p.workcell_file, types_),
             p.core, rosLog())
  {
    if (p.vision != "lcm" && p.vision != "ros")
      throw std::runtime_error("vision must be lcm or ros, not '" + p.vision + "'");
    if (p.lcm_reader != "direct" && p.lcm_reader != "liblcm")
      throw std::runtime_error("lcm_reader must be direct or liblcm, not '" + p.lcm_reader + "'");
    if (!(p.rate > 0.0))
      throw std::runtime_error("rate must be positive");
    update_pub_ = nh.advertise<workcell_msgs::WorldUpdate>(
        "tlrps/update", 10, [this](const ros::SingleSubscriberPublisher& s) {
          // a new subscriber (a restarted CSR) resynchronises from a full update
          ROS_INFO("tlrps: %s subscribed to /tlrps/update: a full update follows", s.getSubscriberName().c_str());
          std::lock_guard<std::mutex> lock(mutex_);
          tlrps_.requestFull();
        });
    // no queue limit, in or out: exactly one report per command however many come at once
    report_pub_ = nh.advertise<workcell_msgs::TaskReport>("tlrps/report", 0);
    cycle_pub_ = nh.advertise<workcell_msgs::CycleTime>("tlrps/cycle", 10);
    traj_pub_ = nh.advertise<trajectory_msgs::JointTrajectory>("arm/trajectory", 10);
    gripper_pub_ = nh.advertise<std_msgs::Float64>("arm/gripper", 10);
    idle_pub_ = nh.advertise<std_msgs::Empty>("arm/idle", 10);
    marker_pub_ = nh.advertise<visualization_msgs::MarkerArray>("tlrps/markers", 2);
    // who commands TLRPS, latched: CSR issues nothing while a user is in control
    control_pub_ = nh.advertise<std_msgs::String>("tlrps/control", 1, true);
    publishControl();
    command_sub_ = nh.subscribe("tlrps/command", 0, &TlrpsNode::onCommand, this, ros::TransportHints().tcpNoDelay());
    health_sub_ = nh.subscribe("workcell/health", 10, &TlrpsNode::onHealth, this, ros::TransportHints().tcpNoDelay());
    joints_sub_ = nh.subscribe("joint_states", 10, &TlrpsNode::onJoints, this, ros::TransportHints().tcpNoDelay());
    status_sub_ = nh.subscribe("arm/status", 10, &TlrpsNode::onStatus, this, ros::TransportHints().tcpNoDelay());
    control_srv_ = nh.advertiseService("tlrps/set_control", &TlrpsNode::onSetControl, this);
    if (p.vision == "ros")
      vision_sub_ = nh.subscribe("vision/workspace", 10, &TlrpsNode::onVisionRos, this, ros::TransportHints().tcpNoDelay());
    else
    {
      workcell_lcm::UdpmAddress udpm;
      std::string not_udpm;
      if (p.lcm_reader == "direct" && workcell_lcm::parseUdpmUrl(p.lcm_url, &udpm, &not_udpm))
      {
        const std::string channel = p.lcm_channel;
        reader_ = std::make_unique<workcell_lcm::UdpmReader>(
            udpm, [this, channel](const std::string& c, const std::uint8_t* data, std::size_t size) {
              if (c == channel)
                onVisionBytes(data, size, c);
            });
        if (!reader_->ok())
          throw std::runtime_error("LCM could not start on '" + p.lcm_url + "': " + reader_->why());
      }
      else
      {
        if (p.lcm_reader == "direct")
          ROS_INFO("tlrps: %s; liblcm reads it", not_udpm.c_str());
        lcm_ = std::make_unique<lcm::LCM>(p.lcm_url);
        if (!lcm_->good())
          throw std::runtime_error("LCM could not start on '" + p.lcm_url + "'");
        lcm_->subscribe(p.lcm_channel, &TlrpsNode::onVisionLcm, this);
        lcm_thread_ = std::thread([this] {
          while (running_)
            lcm_->handleTimeout(100);
        });
      }
    }
    timer_ = nh.createTimer(ros::Duration(1.0 / p.rate), &TlrpsNode::onTimer, this);
    if (p.marker_rate > 0.0)
      marker_timer_ = nh.createTimer(ros::Duration(1.0 / p.marker_rate), &TlrpsNode::onMarkers, this);
    // the safe pose as resolved by IK, for tools and tests (the five axes, base to wrist roll)
    ros::NodeHandle("~").setParam("home_joints", tlrps_.executor().home().q);
  }

  ~TlrpsNode()
  {
    running_ = false;
    if (reader_)
      reader_->stop();
    if (lcm_thread_.joinable())
      lcm_thread_.join();
  }

private:
  void onVisionLcm(const lcm::ReceiveBuffer* rb, const std::string& channel)
  {
    onVisionBytes(rb->data, rb->data_size, channel);
  }

  void onVisionBytes(const void* data, std::size_t size, const std::string& channel)
  {
    workcell_lcm::Workspace ws;
    std::string why;
    if (!workcell_lcm::decodeWorkspace(data, size, &ws, &why))
    {
      ++malformed_;
      ROS_ERROR_THROTTLE(5.0, "tlrps: dropped a packet on LCM %s (%lu so far): %s", channel.c_str(),
                         static_cast<unsigned long>(malformed_), why.c_str());
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (restore_tried_)  // until then a restored world model could not keep its ids
      tlrps_.frame(ws);
  }

  void onVisionRos(const workcell_msgs::WorkspaceDescription& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (restore_tried_)
      tlrps_.frame(workcell_lcm::fromMsg(msg));
  }

  void onJoints(const sensor_msgs::JointState& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string why;
    if (!tlrps_.joints(msg.name, msg.position, &why, msg.header.stamp.toSec()))
      ROS_ERROR_THROTTLE(5.0, "tlrps: /joint_states has %s; ignored", why.c_str());
    else if (kick_)
    {
      kick_ = false;
      step();  // the arm's state just after its status changed: the step may end on it
    }
  }

  void onStatus(const workcell_msgs::ArmStatus& msg)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tlrps_.status(msg.moving, msg.force_switch, msg.stopped_by, msg.trajectories, msg.gripper_commands,
                  msg.stopped_link);
    // a motion or the gripper ended (or began): the executor goes on at once rather than at its next
    // tick, so the arm does not stand still for a tick between steps (far faster than real time a tick
    // is a large part of a second of plant time)
    step();
    kick_ = true;
  }

  void onHealth(const workcell_msgs::WorkcellHealth& msg)
  {
    const std::vector<bool> operating(msg.operating.begin(), msg.operating.end());
    std::lock_guard<std::mutex> lock(mutex_);
    std::string why;
    if (!tlrps_.health(msg.compartments, operating, &why, msg.header.stamp.toSec()))
      ROS_ERROR("tlrps: /workcell/health has %s; ignored", why.c_str());
  }

  bool armConnected() const
  {
    return traj_pub_.getNumSubscribers() > 0 && gripper_pub_.getNumSubscribers() > 0;
  }

  void onCommand(const ros::MessageEvent<workcell_msgs::TaskCommand const>& event)
  {
    const workcell_msgs::TaskCommand& msg = *event.getConstMessage();
    std::lock_guard<std::mutex> lock(mutex_);
    const std::string sender = event.getPublisherName();
    ROS_INFO("tlrps: command %u from %s (%s): %s %s %s", msg.id, msg.source.c_str(), sender.c_str(),
             verbName(msg.verb).c_str(), msg.object.c_str(), msg.verb == TaskCommand::PUT_IN ? msg.compartment.c_str() : "");
    TaskReport r;
    if (msg.source == "csr" && !p_.csr_node.empty() && sender != p_.csr_node)
    {
      // another node speaking as CSR: its command is refused, and CSR, which takes only the reports of
      // its own commands (source, id and object), is not misled by the report
      r = tlrps_.refuse(fromMsg(msg), "source 'csr' from " + sender + ": only " + p_.csr_node +
                                          " sends CSR's commands (~csr_node)");
      ROS_WARN_THROTTLE(5.0, "tlrps: %s", r.detail.c_str());
      report(r);
      return;
    }
    if (tlrps_.command(fromMsg(msg), armConnected(), ros::Time::now().toSec(), &r, ros::WallTime::now().toSec()))
      report(r);
  }

  bool onSetControl(workcell_msgs::SetControl::Request& req, workcell_msgs::SetControl::Response& res)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    res.ok = tlrps_.setControl(req.mode, &res.detail);
    if (res.ok)
    {
      ROS_INFO("tlrps: %s", res.detail.c_str());
      publishControl();
    }
    else
      ROS_ERROR("tlrps: set_control refused: %s", res.detail.c_str());
    return true;
  }

  void publishControl()
  {
    std_msgs::String m;
    m.data = tlrps_.control();
    control_pub_.publish(m);
  }

  void report(const TaskReport& r)
  {
    report_pub_.publish(toMsg(r));
    const auto& cycle = tlrps_.executor().lastCycle();
    if (cycle.command_id == r.command_id && r.outcome != TaskReport::REJECTED)
    {
      // the command's time against the bound of the motions it took (issue #12)
      workcell_msgs::CycleTime c;
      c.header.stamp = ros::Time::now();
      c.command_id = cycle.command_id;
      c.outcome = static_cast<std::uint8_t>(r.outcome);
      c.seconds = cycle.seconds;
      c.bound = cycle.bound;
      cycle_pub_.publish(c);
    }
    if (r.outcome == TaskReport::DONE)
      ROS_INFO("tlrps: command %u DONE: %s", r.command_id, r.detail.c_str());
    else if (r.outcome == TaskReport::REJECTED)
      ROS_ERROR("tlrps: command %u REJECTED: %s", r.command_id, r.detail.c_str());
    else
      ROS_WARN("tlrps: command %u %s: %s", r.command_id, outcomeName(r.outcome).c_str(), r.detail.c_str());
  }

  /** @brief Once, when the clock runs: carry on from the state a previous tlrps_node of this run left. */
  void tryRestore(double now)
  {
    restore_tried_ = true;
    std::string run_id;
    ros::param::get("/run_id", run_id);
    state_key_ = run_id + " " + p_.workcell_file + " " + p_.component_types_file;
    if (p_.state_file.empty())
      return;
    std::ifstream in(p_.state_file);
    if (!in)
      return;  // the first tlrps_node of the run
    std::stringstream text;
    text << in.rdbuf();
    std::string why;
    if (tlrps_.restore(text.str(), now, p_.state_max_age > 0.0 ? p_.state_max_age : 1e300, state_key_, &why))
      ROS_WARN("tlrps: carrying on from %s, left by the previous tlrps_node of this run: %zu objects keep their ids",
               p_.state_file.c_str(), tlrps_.model().objects().size());
    else
      ROS_INFO("tlrps: %s is not carried on from: %s", p_.state_file.c_str(), why.c_str());
  }

  /** @brief The state file, whenever what it says changed: written whole, then renamed over the old one. */
  void writeState(double now)
  {
    if (p_.state_file.empty() || (written_revision_ && tlrps_.stateRevision() == *written_revision_))
      return;
    written_revision_ = tlrps_.stateRevision();
    const std::string tmp = p_.state_file + ".tmp";
    {
      std::ofstream out(tmp, std::ios::trunc);
      out << tlrps_.state(now, state_key_);
      if (!out)
      {
        ROS_ERROR_THROTTLE(60.0, "tlrps: cannot write %s: a restarted tlrps_node would number objects afresh",
                           tmp.c_str());
        return;
      }
    }
    if (std::rename(tmp.c_str(), p_.state_file.c_str()) != 0)
      ROS_ERROR_THROTTLE(60.0, "tlrps: cannot rename %s to %s", tmp.c_str(), p_.state_file.c_str());
  }

  void onTimer(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    step();
  }

  /** @brief One turn of the executor (mutex_ held). */
  void step()
  {
    const double now = ros::Time::now().toSec();
    if (!restore_tried_)
    {
      if (now <= 0.0)
        return;  // no clock yet
      tryRestore(now);
    }
    std::vector<ArmCommand> out;
    TaskReport r;
    UpdateOut u;
    const bool ended = tlrps_.tick(now, armConnected(), &out, &r, &u, ros::WallTime::now().toSec());
    for (const auto& c : out)
      send(c);
    if (u.seq > 0)
      update_pub_.publish(toMsg(u));
    const bool busy = tlrps_.executor().busy();
    if (ended)
      report(r);
    // the arm commands nothing more until the next task (after a report, or once home with no command
    // waiting): a simulated plant in lockstep (arm_sim) need not wait its whole limit at real time for
    // a motion that does not come
    if (!busy && (ended || was_busy_))
      idle_pub_.publish(std_msgs::Empty());
    was_busy_ = busy;
    writeState(now);
    if (tlrps_.frames() == 0)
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
    for (const auto& a : tlrps_.arm().axes())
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

  void onMarkers(const ros::TimerEvent&)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    marker_pub_.publish(worldMarkers(tlrps_, ros::Time::now()));
  }

  TlrpsNodeParams p_;
  bool restore_tried_ = false;  // frames wait for it: a restored world model keeps its ids
  std::string state_key_;
  std::optional<Tlrps::StateRevision> written_revision_;  // of the state file last written
  workcell_description::ComponentTypes types_;
  std::mutex mutex_;  // the LCM thread and the ROS callbacks
  bool kick_ = false;  // the next joint state after a status change runs a step of the executor
  Tlrps tlrps_;
  unsigned long malformed_ = 0;
  bool was_busy_ = false;  // the executor was busy at the last tick (arm/idle once it is not)
  ros::Publisher update_pub_, report_pub_, cycle_pub_, traj_pub_, gripper_pub_, idle_pub_, marker_pub_, control_pub_;
  ros::Subscriber command_sub_, health_sub_, joints_sub_, status_sub_, vision_sub_;
  ros::ServiceServer control_srv_;
  ros::Timer timer_, marker_timer_;
  std::unique_ptr<lcm::LCM> lcm_;
  std::unique_ptr<workcell_lcm::UdpmReader> reader_;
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
    const TlrpsNodeParams p = loadParams(pnh);
    TlrpsNode node(nh, p);
    ROS_INFO("tlrps: ready; vision from %s, under %s control",
             p.vision == "lcm" ? ("LCM " + p.lcm_channel).c_str() : "/vision/workspace",
             p.core.executor.mode.c_str());
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("tlrps: %s", e.what());
    return 1;
  }
  return 0;
}
