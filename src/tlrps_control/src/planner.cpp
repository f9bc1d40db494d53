#include "tlrps_control/planner.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <stdexcept>
#include <cmath>
#include <mutex>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace tlrps_control
{
namespace
{
std::once_flag seeded;
}

namespace
{
using Make = std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)>;

template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si)
{
  return std::make_shared<P>(si);
}

/** @brief Every planner TLRPS can use, by name: a new one is an entry here. */
const std::vector<std::pair<std::string, Make>>& planners()
{
  static const std::vector<std::pair<std::string, Make>> p{
    { "RRTConnect", make<og::RRTConnect> },
    { "RRT", make<og::RRT> },
    { "PRM", make<og::PRM> },
  };
  return p;
}

Make plannerNamed(const std::string& name)
{
  std::string known;
  for (const auto& p : planners())
  {
    if (p.first == name)
      return p.second;
    known += (known.empty() ? "" : ", ") + p.first;
  }
  throw std::invalid_argument("unknown planner '" + name + "': use one of " + known);
}
}  // namespace

std::vector<std::string> plannerNames()
{
  std::vector<std::string> names;
  for (const auto& p : planners())
    names.push_back(p.first);
  return names;
}

Planner::Planner(CollisionWorld& world, const ArmModel& arm, const PlannerParams& params, const Kinematics* ik)
  : world_(world), arm_(arm), params_(params), make_(plannerNamed(params.planner))
{
  if (ik)
    ik_.emplace(*ik);
  std::call_once(seeded, [&] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // its "may slightly touch" warning: we re-check every path
    ompl::RNG::setSeed(params.seed);  // OMPL takes one seed per process, before its first generator
  });
}

std::vector<double> Planner::timeParameterise(const std::vector<ArmState>& w) const
{
  std::vector<double> times{ 0.0 };
  for (std::size_t i = 1; i < w.size(); ++i)
  {
    double t = 0.0;
    for (std::size_t j = 0; j < w[i].q.size(); ++j)
      t = std::max(t, std::abs(w[i].q[j] - w[i - 1].q[j]) / arm_.axes()[j].velocity);
    times.push_back(times.back() + t);
  }
  return times;
}

bool Planner::lineUp(const ArmState& s, double h, std::vector<ArmState>* out) const
{
  const Eigen::Isometry3d tool = ik_->tool(s);
  if (tool.linear().col(0).z() > -0.99)
    return false;  // the hand does not point down
  const double x = tool.translation().x(), y = tool.translation().y(), z = tool.translation().z();
  if (z >= h)
    return true;
  const double opening = std::atan2(tool.linear()(1, 1), tool.linear()(0, 1)) * 180.0 / M_PI;
  const int n = std::max(1, static_cast<int>(std::ceil((h - z) / params_.line_step)));
  const std::size_t roll = s.q.size() - 1;
  for (int k = 1; k <= n; ++k)
  {
    IkResult r = ik_->topDown(x, y, z + (h - z) * k / n, opening, s.finger);
    if (!r.ok)
      return false;
    // the fingers are alike: of the two wrist rolls that open them along the line, the one the start has
    for (const double turn : { M_PI, -M_PI })
    {
      ArmState t = r.state;
      t.q[roll] += turn;
      if (std::abs(t.q[roll] - s.q[roll]) < std::abs(r.state.q[roll] - s.q[roll]) && arm_.withinLimits(t))
        r.state = t;
    }
    out->push_back(r.state);
  }
  return true;
}

bool Planner::upOverDown(const ArmState& start, const ArmState& goal, const std::string& grasped, Plan* p)
{
  if (!ik_)
    return false;
  for (const double h : params_.transit_heights)
  {
    std::vector<ArmState> up, down;
    if (!lineUp(start, h, &up) || !lineUp(goal, h, &down))
      continue;
    std::vector<ArmState> path{ start };
    path.insert(path.end(), up.begin(), up.end());
    path.insert(path.end(), down.rbegin(), down.rend());
    path.push_back(goal);
    bool free = true;
    for (std::size_t i = 1; i < path.size() && free; ++i)
      free = world_.motionValid(path[i - 1], path[i], params_.resolution, nullptr, nullptr, grasped);
    if (free)
    {
      p->waypoints = std::move(path);
      return true;
    }
  }
  return false;
}

