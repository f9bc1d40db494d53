#include "tlrps_control/pick_place.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace tlrps_control
{
namespace
{
const double DEG = M_PI / 180.0;

double mod180(double a)
{
  a = std::fmod(a, 180.0);
  return a < 0.0 ? a + 180.0 : a;
}

/** @brief Distance between two undirected directions (degrees, 0..90). */
double axisDiff(double a, double b)
{
  const double d = mod180(a - b);
  return std::min(d, 180.0 - d);
}

double yawOf(const Eigen::Isometry3d& t)
{
  return std::atan2(t.linear()(1, 0), t.linear()(0, 0)) / DEG;
}

/** @brief A found hand pose: the opening direction and widths, the line down and the object. */
HandPose found(double opening_deg, double width, double held_width, const std::vector<ArmState>& down,
               const Eigen::Isometry3d& object)
{
  HandPose h;
  h.ok = true;
  h.opening_deg = opening_deg;
  h.width = width;
  h.held_width = held_width;
  h.above = down.front();
  h.at = down.back();
  h.down = down;
  h.object = object;
  return h;
}

bool movable(const std::string& object)
{
  return !object.empty() && object != "bin" && object != "table" && object != "joint limits";
}
}  // namespace

PickPlace::PickPlace(const ArmModel& arm, const Kinematics& ik, const workcell_description::ComponentTypes& types,
                     const workcell_description::Workcell& workcell, CollisionWorld& world,
                     const PickPlaceParams& params)
  : arm_(arm), ik_(ik), types_(types), workcell_(workcell), world_(world), params_(params), hand_(arm.finger().parent)
{
}

std::vector<ArmState> PickPlace::line(double x, double y, double z_from, double z_to, double opening_deg,
                                      double finger) const
{
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(z_to - z_from) / params_.line_step)));
  std::vector<ArmState> path;
  for (int k = 0; k <= n; ++k)
  {
    const IkResult r = ik_.topDown(x, y, z_from + (z_to - z_from) * k / n, opening_deg, finger);
    if (!r.ok)
      return {};
    path.push_back(r.state);
  }
  return path;
}

bool PickPlace::lineFree(const std::vector<ArmState>& path, const std::string& grasped, Contact* c)
{
  for (std::size_t i = 1; i < path.size(); ++i)
  {
    // the last segment ends at the grasp itself, where the fingers may touch the object they close on
    const std::string g = i + 1 == path.size() ? grasped : "";
    if (!world_.motionValid(path[i - 1], path[i], 0.01, c, nullptr, g))
      return false;
  }
  return true;
}

std::vector<double> PickPlace::openings(double width, double max_width) const
{
  std::vector<double> w;
  const double narrowest = width + 2.0 * params_.min_clearance;
  for (double o = std::min(width + 2.0 * params_.finger_clearance, max_width); o >= narrowest - 1e-9; o -= 0.002)
    w.push_back(o);
  if (narrowest <= max_width + 1e-9 && (w.empty() || w.back() > narrowest + 1e-4))
    w.push_back(narrowest);
  return w;
}

void PickPlace::note(Failures& f, const Contact& c, const std::string& self) const
{
  if (movable(c.object) && c.object != self)
  {
    if (f.blocker.empty())
      f.blocker = c.object;
  }
  else if (f.other.empty())
    f.other = (c.link.empty() ? std::string("the arm") : c.link) + " would touch " + c.object;
}

HandPose PickPlace::fail(const Failures& f, TaskReport::Outcome unreachable, const std::string& what) const
{
  HandPose h;
  if (!f.blocker.empty())
  {
    h.failure = TaskReport::COLLISION;
    h.blocker = f.blocker;
    h.why = f.blocker + " is in the way of every hand pose to " + what;
  }
  else
  {
    h.failure = unreachable;
    h.why = f.reached ? "no hand pose to " + what + " is free: " + f.other : "cannot reach " + what + ": " + f.ik_why;
  }
  return h;
}

