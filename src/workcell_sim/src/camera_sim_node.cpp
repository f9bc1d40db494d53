// camera_sim: the fixed overhead camera, simulated. Renders the plant's ground truth (/sim/objects)
// with the arm's links (their collision shapes from the URDF) as occluders, through the pinhole model
// of camera.yaml, and publishes /camera/image_raw (mono8) and /camera/camera_info. A picture is one
// instant, as a camera's is: that of the latest /joint_states (not tf, which at a high real-time factor
// lags by seconds of simulated time), the arm as it was then, the objects as the ground truth has them
// (it is sent on every change, and a held object moves with the hand since), stamped with that instant.
// A scene that did not change since the last picture is not drawn again: the same picture goes out
// with the new stamp (and the classifier, seeing the same picture, does not classify it again).
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/JointState.h>
#include <workcell_msgs/SimState.h>

#include <workcell_geometry/arm_model.h>

#include "vision_classifier/render.h"
#include "workcell_sim/camera_scene.h"

#include <boost/optional.hpp>

#include <cmath>
#include <deque>
#include <memory>
#include <random>

namespace
{
using namespace vision_classifier;

/** @brief Every parameter of camera_sim (private namespace), with its default. */
struct CameraSimParams
{
  std::string camera_file, component_types_file, workcell_file, urdf_file;
  std::string scenario_file;  // given: its component types and workcell replace the two files
  std::string frame_id = "camera";
  double rate = 0.0;  // Hz of ROS time; 0 = camera.yaml's rate
  double max_wall_rate = 150.0;  // pictures per wall second at most: far faster than real time, pictures are
                                 // dropped (as a driver drops what the machine cannot take), not queued
  int seed = 1;
  RenderParams look;
};

CameraSimParams loadParams(const ros::NodeHandle& pnh)
{
  CameraSimParams p;
  const std::string desc = ros::package::getPath("workcell_description");
  pnh.param("camera_file", p.camera_file, desc + "/config/camera.yaml");
  pnh.param("component_types_file", p.component_types_file, desc + "/config/component_types.yaml");
  pnh.param("workcell_file", p.workcell_file, desc + "/config/workcell.yaml");
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  workcell_description::useScenarioFiles(p.scenario_file, &p.component_types_file, &p.workcell_file);
  pnh.param("urdf_file", p.urdf_file, desc + "/urdf/alpha1.urdf");
  pnh.param("frame_id", p.frame_id, p.frame_id);
  pnh.param("rate", p.rate, p.rate);
  pnh.param("max_wall_rate", p.max_wall_rate, p.max_wall_rate);
  pnh.param("seed", p.seed, p.seed);
  pnh.param("noise", p.look.noise, p.look.noise);
  pnh.param("blur", p.look.blur, p.look.blur);
  pnh.param("gradient", p.look.gradient, p.look.gradient);
  pnh.param("gradient_deg", p.look.gradient_deg, p.look.gradient_deg);
  pnh.param("brightness", p.look.brightness, p.look.brightness);
  return p;
}

/** @brief The arm's links as the renderer draws them: each collision shape as a box (a cylinder as the
 *  box around it), posed in the table frame for the arm's state. */
std::vector<RenderSolid> armSolids(const workcell_geometry::ArmModel& arm, const Eigen::Isometry3d& base,
                                   const workcell_geometry::ArmState& state)
{
  const workcell_geometry::LinkPoses poses = arm.forward(state);
  std::vector<RenderSolid> out;
  for (const auto& s : arm.shapes())
  {
    const auto it = poses.find(s.link);
    if (it == poses.end())
      continue;
    const Eigen::Vector3d size = s.type == workcell_geometry::LinkShape::BOX ?
                                     s.size :
                                     Eigen::Vector3d(2 * s.size.x(), 2 * s.size.x(), s.size.y());
    out.push_back(RenderSolid{ base * it->second * s.origin, size });
  }
  return out;
}

class CameraSim
{
public:
  CameraSim(ros::NodeHandle& nh, const CameraSimParams& p)
    : p_(p)
    , cam_(CameraModel::fromFile(p.camera_file))
    , types_(workcell_description::loadComponentTypes(p.component_types_file))
    , renderer_(cam_, workcell_description::loadWorkcell(p.workcell_file, types_))
    , arm_(workcell_geometry::ArmModel::fromFile(p.urdf_file))
    , rng_(static_cast<unsigned>(p.seed))
  {
    const auto wc = workcell_description::loadWorkcell(p.workcell_file, types_);
    base_.translation() = Eigen::Vector3d(wc.base_x, wc.base_y, 0.0);
    base_.linear() = Eigen::AngleAxisd(wc.base_theta * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    image_pub_ = nh.advertise<sensor_msgs::Image>("camera/image_raw", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2, true);
    truth_sub_ = nh.subscribe("sim/objects", 1, &CameraSim::onTruth, this, ros::TransportHints().tcpNoDelay());
    joints_sub_ = nh.subscribe("joint_states", 100, &CameraSim::onJoints, this, ros::TransportHints().tcpNoDelay());
    const double rate = p.rate > 0.0 ? p.rate : cam_.rate;
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), &CameraSim::onTimer, this);
    ROS_INFO("camera_sim: %dx%d at %.1f Hz, %zu arm link shapes", cam_.width, cam_.height, rate, arm_.shapes().size());
  }

private:
  void onTruth(const workcell_msgs::SimState::ConstPtr& m)
  {
    truth_ = m;
  }

