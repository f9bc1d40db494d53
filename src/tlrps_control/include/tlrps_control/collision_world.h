// TLRPS's collision world (no ROS): the Bullet scene of what the world model believes, for checking
// configurations and motions before the arm makes them. Queries name what would be hit.
#pragma once

#include "tlrps_control/geometry.h"
#include "tlrps_control/world_model.h"

#include <map>
#include <set>
#include <string>

namespace tlrps_control
{
class CollisionWorld
{
public:
  /** @brief penetration: as Scene's. step (m, 0: none): motionValid also checks a motion at states
   *  no point of the arm or what it holds moves more than this between, so that between two states
   *  found free the arm comes at most half a step into anything; where the arm is `stride` (m) clear
   *  of everything the next state checked is a stride's sweep on. */
  CollisionWorld(const ArmModel& arm, const workcell_description::ComponentTypes& types,
                 const workcell_description::Workcell& workcell, double penetration = 2e-4, double step = 0.0,
                 double stride = 0.003);

  /** @brief Take the world model's objects: each at rest where the model believes it (stacking included).
   *  An unseen obstacle under an object the model did not have near it when it was marked goes: the
   *  camera now sees what the arm ran into (a spare put down where the arm was going, seen only after). */
  void sync(const WorldModel& model);

  /** @brief Something the arm ran into at (x y) that the world model does not have (a part under
   *  another, which the camera above cannot see): a vertical cylinder of radius up to height (m), an
   *  obstacle for every check until plant time `until`. Its id ("unseen-<k>") is returned. */
  std::string markUnseen(double x, double y, double radius, double height, double until);
  /** @brief Take away the unseen obstacle id (nothing if there is none). */
  void removeUnseen(const std::string& id);
  /** @brief Take away the unseen obstacles whose time is up. */
  void expireUnseen(double now);
  /** @brief Whether id is one of the unseen obstacles. */
  bool unseen(const std::string& id) const
  {
    return unseen_.count(id) > 0;
  }
  std::size_t unseenCount() const
  {
    return unseen_.size();
  }

  /** @brief The arm holds this object, at this pose in the hand frame ("" for nothing). */
  void attach(const std::string& id, const Eigen::Isometry3d& in_hand = Eigen::Isometry3d::Identity());

  /** @brief True if s is within the limits and touches nothing; otherwise fills contact. */
  bool valid(const ArmState& s, Contact* contact = nullptr, const std::string& grasped = "");

  /** @brief The world model's object nearest to the arm (or what it holds) at s, within `within` m, a touch
   *  however shallow included, leaving out `exclude`, the unseen obstacles and the workcell; "" if none.
   *  The arm stopped at contact where valid() finds nothing: what it touched is this, most likely. */
  std::string nearestObject(const ArmState& s, double within, const std::set<std::string>& exclude,
                            const std::string& grasped = "");

  /** @brief Check the straight joint-space motion a -> b at steps of at most `resolution` rad per joint
   *  (and of at most the step for any point of the arm, with one).
   *  On the first invalid state returns false with the contact and the last valid state before it.
   *  `recheck`: the motion was found valid at other states along it (a plan), and only a change of
   *  the world is to stop it: checked at the joint resolution alone, and contacts up to half a step
   *  deep are let pass (between two states the plan checked the arm may come that far into
   *  something without touching anything but it). */
  bool motionValid(const ArmState& a, const ArmState& b, double resolution, Contact* contact = nullptr,
                   ArmState* last_valid = nullptr, const std::string& grasped = "", bool recheck = false);

  /** @brief The most any point of the arm or what it holds moves, per radian of each axis (m/rad):
   *  a bound over the arm's workspace (the links beyond the axis, the fingers and a held part); zeros
   *  without a check step. */
  const std::vector<double>& levers() const
  {
    return levers_;
  }

  /** @brief Number of single-configuration checks made so far (for benchmarks). */
  long checks() const
  {
    return checks_;
  }
  Scene& scene()
  {
    return scene_;
  }
  const Scene& scene() const
  {
    return scene_;
  }

private:
  // valid() with the parts flagged in `only` alone (Scene::check's), all for nullptr
  bool validOnly(const ArmState& s, Contact* contact, const std::string& grasped, const std::vector<bool>* only);
  ArmModel arm_;
  workcell_description::ComponentTypes types_;
  Scene scene_;
  std::map<std::string, std::string> present_;  // object id -> type
  struct Unseen
  {
    double until, x, y, radius;
    std::set<std::string> near;  // the objects the model had over or beside it when it was marked
  };
  std::map<std::string, Unseen> unseen_;        // unseen obstacle id -> it
  std::map<std::string, std::pair<double, double>> where_;  // object id -> (x, y) at the last sync
  int unseen_count_ = 0;
  long checks_ = 0;
  double step_ = 0.0;
  double stride_ = 0.0;
  std::vector<double> levers_;
};

}  // namespace tlrps_control