HandPose PickPlace::pick(const std::string& id, const std::string& type,
                         const std::function<bool(const HandPose&)>& accept, const std::vector<double>& avoid_deg)
{
  Eigen::Isometry3d obj;
  const auto ty = types_.find(type);
  if (ty == types_.end() || !world_.scene().objectPose(id, &obj))
  {
    HandPose h;
    h.failure = TaskReport::UNREACHABLE_OBJECT;
    h.why = id + " is not in the collision world";
    return h;
  }
  const double x = obj.translation().x(), y = obj.translation().y();
  const double theta = yawOf(obj);
  const double top = obj.translation().z() + ty->second.height() / 2.0;
  const double z_above = std::max(params_.approach_height, top + 0.045);
  const bool in_bin = workcell_.compartmentAt(x, y) != nullptr;

  // candidate directions: a regular fan plus the ones the shape's symmetry makes narrowest
  std::vector<double> dirs;
  for (double d = 0.0; d < 180.0; d += params_.direction_step)
    dirs.push_back(d);
  for (double d : { 0.0, 30.0, 60.0, 90.0, 120.0, 150.0 })
    dirs.push_back(mod180(theta + d));
  std::vector<std::tuple<long, double, double, double>> order;  // width (0.1 mm), bin misalignment, dir, width
  const double max_width = 2.0 * arm_.finger().upper;
  for (double d : dirs)
  {
    const double e = ty->second.extentAcross(theta, d);
    if (e + 2.0 * params_.min_clearance > max_width)
      continue;
    const double misalign = in_bin ? std::min(axisDiff(d, workcell_.theta), axisDiff(d, workcell_.theta + 90.0)) : 0.0;
    order.emplace_back(std::lround(e * 1e4), std::round(misalign), d, e);
  }
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end(),
                          [](const auto& a, const auto& b) { return axisDiff(std::get<2>(a), std::get<2>(b)) < 0.5; }),
              order.end());
  const std::size_t directions = order.size();
  order.erase(std::remove_if(order.begin(), order.end(),
                             [&](const auto& c) {
                               for (double a : avoid_deg)
                                 if (axisDiff(std::get<2>(c), a) < 5.0)
                                   return true;
                               return false;
                             }),
              order.end());
  // and the directions farthest across from those come first (by 30 degree bands, the narrowest first
  // within a band): a finger that came down on the object's rim across one direction lands on it
  // across the nearby ones too, and clears it best at right angles
  if (!avoid_deg.empty())
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
      const auto band = [&](double d) {
        double nearest = 90.0;
        for (double v : avoid_deg)
          nearest = std::min(nearest, axisDiff(d, v));
        return static_cast<int>(nearest / 30.0);
      };
      return band(std::get<2>(a)) > band(std::get<2>(b));
    });

  // grasp heights, deepest first: where walls or neighbours keep the finger tips out of a shallow
  // compartment (the small parts of a breadboard), the fingers close higher up the object
  std::vector<double> depths{ params_.grasp_below_top };
  for (double g = params_.grasp_below_top - 0.003; g >= params_.grasp_below_top_min - 1e-9; g -= 0.003)
    depths.push_back(g);

  Failures f;
  bool declined = false;
  if (order.empty())
    f.ik_why = directions > 0 ? "the fingers came down on it in every direction they fit across it"
                              : "it is wider than the gripper opens";
  for (const double g : depths)
  {
    for (const auto& cand : order)
    {
      const double z_at = top - g;
      const double d = std::get<2>(cand), e = std::get<3>(cand);
      // the tool point goes over the middle of the outline across the fingers, not the centroid
      double lo, hi;
      ty->second.extentRange(theta, d, &lo, &hi);
      const double gx = x + 0.5 * (lo + hi) * std::cos(d * DEG), gy = y + 0.5 * (lo + hi) * std::sin(d * DEG);
      for (const double w : openings(e, max_width))
      {
        const IkResult r = ik_.topDown(gx, gy, z_at, d, w / 2.0);
        if (!r.ok)
        {
          f.ik_why = r.why;
          break;  // the width does not change the reach
        }
        f.reached = true;
        Contact c;
        if (!world_.valid(r.state, &c, id))
        {
          note(f, c, id);
          continue;  // narrower may clear a wall or a neighbour
        }
        const std::vector<ArmState> down = line(gx, gy, z_above, z_at, d, w / 2.0);
        if (down.empty())
        {
          f.ik_why = "the approach from above at " + std::to_string(z_above) + " m is out of reach";
          f.reached = false;
          break;
        }
        if (!lineFree(down, id, &c))
        {
          note(f, c, id);
          continue;
        }
        const HandPose h = found(d, w, e, down, obj);
        if (!accept || accept(h))
          return h;
        declined = true;
        break;  // another width holds the object the same way: try another direction or height
      }
    }
  }
  HandPose none = fail(f, TaskReport::UNREACHABLE_OBJECT, "grasp " + id);
  none.declined = declined;
  return none;
}

