// truth_vision: perfect perception. Reads the plant's ground truth (/sim/objects) and sends it as the
// vision system's workspace description, on LCM (VISION_WORKSPACE) and mirrored on /vision/workspace,
// exactly as classifier_node does: each object's type, centre and orientation within its shape's
// symmetry, with optional Gaussian noise. Objects in the gripper are not seen (the hand hides them
// from above). It stands in for camera_sim + classifier_node where a test or an experiment wants
// planning and reasoning without perception errors; it is not the vision system.
#include <ros/package.h>
#include <ros/ros.h>
#include <workcell_description/config.h>
#include <workcell_msgs/SimState.h>
#include <workcell_msgs/WorkspaceDescription.h>

#include <lcm/lcm-cpp.hpp>

#include <workcell_lcm/ros.h>

#include <cmath>
#include <memory>
#include <random>

namespace
{
/** @brief Every parameter of truth_vision (private namespace), with its default. */
struct TruthVisionParams
{
  std::string component_types_file;
  std::string scenario_file;        // given: its component types replace component_types_file
  double rate = 10.0;               // Hz of ROS time, like the camera
  double max_wall_rate = 150.0;     // frames per wall second at most: far faster than real time, frames are
                                    // dropped (as a driver drops what the machine cannot take), not queued
  double position_noise = 0.0;      // m, standard deviation of x and y
  double theta_noise = 0.0;         // degrees, standard deviation
  int seed = 1;
  std::string lcm_url;              // "" = LCM's default (udpm://239.255.76.67:7667?ttl=0)
  std::string lcm_channel = "VISION_WORKSPACE";
};

TruthVisionParams loadParams(const ros::NodeHandle& pnh)
{
  TruthVisionParams p;
  pnh.param("component_types_file", p.component_types_file,
            ros::package::getPath("workcell_description") + "/config/component_types.yaml");
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  workcell_description::useScenarioFiles(p.scenario_file, &p.component_types_file, nullptr);
  pnh.param("rate", p.rate, p.rate);
  pnh.param("max_wall_rate", p.max_wall_rate, p.max_wall_rate);
  pnh.param("position_noise", p.position_noise, p.position_noise);
  pnh.param("theta_noise", p.theta_noise, p.theta_noise);
  pnh.param("seed", p.seed, p.seed);
  pnh.param("lcm_url", p.lcm_url, p.lcm_url);
  pnh.param("lcm_channel", p.lcm_channel, p.lcm_channel);
  return p;
}

class TruthVision
{
public:
  TruthVision(ros::NodeHandle& nh, const TruthVisionParams& p, const workcell_description::ComponentTypes& types)
    : p_(p), types_(types), lcm_(p.lcm_url), rng_(static_cast<unsigned>(p.seed))
  {
    if (!lcm_.good())
      throw std::runtime_error("LCM could not start on '" + p.lcm_url + "'");
    pub_ = nh.advertise<workcell_msgs::WorkspaceDescription>("vision/workspace", 10);
    sub_ = nh.subscribe("sim/objects", 1, &TruthVision::onTruth, this, ros::TransportHints().tcpNoDelay());
    timer_ = nh.createTimer(ros::Duration(1.0 / p.rate), &TruthVision::onTimer, this);
  }

private:
  void onTruth(const workcell_msgs::SimState::ConstPtr& msg)
  {
    truth_ = msg;
  }

  void onTimer(const ros::TimerEvent&)
  {
    const ros::WallTime wall = ros::WallTime::now();
    if (p_.max_wall_rate > 0.0 && (wall - last_frame_).toSec() < 1.0 / p_.max_wall_rate)
      return;
    last_frame_ = wall;
    if (!truth_)
    {
      ROS_WARN_THROTTLE(10.0, "truth_vision: no ground truth on /sim/objects yet (is arm_sim running?)");
      return;
    }
    workcell_lcm::Workspace ws;
    ws.utime = static_cast<std::int64_t>(ros::Time::now().toNSec() / 1000);
    ws.frame = ++frame_;
    std::normal_distribution<double> pos(0.0, 1.0), ang(0.0, 1.0);
    for (const auto& o : truth_->objects)
    {
      if (o.held)
        continue;  // under the hand
      const auto ty = types_.find(o.type);
      workcell_lcm::Detection d;
      d.type = ty == types_.end() ? "unknown" : o.type;
      d.x = o.x + p_.position_noise * pos(rng_);
      d.y = o.y + p_.position_noise * pos(rng_);
      const double period = ty == types_.end() ? 0.0 : ty->second.symmetry();
      if (period > 0.0)
      {
        const double t = o.theta + p_.theta_noise * ang(rng_);
        d.theta = std::fmod(std::fmod(t, period) + period, period);
      }
      d.confidence = 1.0;
      ws.detections.push_back(d);
    }
    pub_.publish(workcell_lcm::toMsg(ws));
    const auto l = workcell_lcm::toLcm(ws, static_cast<std::int64_t>(ros::Time::now().toNSec() / 1000));
    lcm_.publish(p_.lcm_channel, &l);
  }

  TruthVisionParams p_;
  workcell_description::ComponentTypes types_;
  lcm::LCM lcm_;
  std::mt19937 rng_;
  ros::Publisher pub_;
  ros::Subscriber sub_;
  ros::Timer timer_;
  ros::WallTime last_frame_;
  workcell_msgs::SimState::ConstPtr truth_;
  std::uint32_t frame_ = 0;
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "truth_vision");
  ros::NodeHandle nh, pnh("~");
  try
  {
    const TruthVisionParams p = loadParams(pnh);
    if (!(p.rate > 0.0))
      throw std::runtime_error("rate must be positive");
    TruthVision node(nh, p, workcell_description::loadComponentTypes(p.component_types_file));
    ROS_INFO("truth_vision: ground truth as the workspace description at %.1f Hz on /vision/workspace and LCM %s",
             p.rate, p.lcm_channel.c_str());
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("truth_vision: %s", e.what());
    return 1;
  }
  return 0;
}