  /** @brief The last joint state at or before t (the first, if all are later); null if none. */
  const workcell_geometry::ArmState* stateAt(const ros::Time& t) const
  {
    if (joints_.empty())
      return nullptr;
    const workcell_geometry::ArmState* state = &joints_.front().second;
    for (const auto& j : joints_)
      if (j.first <= t)
        state = &j.second;
    return state;
  }

  /** @brief The ground truth's objects, as the scene core takes them. */
  static std::vector<workcell_sim::SeenObject> seen(const workcell_msgs::SimState::ConstPtr& truth)
  {
    std::vector<workcell_sim::SeenObject> out;
    if (truth)
      for (const auto& o : truth->objects)
        out.push_back(workcell_sim::SeenObject{ o.id, o.type, o.x, o.y, o.z, o.theta, o.held != 0 });
    return out;
  }

  void onTimer(const ros::TimerEvent&)
  {
    const ros::WallTime wall = ros::WallTime::now();
    if (p_.max_wall_rate > 0.0 && (wall - last_picture_).toSec() < 1.0 / p_.max_wall_rate)
      return;
    last_picture_ = wall;
    // the instant of the picture: the latest joint state's
    ros::Time taken = ros::Time::now();
    if (!joints_.empty())
      taken = std::min(taken, joints_.back().first);
    const workcell_geometry::ArmState* state = stateAt(taken);
    if (!state)
      ROS_WARN_THROTTLE(10.0, "camera_sim: no /joint_states yet: the arm is not drawn");
    if (!truth_)
      ROS_WARN_THROTTLE(10.0, "camera_sim: no ground truth on /sim/objects yet: an empty table");
    sensor_msgs::Image& msg = last_;
    workcell_sim::CameraScene scene;
    scene.objects = seen(truth_);
    scene.has_arm = state != nullptr;
    if (state)
      scene.arm = *state;
    if (!drawn_ || !workcell_sim::sameScene(scene, *drawn_))
    {
      // a held object moves with the hand from the ground truth's instant to the picture's
      const workcell_geometry::ArmState* then = truth_ ? stateAt(truth_->header.stamp) : nullptr;
      const workcell_sim::CameraScene now = workcell_sim::sceneAt(scene.objects, arm_, base_, then, state);
      std::vector<RenderObject> objects;
      for (const auto& o : now.objects)
      {
        const auto ty = types_.find(o.type);
        if (ty != types_.end())
          objects.push_back(objectOf(ty->second, o.x, o.y, o.theta, o.z - ty->second.height() / 2.0));
      }
      std::vector<RenderSolid> arm;
      if (state)
        arm = armSolids(arm_, base_, *state);
      const cv::Mat img = renderer_.render(objects, arm, p_.look, rng_);
      msg.height = img.rows;
      msg.width = img.cols;
      msg.encoding = "mono8";
      msg.step = img.cols;
      msg.data.assign(img.data, img.data + img.total());
      drawn_ = std::move(scene);
      ++drawn_count_;
    }
    msg.header.stamp = taken;
    msg.header.frame_id = p_.frame_id;
    image_pub_.publish(msg);
    sensor_msgs::CameraInfo info;
    info.header = msg.header;
    info.width = cam_.width;
    info.height = cam_.height;
    info.distortion_model = "plumb_bob";
    info.D = { 0, 0, 0, 0, 0 };
    info.K = { cam_.fx, 0, cam_.cx, 0, cam_.fy, cam_.cy, 0, 0, 1 };
    info.R = { 1, 0, 0, 0, 1, 0, 0, 0, 1 };
    info.P = { cam_.fx, 0, cam_.cx, 0, 0, cam_.fy, cam_.cy, 0, 0, 0, 1, 0 };
    info_pub_.publish(info);
    ++frames_;
    ROS_DEBUG_THROTTLE(10.0, "camera_sim: %lu pictures, %lu of them drawn", frames_, drawn_count_);
  }