HandPose PickPlace::place(const std::string& id, const std::string& type, const Eigen::Isometry3d& in_hand,
                          double held_width, double x, double y, const std::string& compartment, double prefer_deg)
{
  HandPose none;
  none.failure = TaskReport::UNREACHABLE_LOCATION;
  const auto ty = types_.find(type);
  if (ty == types_.end())
  {
    none.why = "unknown type " + type;
    return none;
  }
  const double h = ty->second.height();
  // where the object's centre is below the tool point while held (the hand points down)
  const IkResult ref = ik_.topDown(x, y, params_.approach_height, prefer_deg, held_width / 2.0);
  if (!ref.ok)
  {
    none.why = "cannot reach (" + std::to_string(x) + ", " + std::to_string(y) + "): " + ref.why;
    return none;
  }
  const auto ref_poses = world_.scene().linkPoses(ref.state);
  const double below = ik_.tool(ref.state).translation().z() - (ref_poses.at(hand_) * in_hand).translation().z();
  const double z_at = h / 2.0 + params_.release_gap + below;
  const double z_above = std::max(params_.approach_height, z_at + 0.03);

  std::vector<double> dirs;
  if (!compartment.empty())
  {
    dirs = { mod180(workcell_.theta), mod180(workcell_.theta + 90.0) };
    if (axisDiff(dirs[1], prefer_deg) < axisDiff(dirs[0], prefer_deg))
      std::swap(dirs[0], dirs[1]);
  }
  else
    for (double k : { 0.0, 30.0, -30.0, 60.0, -60.0, 90.0 })
      dirs.push_back(mod180(prefer_deg + k));

  Eigen::Isometry3d saved;
  const bool had = world_.scene().objectPose(id, &saved);
  const std::string was_attached = world_.scene().attached();
  const Eigen::Isometry3d was_in_hand = world_.scene().inHand();
  const double max_width = 2.0 * arm_.finger().upper;
  Failures f;
  HandPose chosen;
  for (double d : dirs)
  {
    // the object may sit off the tool point (a triangle by 5 mm): on the table aim its centre at (x y)
    const IkResult r0 = ik_.topDown(x, y, z_at, d, held_width / 2.0);
    if (!r0.ok)
    {
      f.ik_why = r0.why;
      continue;
    }
    const Eigen::Vector3d off = (world_.scene().linkPoses(r0.state).at(hand_) * in_hand).translation() -
                                ik_.tool(r0.state).translation();
    // in a compartment the fingers' middle goes to its centre, where the walls leave them most room
    const double tx = compartment.empty() ? x - off.x() : x, ty_ = compartment.empty() ? y - off.y() : y;
    const std::vector<ArmState> down = line(tx, ty_, z_above, z_at, d, held_width / 2.0);
    if (down.empty())
    {
      f.ik_why = "the line down to (" + std::to_string(x) + ", " + std::to_string(y) + ") is out of reach";
      continue;
    }
    f.reached = true;
    Contact c;
    world_.attach(id, in_hand);
    const bool free_down = world_.valid(down.back(), &c) && lineFree(down, "", &c);
    const Eigen::Isometry3d released = world_.scene().linkPoses(down.back()).at(hand_) * in_hand;
    world_.attach("");
    if (!free_down)
    {
      note(f, c);
      continue;
    }
    // open the fingers around the released object: as wide as the clearance asks, narrower where walls
    // or neighbours are, and then one step narrower still if that is free too, so that a neighbour
    // seen a little elsewhere by the next picture is not touched on the way up
    world_.scene().setObject(id, type, released);
    std::vector<double> free_widths;
    bool narrowed = false;
    for (const double w : openings(held_width, max_width))
    {
      if (free_widths.size() >= 2)
        break;
      std::vector<ArmState> up(down.rbegin(), down.rend());
      for (auto& s : up)
        s.finger = w / 2.0;
      if (!world_.valid(up.front(), &c, id) || !lineFree(up, "", &c))
      {
        note(f, c);
        narrowed = true;
        continue;
      }
      free_widths.push_back(w);
      if (!narrowed)
        break;  // nothing is near: the widest
    }
    if (!free_widths.empty())
      chosen = found(d, free_widths.back(), held_width, down, released);
    if (chosen.ok)
      break;
  }
  if (had)
    world_.scene().setObject(id, type, saved);
  world_.attach(was_attached, was_in_hand);  // as it was: the hand may hold this very object
  if (chosen.ok)
    return chosen;
  const std::string where = compartment.empty() ? "(" + std::to_string(x) + ", " + std::to_string(y) + ")" : compartment;
  return fail(f, TaskReport::UNREACHABLE_LOCATION, "release " + id + " at " + where);
}

}  // namespace tlrps_control
