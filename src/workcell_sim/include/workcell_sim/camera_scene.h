// What one picture of the overhead camera shows, ROS-free: the ground truth's objects and the arm's
// state at the picture's instant. camera_sim draws a scene only when it differs from the one it drew
// last (else the same picture goes out again with the new stamp), and carries a held object with the
// tool from the ground truth's instant to the picture's, as a rigid grasp does.
#pragma once

#include <workcell_geometry/arm_model.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace workcell_sim
{
/** @brief One object as the ground truth has it: centre in the table frame (m), yaw in degrees. */
struct SeenObject
{
  std::string id;
  std::string type;
  double x = 0.0, y = 0.0, z = 0.0;
  double theta = 0.0;
  bool held = false;
};

/** @brief The objects and the arm of one picture: the ground truth as it came (held objects where
 *  they were at its instant) and the arm's state at the picture's instant. */
struct CameraScene
{
  std::vector<SeenObject> objects;
  bool has_arm = false;  // false: no joint state yet, the arm is not drawn
  workcell_geometry::ArmState arm;
};

/** @brief True when the two scenes draw the same picture: the same objects, in the same order, at
 *  exactly the same poses, and the arm in exactly the same state (a scene without an arm is never
 *  the same as another: the arm may come into view at any moment). The held objects are compared as
 *  the ground truth has them: the same truth and the same arm carry them to the same place. */
bool sameScene(const CameraScene& a, const CameraScene& b);

/** @brief The motion of the tool from the arm state `then` to `now`, in the table frame (the arm's
 *  base at `base` in the table): applied to a rigidly held object's pose at `then`, its pose at `now`. */
Eigen::Isometry3d toolMotion(const workcell_geometry::ArmModel& arm, const Eigen::Isometry3d& base,
                             const workcell_geometry::ArmState& then, const workcell_geometry::ArmState& now);

/** @brief The object moved by `motion` (a tool motion): its centre moved, its yaw turned by the
 *  motion's turn of the object's own x axis in the table plane. */
SeenObject carried(const SeenObject& o, const Eigen::Isometry3d& motion);

/** @brief The scene at the picture's instant: the held objects of `truth` carried by the tool motion
 *  from `then` (the arm at the ground truth's instant) to the picture's arm; the others as they are.
 *  Without either arm state there is no motion to apply. */
CameraScene sceneAt(const std::vector<SeenObject>& truth, const workcell_geometry::ArmModel& arm,
                    const Eigen::Isometry3d& base, const workcell_geometry::ArmState* then,
                    const workcell_geometry::ArmState* now);
}  // namespace workcell_sim