  void onJoints(const sensor_msgs::JointState& m)
  {
    if (m.name.size() != m.position.size())
    {
      ROS_ERROR_THROTTLE(10.0, "camera_sim: /joint_states with %zu names and %zu positions; ignored", m.name.size(),
                         m.position.size());
      return;
    }
    workcell_geometry::ArmState s = joints_.empty() ? workcell_geometry::ArmState() : joints_.back().second;
    for (std::size_t i = 0; i < m.name.size(); ++i)
    {
      if (!std::isfinite(m.position[i]))
        continue;
      for (std::size_t j = 0; j < arm_.axes().size(); ++j)
        if (m.name[i] == arm_.axes()[j].name)
          s.q[j] = m.position[i];
      if (m.name[i] == arm_.finger().name)
        s.finger = m.position[i];
    }
    // a clock that went back (a bag replayed again) starts afresh
    if (!joints_.empty() && m.header.stamp < joints_.back().first)
      joints_.clear();
    joints_.emplace_back(m.header.stamp, s);
    while (joints_.size() > 1 && joints_[1].first.toSec() < m.header.stamp.toSec() - 10.0)  // (a Time is never < 0)
      joints_.pop_front();
  }

  CameraSimParams p_;
  CameraModel cam_;
  workcell_description::ComponentTypes types_;
  Renderer renderer_;
  workcell_geometry::ArmModel arm_;
  Eigen::Isometry3d base_ = Eigen::Isometry3d::Identity();
  std::mt19937 rng_;
  std::deque<std::pair<ros::Time, workcell_geometry::ArmState>> joints_;  // the last 10 s
  ros::Publisher image_pub_, info_pub_;
  ros::Subscriber truth_sub_, joints_sub_;
  ros::Timer timer_;
  workcell_msgs::SimState::ConstPtr truth_;
  // the last picture drawn, and what it showed
  sensor_msgs::Image last_;
  boost::optional<workcell_sim::CameraScene> drawn_;
  unsigned long frames_ = 0, drawn_count_ = 0;
  ros::WallTime last_picture_;
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "camera_sim");
  ros::NodeHandle nh, pnh("~");
  try
  {
    CameraSim node(nh, loadParams(pnh));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("camera_sim: %s", e.what());
    return 1;
  }
  return 0;
}
