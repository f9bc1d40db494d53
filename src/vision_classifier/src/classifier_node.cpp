// classifier_node: the vision system's software (paper, 3.1). Classifies each image of the overhead
// camera by the trained model and sends the workspace description (object types, locations and
// orientations) on LCM channel VISION_WORKSPACE, mirrored on /vision/workspace for bags and tools.
// The intrinsics come from /camera/camera_info, the camera's pose from tf (table -> the image's frame).
#include <ros/package.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <workcell_msgs/WorkspaceDescription.h>

#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgproc.hpp>

#include "vision_classifier/classifier.h"
#include "vision_classifier/dataset.h"
#include "vision_classifier/picture_memo.h"
#include <workcell_lcm/ros.h>

#include <memory>

namespace
{
using namespace vision_classifier;

/** @brief Every parameter of classifier_node (private namespace), with its default. */
struct ClassifierParams
{
  std::string model_file;  // "": the model of component_types_file's type set (modelFor)
  std::string component_types_file;
  std::string scenario_file;  // given: its component types replace component_types_file
  std::string table_frame = "table";
  std::string lcm_url;  // "" = LCM's default
  std::string lcm_channel = "VISION_WORKSPACE";
  DetectorParams detector;
};

ClassifierParams loadParams(const ros::NodeHandle& pnh)
{
  ClassifierParams p;
  pnh.param("model_file", p.model_file, p.model_file);
  pnh.param("component_types_file", p.component_types_file,
            ros::package::getPath("workcell_description") + "/config/component_types.yaml");
  pnh.param("scenario_file", p.scenario_file, p.scenario_file);
  workcell_description::useScenarioFiles(p.scenario_file, &p.component_types_file, nullptr);
  if (p.model_file.empty())  // the model trained on these types (large.yaml's small parts: model_small.yaml)
    p.model_file = modelFor(ros::package::getPath("vision_classifier") + "/data", p.component_types_file);
  pnh.param("table_frame", p.table_frame, p.table_frame);
  pnh.param("lcm_url", p.lcm_url, p.lcm_url);
  pnh.param("lcm_channel", p.lcm_channel, p.lcm_channel);
  pnh.param("threshold", p.detector.threshold, p.detector.threshold);
  pnh.param("min_area_px", p.detector.min_area_px, p.detector.min_area_px);
  pnh.param("size_tolerance", p.detector.size_tolerance, p.detector.size_tolerance);
  pnh.param("edge_px", p.detector.edge_px, p.detector.edge_px);
  return p;
}

/** @brief The image as 8-bit grey; false (with why) for an encoding it does not read. */
bool toGray(const sensor_msgs::Image& m, cv::Mat* out, std::string* why)
{
  int type;
  if (m.encoding == "mono8" || m.encoding == "8UC1")
    type = CV_8UC1;
  else if (m.encoding == "bgr8" || m.encoding == "rgb8")
    type = CV_8UC3;
  else if (m.encoding == "mono16" || m.encoding == "16UC1")
    type = CV_16UC1;
  else
  {
    *why = "encoding '" + m.encoding + "' is not mono8, mono16, bgr8 or rgb8";
    return false;
  }
  const std::size_t elem = CV_ELEM_SIZE(type);
  if (m.step < m.width * elem || m.data.size() < static_cast<std::size_t>(m.step) * m.height)
  {
    *why = "the data is shorter than height x step";
    return false;
  }
  const cv::Mat view(m.height, m.width, type, const_cast<unsigned char*>(m.data.data()), m.step);
  if (type == CV_8UC3)
    cv::cvtColor(view, *out, m.encoding == "bgr8" ? cv::COLOR_BGR2GRAY : cv::COLOR_RGB2GRAY);
  else if (type == CV_16UC1)
    view.convertTo(*out, CV_8U, 1.0 / 256.0);
  else
    *out = view.clone();
  return true;
}

class ClassifierNode
{
public:
  ClassifierNode(ros::NodeHandle& nh, const ClassifierParams& p)
    : p_(p)
    , types_(workcell_description::loadComponentTypes(p.component_types_file))
    , classifier_(ShapeModel::load(p.model_file), p.detector)
    , lcm_(p.lcm_url)
    , listener_(buffer_)
  {
    if (!lcm_.good())
      throw std::runtime_error("LCM could not start on '" + p.lcm_url + "'");
    pub_ = nh.advertise<workcell_msgs::WorkspaceDescription>("vision/workspace", 10);
    info_sub_ = nh.subscribe("camera/camera_info", 1, &ClassifierNode::onInfo, this, ros::TransportHints().tcpNoDelay());
    image_sub_ = nh.subscribe("camera/image_raw", 2, &ClassifierNode::onImage, this, ros::TransportHints().tcpNoDelay());
    ROS_INFO("classifier_node: model %s (%s); workspace descriptions on LCM %s and /vision/workspace",
             p.model_file.c_str(), classifier_.model().trained_from.c_str(), p.lcm_channel.c_str());
  }

private:
  void onInfo(const sensor_msgs::CameraInfo::ConstPtr& m)
  {
    info_ = m;
  }

