// Motion planning for the Alpha I (no ROS). The direct path is tried first; then, for a hand pointing
// down, up, over and down: straight up from the start to a transit height, across, and straight down
// to the goal (the way out of a compartment and into another, through no wall), at each of a few
// heights; then OMPL, which plans in the 5-D joint space of the arm behind this adapter, with TLRPS's
// collision world as its validity checker. OMPL's paths are simplified; every path is checked at a
// fine resolution and timed within the joint velocity limits.
#pragma once

#include "tlrps_control/collision_world.h"

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace ompl
{
namespace base
{
class Planner;
class SpaceInformation;
}  // namespace base
}  // namespace ompl
#include <vector>

namespace tlrps_control
{
/** @brief Parameters of the planner, with their defaults. */
struct PlannerParams
{
  std::string planner = "RRTConnect";  // one of plannerNames(): RRTConnect | RRT | PRM; others are refused
  double timeout = 1.0;                // s of planning per query
  double resolution = 0.01;            // rad: the largest joint step between checked states
  // m of the tool point: the heights tried for up, over and down before OMPL (empty: OMPL only)
  std::vector<double> transit_heights{ 0.10, 0.13, 0.16 };
  double line_step = 0.01;  // m between the configurations of a line straight up or down
  bool simplify = true;
  unsigned int seed = 1;               // OMPL's random seed, so that runs repeat
};

/** @brief The names of the OMPL planners TLRPS can use (PlannerParams::planner). A new planner is one
 *  entry of the table in planner.cpp. */
std::vector<std::string> plannerNames();

/** @brief A planned motion: waypoints, from the start, and when to reach each. */
struct Plan
{
  /** @brief Why there is no plan: code branches on this, people read `why`. */
  enum Failure
  {
    NONE,              // ok
    START_IN_CONTACT,  // the start itself collides (`contact` says with what)
    GOAL_IN_CONTACT,   // the goal itself collides (`contact`)
    NO_PATH,           // OMPL found no collision-free path in time
    PATH_IN_CONTACT,   // every path found touched something at the fine check resolution (`contact`)
  };
  bool ok = false;
  Failure failure = NONE;
  bool direct = false;          // the straight joint-space path was free
  bool transit = false;         // up, over and down (no OMPL)
  std::vector<ArmState> waypoints;
  std::vector<double> times;    // s from the start, within the velocity limits
  std::string why;              // when not ok: what is in the way, or that no path was found
  Contact contact;              // when the start or the goal itself is in contact
  double planning_time = 0.0;   // s
};

class Planner
{
public:
  /** @brief Throws std::invalid_argument, naming the known planners, for an unknown planner name.
   *  ik: the arm's kinematics in the table frame, for up, over and down (null: not tried). */
  Planner(CollisionWorld& world, const ArmModel& arm, const PlannerParams& params = PlannerParams(),
          const Kinematics* ik = nullptr);

  /** @brief A collision-free motion from start to goal (the fingers stay as in start). */
  Plan plan(const ArmState& start, const ArmState& goal, const std::string& grasped = "");

  /** @brief Times for the waypoints: each segment as fast as the slowest joint allows. */
  std::vector<double> timeParameterise(const std::vector<ArmState>& waypoints) const;

private:
  /** @brief Up from start, across at a transit height, down to goal: the first free one, into p. */
  bool upOverDown(const ArmState& start, const ArmState& goal, const std::string& grasped, Plan* p);
  /** @brief The configurations straight up from s to height h (none when s is that high already);
   *  false when the hand does not point down or the line leaves the arm's reach. */
  bool lineUp(const ArmState& s, double h, std::vector<ArmState>* out) const;

  CollisionWorld& world_;
  ArmModel arm_;
  PlannerParams params_;
  std::optional<Kinematics> ik_;
  std::function<std::shared_ptr<ompl::base::Planner>(const std::shared_ptr<ompl::base::SpaceInformation>&)> make_;
};

}  // namespace tlrps_control
