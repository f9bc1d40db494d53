// The overhead camera's picture of the tabletop (no ROS): what camera_sim publishes, and what the
// training tool and the tests render. A grey image (mono8) of the table, the bin's walls, every object
// by its true outline and height, and the arm's links as occluders seen from above.
//
// Light comes from above: top faces are bright, vertical sides dim, the arm dark. Realism a classifier
// must survive: a lighting gradient across the picture, overall brightness, sensor noise and blur.
#pragma once

#include "vision_classifier/camera_model.h"

#include <opencv2/core.hpp>
#include <workcell_description/config.h>

#include <random>
#include <string>
#include <vector>

namespace vision_classifier
{
/** @brief A prism standing on the table (or on something, at z): its outline in its own frame. */
struct RenderObject
{
  std::vector<cv::Point2d> outline;  // m, counter-clockwise, around the object's centre
  double height = 0.04;
  double x = 0.0, y = 0.0, theta = 0.0;  // centre (table frame), degrees
  double z = 0.0;                        // height of its bottom face
};

/** @brief A box-shaped part of the arm, posed in the table frame (a cylinder is drawn as its box). */
struct RenderSolid
{
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
};

/** @brief Shades and the realism of the picture, with their defaults. */
struct RenderParams
{
  double table = 50.0;     // grey levels before lighting
  double wall_top = 95.0;
  double wall_side = 75.0;
  double top = 215.0;      // an object's top face
  double side = 120.0;     // an object's vertical sides
  double arm = 35.0;
  double gradient = 0.08;  // brightness changes by +- this across the picture
  double gradient_deg = 30.0;
  double brightness = 1.0;
  double noise = 3.0;      // standard deviation, grey levels
  double blur = 0.7;       // Gaussian sigma, pixels (0: none)
};

/** @brief The outline of a component type: a 48-gon for a cylinder, the rectangle, the triangle. */
std::vector<cv::Point2d> outlineOf(const workcell_description::ComponentType& type);

/** @brief A component of `type` at (x y theta) on the table, as a RenderObject. */
RenderObject objectOf(const workcell_description::ComponentType& type, double x, double y, double theta,
                      double z = 0.0);

class Renderer
{
public:
  Renderer(const CameraModel& camera, const workcell_description::Workcell& workcell);

  /** @brief The picture, with noise from rng. */
  cv::Mat render(const std::vector<RenderObject>& objects, const std::vector<RenderSolid>& arm,
                 const RenderParams& params, std::mt19937& rng) const;

  const CameraModel& camera() const
  {
    return camera_;
  }
  const workcell_description::Workcell& workcell() const
  {
    return workcell_;
  }

private:
  void prism(cv::Mat& img, const std::vector<Eigen::Vector3d>& bottom, double height, double top_shade,
             double side_shade) const;
  CameraModel camera_;
  workcell_description::Workcell workcell_;
  std::vector<RenderObject> walls_;
};

}  // namespace vision_classifier