  void onImage(const sensor_msgs::Image& img)
  {
    if (!info_)
    {
      ROS_WARN_THROTTLE(10.0, "classifier_node: no /camera/camera_info yet; image dropped");
      return;
    }
    if (info_->K[0] <= 0.0 || info_->K[4] <= 0.0 || info_->width != img.width || info_->height != img.height)
    {
      ROS_ERROR_THROTTLE(10.0, "classifier_node: camera_info (%ux%u, fx %.1f) does not fit the image (%ux%u); dropped",
                         info_->width, info_->height, info_->K[0], img.width, img.height);
      return;
    }
    CameraModel cam;
    cam.width = static_cast<int>(img.width);
    cam.height = static_cast<int>(img.height);
    cam.fx = info_->K[0];
    cam.fy = info_->K[4];
    cam.cx = info_->K[2];
    cam.cy = info_->K[5];
    try
    {
      cam.table_T_camera =
          tf2::transformToEigen(buffer_.lookupTransform(p_.table_frame, img.header.frame_id, ros::Time(0)));
    }
    catch (const tf2::TransformException& e)
    {
      ROS_WARN_THROTTLE(10.0, "classifier_node: no tf %s -> %s yet (%s); image dropped", p_.table_frame.c_str(),
                        img.header.frame_id.c_str(), e.what());
      return;
    }
    // a picture identical to the last one (a scene that did not change: camera_sim sends it again rather
    // than drawing it again) seen through the same camera is not classified again
    const std::vector<ShapeDetection>* found =
        memo_.detections(img.data, img.width, img.height, img.encoding, cam, [&](std::vector<ShapeDetection>* out) {
          cv::Mat gray;
          std::string why;
          if (!toGray(img, &gray, &why))
          {
            ROS_ERROR_THROTTLE(10.0, "classifier_node: image dropped: %s", why.c_str());
            return false;
          }
          *out = classifier_.detect(gray, cam, types_);
          return true;
        });
    if (!found)
      return;
    const auto& dets = *found;
    workcell_lcm::Workspace ws;
    ws.utime = static_cast<std::int64_t>(img.header.stamp.toNSec() / 1000);
    ws.frame = ++frame_;
    for (const auto& d : dets)
      ws.detections.push_back(workcell_lcm::Detection{ d.type, d.x, d.y, d.theta, d.confidence });
    const auto l = workcell_lcm::toLcm(ws, static_cast<std::int64_t>(ros::Time::now().toNSec() / 1000));
    lcm_.publish(p_.lcm_channel, &l);
    workcell_msgs::WorkspaceDescription msg = workcell_lcm::toMsg(ws);
    msg.header.stamp = img.header.stamp;  // to the nanosecond
    msg.header.frame_id = p_.table_frame;
    pub_.publish(msg);
  }

  ClassifierParams p_;
  workcell_description::ComponentTypes types_;
  Classifier classifier_;
  lcm::LCM lcm_;
  tf2_ros::Buffer buffer_;
  tf2_ros::TransformListener listener_;
  ros::Publisher pub_;
  ros::Subscriber info_sub_, image_sub_;
  sensor_msgs::CameraInfo::ConstPtr info_;
  std::uint32_t frame_ = 0;
  PictureMemo memo_;  // the last picture classified, and what was found in it
};
}  // namespace

int main(int argc, char** argv)
{
  ros::init(argc, argv, "classifier_node");
  ros::NodeHandle nh, pnh("~");
  try
  {
    ClassifierNode node(nh, loadParams(pnh));
    ros::spin();
  }
  catch (const std::exception& e)
  {
    ROS_FATAL("classifier_node: %s", e.what());
    return 1;
  }
  return 0;
}
