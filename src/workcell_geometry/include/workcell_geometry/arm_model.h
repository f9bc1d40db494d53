// The Alpha I as a kinematic tree read from its URDF (urdfdom): joints, limits, link collision
// shapes and forward kinematics. No ROS; shared by the simulated plant
// (workcell_sim) and by TLRPS (tlrps_control), neither of which includes the other.
#pragma once

#include <Eigen/Geometry>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace workcell_geometry
{
/** @brief A collision primitive of a link, in the link's frame. */
struct LinkShape
{
  enum Type
  {
    BOX,
    CYLINDER
  };
  std::string link;
  Type type = BOX;
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, length, 0 (axis z)
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

/** @brief One joint of the tree. */
struct ArmJoint
{
  enum Type
  {
    FIXED,
    REVOLUTE,
    PRISMATIC
  };
  std::string name;
  std::string parent;
  std::string child;
  Type type = FIXED;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  std::string mimic;  // name of the joint this one follows, empty if none
  double multiplier = 1.0;
  double offset = 0.0;
};

/** @brief The arm's configuration: the five axes in chain order and the finger position (half opening). */
struct ArmState
{
  std::vector<double> q = std::vector<double>(5, 0.0);
  double finger = 0.0;
};

/** @brief A waypoint of a joint trajectory: the five axis positions and when to be there, from the
 *  start of the trajectory (what TLRPS sends and the arm, simulated or real, follows). */
struct TrajectoryPoint
{
  std::vector<double> q;
  double time = 0.0;
};

using LinkPoses = std::map<std::string, Eigen::Isometry3d>;

class ArmModel
{
public:
  /** @brief Parse a URDF file; throws std::runtime_error naming the problem. */
  static ArmModel fromFile(const std::string& path);
  /** @brief Parse URDF text; throws std::runtime_error naming the problem. */
  static ArmModel fromString(const std::string& xml);

  /** @brief The five revolute axes, base to wrist roll. */
  const std::vector<ArmJoint>& axes() const
  {
    return axes_;
  }
  /** @brief The finger joint (its position is half the opening). */
  const ArmJoint& finger() const
  {
    return finger_;
  }
  const std::vector<LinkShape>& shapes() const
  {
    return shapes_;
  }
  const std::string& root() const
  {
    return root_;
  }
  /** @brief The root and the links fixed to it: the base, which stands on the table. */
  std::vector<std::string> baseLinks() const;
  /** @brief The joint with this name; throws std::out_of_range if there is none. */
  const ArmJoint& joint(const std::string& name) const;
  /** @brief Names of every moving joint in the order /joint_states uses. */
  std::vector<std::string> jointNames() const;
  /** @brief Positions for jointNames() from a state (mimic joints follow). */
  std::vector<double> jointPositions(const ArmState& s) const;

  /** @brief Pose of every link in the root (base_link) frame. */
  LinkPoses forward(const ArmState& s) const;

  /** @brief True if every axis and the finger lie within their limits (with a small tolerance). */
  bool withinLimits(const ArmState& s) const;

  /** @brief Clamp a state into the limits. */
  ArmState clamp(const ArmState& s) const;

private:
  std::string root_;
  std::vector<ArmJoint> joints_;  // every joint, parents before children
  std::vector<ArmJoint> axes_;
  ArmJoint finger_;
  std::vector<LinkShape> shapes_;
};

}  // namespace workcell_geometry
