// camera_sim: the fixed overhead camera, simulated. Renders the plant's ground truth (/sim/objects)
// with the arm's links (their collision shapes from the URDF, posed by tf) as occluders, through the
// pinhole model of camera.yaml, and publishes /camera/image_raw (mono8) and /camera/camera_info.
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <workcell_msgs/SimState.h>

#include <urdf_parser/urdf_parser.h>

#include "vision_classifier/render.h"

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
  std::string table_frame = "table";
  double rate = 0.0;  // Hz of ROS time; 0 = camera.yaml's rate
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
  pnh.param("table_frame", p.table_frame, p.table_frame);
  pnh.param("rate", p.rate, p.rate);
  pnh.param("seed", p.seed, p.seed);
  pnh.param("noise", p.look.noise, p.look.noise);
  pnh.param("blur", p.look.blur, p.look.blur);
  pnh.param("gradient", p.look.gradient, p.look.gradient);
  pnh.param("gradient_deg", p.look.gradient_deg, p.look.gradient_deg);
  pnh.param("brightness", p.look.brightness, p.look.brightness);
  return p;
}

struct LinkBox
{
  std::string link;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

std::vector<LinkBox> linkBoxes(const std::string& urdf_file)
{
  const auto model = urdf::parseURDFFile(urdf_file);
  if (!model)
    throw std::runtime_error(urdf_file + ": not a URDF");
  std::vector<LinkBox> out;
  for (const auto& kv : model->links_)
    for (const auto& c : kv.second->collision_array)
    {
      if (!c || !c->geometry)
        continue;
      LinkBox b;
      b.link = kv.first;
      const auto& o = c->origin;
      b.origin.translation() = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
      b.origin.linear() = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z).toRotationMatrix();
      if (c->geometry->type == urdf::Geometry::BOX)
      {
        const auto* g = static_cast<const urdf::Box*>(c->geometry.get());
        b.size = Eigen::Vector3d(g->dim.x, g->dim.y, g->dim.z);
      }
      else if (c->geometry->type == urdf::Geometry::CYLINDER)
      {
        const auto* g = static_cast<const urdf::Cylinder*>(c->geometry.get());
        b.size = Eigen::Vector3d(2 * g->radius, 2 * g->radius, g->length);
      }
      else
        continue;
      out.push_back(b);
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
    , links_(linkBoxes(p.urdf_file))
    , rng_(static_cast<unsigned>(p.seed))
    , listener_(buffer_)
  {
    image_pub_ = nh.advertise<sensor_msgs::Image>("/camera/image_raw", 2);
    info_pub_ = nh.advertise<sensor_msgs::CameraInfo>("/camera/camera_info", 2, true);
    truth_sub_ = nh.subscribe("/sim/objects", 1, &CameraSim::onTruth, this);
    const double rate = p.rate > 0.0 ? p.rate : cam_.rate;
    timer_ = nh.createTimer(ros::Duration(1.0 / rate), &CameraSim::onTimer, this);
    ROS_INFO("camera_sim: %dx%d at %.1f Hz, %zu arm link shapes", cam_.width, cam_.height, rate, links_.size());
  }

private:
  void onTruth(const workcell_msgs::SimState::ConstPtr& m)
  {
    truth_ = m;
  }

  void onTimer(const ros::TimerEvent&)
  {
    std::vector<RenderObject> objects;
    if (truth_)
      for (const auto& o : truth_->objects)
      {
        const auto ty = types_.find(o.type);
        if (ty == types_.end())
          continue;
        objects.push_back(objectOf(ty->second, o.x, o.y, o.theta, o.z - ty->second.height() / 2.0));
      }
    // the picture shows the objects as of the ground truth's stamp, and is stamped so; the arm is drawn
    // as tf has it, which lags the arm (at a high real-time factor by many poses)
    ros::Time taken = ros::Time::now();
    if (truth_ && !truth_->header.stamp.isZero())
      taken = std::min(taken, truth_->header.stamp);
    std::vector<RenderSolid> arm;
    for (const auto& l : links_)
    {
      geometry_msgs::TransformStamped t;
      try
      {
        t = buffer_.lookupTransform(p_.table_frame, l.link, ros::Time(0));
      }
      catch (const tf2::TransformException& e)
      {
        ROS_WARN_THROTTLE(10.0, "camera_sim: the arm is not drawn (%s): is robot_state_publisher running?", e.what());
        arm.clear();
        break;
      }
      arm.push_back(RenderSolid{ tf2::transformToEigen(t) * l.origin, l.size });
    }
    const cv::Mat img = renderer_.render(objects, arm, p_.look, rng_);
    const ros::Time stamp = taken;
    sensor_msgs::Image msg;
    msg.header.stamp = stamp;
    msg.header.frame_id = p_.frame_id;
    msg.height = img.rows;
    msg.width = img.cols;
    msg.encoding = "mono8";
    msg.step = img.cols;
    msg.data.assign(img.data, img.data + img.total());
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
    if (!truth_)
      ROS_WARN_THROTTLE(10.0, "camera_sim: no ground truth on /sim/objects yet: an empty table");
  }

  CameraSimParams p_;
  CameraModel cam_;
  workcell_description::ComponentTypes types_;
  Renderer renderer_;
  std::vector<LinkBox> links_;
  std::mt19937 rng_;
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  ros::Publisher image_pub_, info_pub_;
  ros::Subscriber truth_sub_;
  ros::Timer timer_;
  workcell_msgs::SimState::ConstPtr truth_;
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
