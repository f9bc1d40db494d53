// Pick and place for the Alpha I (no ROS): where the hand goes to grasp an object and to release it.
//
// Every grasp is from above. For a pick, the fingers close across the object's narrowest outline
// direction that leaves room (inside a compartment, along the bin's axes first, where the walls
// leave the most room), opened to the object's width plus a clearance on each side and narrowed
// when that would touch a wall or a neighbour. A pose is chosen only when IK reaches it and the
// collision world shows the grasp, and the vertical line down to it, free. The same holds for the
// release: the held object is lowered to just above its support and the fingers open no wider than
// the compartment allows. When no pose is possible the answer says why: out of reach, or what is in
// the way.
#pragma once

#include "tlrps_control/collision_world.h"
#include "tlrps_control/geometry.h"
#include "tlrps_control/task.h"

#include <string>
#include <functional>
#include <vector>

namespace tlrps_control
{
/** @brief Heights and clearances of pick and place, with their defaults (metres, degrees). */
struct PickPlaceParams
{
  double approach_height = 0.085;  // tool point above the table for approach, lift and transit
  double grasp_below_top = 0.015;  // tool point (pad centre) below the object's top when grasping
  double grasp_below_top_min = 0.006;  // the shallowest grasp, tried when the deeper ones touch walls
  double release_gap = 0.002;      // the held object's bottom above its support when released
  double finger_clearance = 0.005; // each side, between an open finger and the object
  double min_clearance = 0.0015;   // each side: narrower than this the fingers would graze the object
  double line_step = 0.005;        // between IK waypoints of a vertical line
  double direction_step = 15.0;    // between candidate grasp directions
};

/** @brief A hand pose for a grasp or a release, or why there is none. */
struct HandPose
{
  bool ok = false;
  TaskReport::Outcome failure = TaskReport::DONE;  // UNREACHABLE_* or COLLISION when not ok
  std::string why;
  std::string blocker;        // COLLISION: the object in the way
  bool declined = false;      // pick: free grasps exist, but `accept` took none of them
  double opening_deg = 0.0;   // table direction the fingers close along
  double width = 0.0;         // full opening before the grasp, or after the release
  double held_width = 0.0;    // full opening while holding (the object's width across the fingers)
  ArmState above;             // at approach height (fingers at `width` for a pick, held for a place)
  ArmState at;                // at the grasp or the release
  std::vector<ArmState> down; // the vertical line from above to at, above first
  Eigen::Isometry3d object = Eigen::Isometry3d::Identity();  // the object at the grasp / after the release
};

class PickPlace
{
public:
  PickPlace(const ArmModel& arm, const Kinematics& ik, const workcell_description::ComponentTypes& types,
            const workcell_description::Workcell& workcell, CollisionWorld& world,
            const PickPlaceParams& params = PickPlaceParams());

  /** @brief How to grasp the object `id` (in the collision world, synced) from above: the deepest,
   *  narrowest free grasp, or, given `accept`, the first free grasp that `accept` takes (the executor
   *  takes only a grasp with which the object can be released where it is to go). avoid_deg: opening
   *  directions not to use (within 5 degrees): ones whose fingers came down on this object before. */
  HandPose pick(const std::string& id, const std::string& type,
                const std::function<bool(const HandPose&)>& accept = nullptr,
                const std::vector<double>& avoid_deg = {});

  /** @brief How to release the object held as `in_hand` (its pose in the hand frame, held at
   *  held_width across the fingers) with its centre over (x y); a compartment's walls and floor bound
   *  it when `compartment` is given. prefer_deg: the opening direction to try first. */
  HandPose place(const std::string& id, const std::string& type, const Eigen::Isometry3d& in_hand,
                 double held_width, double x, double y, const std::string& compartment, double prefer_deg);

  /** @brief The vertical line of hand poses from z_from to z_to at (x y), or empty if IK fails on it. */
  std::vector<ArmState> line(double x, double y, double z_from, double z_to, double opening_deg,
                             double finger) const;

  const PickPlaceParams& params() const
  {
    return params_;
  }
  /** @brief The hand link (the frame objects are held in). */
  const std::string& handLink() const
  {
    return hand_;
  }

private:
  /** @brief Record the first failure by its importance: a blocker beats the bin beats reach. */
  struct Failures
  {
    bool reached = false;
    std::string ik_why;
    std::string blocker;
    std::string other;  // something not movable in the way (bin, table, joint limits)
  };
  HandPose fail(const Failures& f, TaskReport::Outcome unreachable, const std::string& what) const;
  bool lineFree(const std::vector<ArmState>& path, const std::string& grasped, Contact* c);
  /** `self`: the object picked or placed, which its own hand pose touching is no blocker of */
  void note(Failures& f, const Contact& c, const std::string& self = "") const;
  /** @brief The openings to try around an object `width` across, widest first: its width plus the
   *  finger clearance on each side (at most the gripper's opening), then 2 mm narrower each, and the
   *  narrowest, with the least clearance, last (a tight compartment may leave room for that only). */
  std::vector<double> openings(double width, double max_width) const;

  ArmModel arm_;
  Kinematics ik_;
  workcell_description::ComponentTypes types_;
  workcell_description::Workcell workcell_;
  CollisionWorld& world_;
  PickPlaceParams params_;
  std::string hand_;
};

}  // namespace tlrps_control