Plan Planner::plan(const ArmState& start, const ArmState& goal, const std::string& grasped)
{
  const auto t0 = std::chrono::steady_clock::now();
  Plan p;
  auto done = [&](Plan& r) -> Plan& {
    r.planning_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (r.ok)
      r.times = timeParameterise(r.waypoints);
    return r;
  };
  ArmState g = goal;
  g.finger = start.finger;
  if (!world_.valid(start, &p.contact, grasped))
  {
    p.failure = Plan::START_IN_CONTACT;
    p.why = "the start is in contact: " + p.contact.link + " with " + p.contact.object;
    return done(p);
  }
  if (!world_.valid(g, &p.contact, grasped))
  {
    p.failure = Plan::GOAL_IN_CONTACT;
    p.why = "the goal is in contact: " + p.contact.link + " with " + p.contact.object;
    return done(p);
  }
  if (world_.motionValid(start, g, params_.resolution, nullptr, nullptr, grasped))
  {
    p.ok = p.direct = true;
    p.waypoints = { start, g };
    return done(p);
  }
  if (upOverDown(start, g, grasped, &p))
  {
    p.ok = p.transit = true;
    return done(p);
  }

  const std::size_t n = arm_.axes().size();
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    bounds.setLow(j, arm_.axes()[j].lower);
    bounds.setHigh(j, arm_.axes()[j].upper);
  }
  space->setBounds(bounds);
  og::SimpleSetup ss(space);
  auto toArm = [&](const ob::State* s) {
    ArmState a = start;
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t j = 0; j < n; ++j)
      a.q[j] = v->values[j];
    return a;
  };
  ss.setStateValidityChecker([&](const ob::State* s) { return world_.valid(toArm(s), nullptr, grasped); });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(params_.resolution / space->getMaximumExtent());
  const auto si = ss.getSpaceInformation();
  ss.setPlanner(make_(si));
  ob::ScopedState<> s0(space), s1(space);
  for (std::size_t j = 0; j < n; ++j)
  {
    s0[j] = start.q[j];
    s1[j] = g.q[j];
  }
  ss.setStartAndGoalStates(s0, s1);
  // OMPL checks motions at its own resolution and its simplifier may cut a corner: every segment is
  // checked again at ours, and a path that fails is planned again while time is left
  const auto deadline = t0 + std::chrono::duration<double>(params_.timeout);
  for (int attempt = 0;; ++attempt)
  {
    const double left = std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
    if (attempt > 0 && left <= 0.0)
      return done(p);
    if (attempt > 0)
      ss.clear();
    const ob::PlannerStatus status = ss.solve(std::max(left, 0.0));
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
      p.failure = Plan::NO_PATH;
      p.why = "no collision-free path found in " + std::to_string(params_.timeout) + " s";
      return done(p);
    }
    if (params_.simplify)
      ss.simplifySolution();
    p.waypoints.clear();
    for (const auto* s : ss.getSolutionPath().getStates())
      p.waypoints.push_back(toArm(s));
    p.waypoints.front() = start;
    p.waypoints.back() = g;
    bool valid = true;
    for (std::size_t i = 1; i < p.waypoints.size() && valid; ++i)
      valid = world_.motionValid(p.waypoints[i - 1], p.waypoints[i], params_.resolution, &p.contact, nullptr, grasped);
    if (valid)
    {
      p.ok = true;
      p.failure = Plan::NONE;
      return done(p);
    }
    p.waypoints.clear();
    p.failure = Plan::PATH_IN_CONTACT;
    p.why = "the planned path touches " + p.contact.object + " at the check resolution";
  }
}

}  // namespace tlrps_control
