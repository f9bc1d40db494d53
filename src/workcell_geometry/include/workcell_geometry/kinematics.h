// Inverse kinematics of the Alpha I for grasps from above (no ROS).
//
// The five axes leave one choice for a grasp point: the hand points straight down, so base yaw,
// shoulder and elbow (elbow up) place the wrist pitch axis above the grasp point, wrist pitch makes
// the hand vertical, and wrist roll turns the fingers' opening to the wanted direction. Link lengths
// come from the URDF through ArmModel, not from constants.
#pragma once

#include "workcell_geometry/arm_model.h"

#include <Eigen/Geometry>

#include <string>

namespace workcell_geometry
{
/** @brief The answer of an IK query: a configuration, or why there is none. */
struct IkResult
{
  bool ok = false;
  ArmState state;
  std::string why;  // empty when ok
};

class Kinematics
{
public:
  /** @brief base: the arm's base_link in the table frame. */
  Kinematics(const ArmModel& arm, const Eigen::Isometry3d& base);

  /** @brief The grasp point (tool_link) and the hand's axes in the table frame. */
  Eigen::Isometry3d tool(const ArmState& s) const;

  /** @brief A configuration with the grasp point at (x y z), table frame, the hand pointing down and
   *  the fingers opening along the table direction opening_deg (mod 180); finger is kept as given. */
  IkResult topDown(double x, double y, double z, double opening_deg, double finger = 0.0) const;

  /** @brief Horizontal distance from the base axis, and height of the shoulder axis: the reach of a grasp. */
  double shoulderHeight() const
  {
    return h_;
  }

private:
  ArmModel arm_;
  Eigen::Isometry3d base_;
  double h_ = 0.0;     // shoulder axis above the base plate
  double l1_ = 0.0;    // shoulder to elbow
  double l2_ = 0.0;    // elbow to wrist pitch
  double tool_ = 0.0;  // wrist pitch axis to the grasp point, along the hand
};

}  // namespace workcell_geometry
