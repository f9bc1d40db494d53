// The fixed overhead camera (no ROS): a pinhole model and its pose in the table frame, from
// workcell_description/config/camera.yaml or from a sensor_msgs/CameraInfo plus the tf table -> camera.
#pragma once

#include <Eigen/Geometry>

#include <string>

namespace vision_classifier
{
/** @brief Pinhole intrinsics, image size and the camera's optical frame in the table frame. */
struct CameraModel
{
  int width = 640;
  int height = 480;
  double fx = 1000.0;
  double fy = 1000.0;
  double cx = 319.5;
  double cy = 239.5;
  double rate = 10.0;
  Eigen::Isometry3d table_T_camera = Eigen::Isometry3d::Identity();  // optical frame: z along the view

  /** @brief Load camera.yaml; throws std::runtime_error naming the file, key and problem. */
  static CameraModel fromFile(const std::string& path);

  /** @brief The pixel (u v) where a table point appears; false if it is behind the camera. */
  bool project(const Eigen::Vector3d& table, double* u, double* v) const;

  /** @brief The table point at height z seen at pixel (u v); false if the ray misses that plane. */
  bool pixelToTable(double u, double v, double z, double* x, double* y) const;

  /** @brief Metres on the plane at height z per pixel, near the image centre. */
  double metresPerPixel(double z) const;
};

}  // namespace vision_classifier
