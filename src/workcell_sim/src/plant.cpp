#include "workcell_sim/plant.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <set>
#include <cstdio>
#include <sstream>

namespace workcell_sim
{
namespace
{
const double DEG = M_PI / 180.0;

Eigen::Isometry3d objectPose(const PlantObject& o)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = o.position;
  t.linear() = Eigen::AngleAxisd(o.theta * DEG, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

bool finite(double a, double b, double c)
{
  return std::isfinite(a) && std::isfinite(b) && std::isfinite(c);
}
}  // namespace

Plant::Plant(const ArmModel& arm, const workcell_description::ComponentTypes& types,
             const workcell_description::Workcell& workcell, const PlantParams& params)
  : arm_(arm), types_(types), workcell_(workcell), params_(params), scene_(arm, types, workcell, params.penetration)
{
  // the finger pads in the hand frame, from the finger link's collision box
  for (const auto& ls : arm_.shapes())
    if (ls.link == arm_.finger().child)
    {
      const double root = arm_.finger().origin.translation().x();
      pad_x_min_ = root + ls.origin.translation().x() - ls.size.x() / 2.0;
      pad_x_max_ = root + ls.origin.translation().x() + ls.size.x() / 2.0;
      pad_half_z_ = ls.size.z() / 2.0;
    }
  state_.finger = arm_.finger().upper;  // start open
  scene_.pose(state_);
}

Plant::~Plant() = default;

PlantObject& Plant::get(const std::string& id)
{
  auto it = objects_.find(id);
  if (it == objects_.end())
    throw PlantError("unknown object '" + id + "'");
  return it->second;
}

LinkPoses Plant::linkPoses(const ArmState& s) const
{
  return scene_.linkPoses(s);
}

void Plant::syncObject(const PlantObject& o)
{
  scene_.setObject(o.id, o.type, objectPose(o));
}

void Plant::placeAtRest(PlantObject& o)
{
  o.position.z() = scene_.restHeight(o.id, objectPose(o));
  syncObject(o);
}

void Plant::slideOffEdge(PlantObject& o)
{
  const auto& ty = types_.at(o.type);
  const double h = ty.height();
  if (o.position.z() <= h / 2.0 + 1e-3)
    return;  // on the table (or a compartment's floor)
  // what it rests on: the object whose top is just under its bottom, its outline reaching under it
  const double bottom = o.position.z() - h / 2.0;
  // (of several, the nearest: the one most under its centre)
  const PlantObject* under = nullptr;
  double nearest = 1e9;
  for (const auto& kv : objects_)
  {
    const PlantObject& k = kv.second;
    if (k.id == o.id || k.held)
      continue;
    const double top = k.position.z() + types_.at(k.type).height() / 2.0;
    const double reach = (ty.footprint() + types_.at(k.type).footprint()) / 2.0;
    const double d = std::hypot(k.position.x() - o.position.x(), k.position.y() - o.position.y());
    if (std::abs(top - bottom) < 2e-3 && d < reach && d < nearest)
    {
      under = &k;
      nearest = d;
    }
  }
  if (!under)
    return;  // on a wall's top, say: as it is
  const auto& uty = types_.at(under->type);
  double inscribed = 1e9;
  for (double d = 0.0; d < 180.0; d += 15.0)
    inscribed = std::min(inscribed, uty.extentAcross(under->theta, d) / 2.0);
  const Eigen::Vector2d off(o.position.x() - under->position.x(), o.position.y() - under->position.y());
  if (off.norm() <= inscribed || off.norm() < 1e-9)
    return;  // its centre over the other's top: it stays stacked
  const Eigen::Vector2d dir = off.normalized();
  const Eigen::Vector3d start = o.position;
  for (double s = 0.002; s <= params_.slide_reach + 1e-9; s += 0.002)
  {
    const double x = start.x() + s * dir.x(), y = start.y() + s * dir.y();
    if (!workcell_.onTable(x, y))
      break;
    o.position = Eigen::Vector3d(x, y, 0.5);
    syncObject(o);
    placeAtRest(o);
    if (o.position.z() <= h / 2.0 + 1e-3)
      return;  // slid off onto the table
  }
  o.position = start;  // nowhere to slide to (a crowded spot): it stays where it came to rest
  syncObject(o);
}

void Plant::updateInstallation(PlantObject& o)
{
  const std::string before = o.compartment;
  o.compartment.clear();
  if (o.held)
    return;
  const auto* c = workcell_.compartmentAt(o.position.x(), o.position.y());
  const double h = types_.at(o.type).height();
  if (!c || !c->acceptsType(o.type) || o.position.z() > h / 2.0 + 0.002)
    return;  // not in a compartment, not accepted, or lying on something else
  for (const auto& kv : objects_)
    if (kv.first != o.id && kv.second.compartment == c->id)
      return;  // the compartment already holds a component
  o.compartment = c->id;
  if (before != o.compartment)
    o.installed_at = time_;
}

std::string Plant::addObject(const std::string& type, double x, double y, double theta)
{
  if (!types_.count(type))
    throw PlantError("unknown component type '" + type + "'");
  if (!finite(x, y, theta))
    throw PlantError("the pose (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(theta) +
                     ") is not finite");
  if (!workcell_.onTable(x, y))
    throw PlantError("(" + std::to_string(x) + ", " + std::to_string(y) + ") is off the table");
  keepClearOfHand(type, x, y);
  const std::string id = type + "-" + std::to_string(++counters_[type]);
  PlantObject o;
  o.id = id;
  o.type = type;
  o.position = Eigen::Vector3d(x, y, 0.5);
  o.theta = theta;
  scene_.setObject(id, type, objectPose(o));
  placeAtRest(o);
  slideOffEdge(o);
  Contact c;
  if (inCollision(state_, &c) && c.object == id)
  {
    scene_.removeObject(id);
    throw PlantError("an object at (" + std::to_string(x) + ", " + std::to_string(y) + ") would be inside the arm's " +
                     c.link);
  }
  updateInstallation(o);
  objects_[id] = o;
  return id;
}

void Plant::keepClearOfHand(const std::string& type, double x, double y) const
{
  const Eigen::Vector3d tool = linkPoses(state_).at("tool_link").translation();
  const double reach = types_.at(type).footprint() / 2.0 + params_.hand_clearance;
  if (tool.z() < params_.hand_clear_height && std::hypot(tool.x() - x, tool.y() - y) < reach)
    throw PlantError("(" + std::to_string(x) + ", " + std::to_string(y) +
                     ") is at the gripper, which is working there: nobody puts a part into a working hand");
}

void Plant::removeObject(const std::string& id)
{
  PlantObject& o = get(id);
  if (o.held)
    throw PlantError("'" + id + "' is in the gripper; it cannot be removed");
  scene_.removeObject(id);
  objects_.erase(id);
  if (grasping_ == id)
    grasping_.clear();
}

void Plant::moveObject(const std::string& id, double x, double y, double theta)
{
  PlantObject& o = get(id);
  if (o.held)
    throw PlantError("'" + id + "' is in the gripper; it cannot be moved");
  if (!finite(x, y, theta))
    throw PlantError("the pose is not finite");
  if (!workcell_.onTable(x, y))
    throw PlantError("(" + std::to_string(x) + ", " + std::to_string(y) + ") is off the table");
  keepClearOfHand(o.type, x, y);
  const PlantObject before = o;
  o.position = Eigen::Vector3d(x, y, 0.5);
  o.theta = theta;
  o.compartment.clear();
  syncObject(o);
  placeAtRest(o);
  slideOffEdge(o);
  Contact c;
  if (inCollision(state_, &c) && c.object == id)
  {
    o = before;
    syncObject(o);
    throw PlantError("(" + std::to_string(x) + ", " + std::to_string(y) + ") would put " + id + " inside the arm's " +
                     c.link);
  }
  updateInstallation(o);
}

void Plant::breakObject(const std::string& id)
{
  get(id).failed = true;
}

void Plant::followTrajectory(const std::vector<TrajectoryPoint>& points)
{
  if (points.empty())
    throw PlantError("the trajectory has no points");
  double last = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    const auto& p = points[i];
    if (p.q.size() != arm_.axes().size())
      throw PlantError("point " + std::to_string(i) + " has " + std::to_string(p.q.size()) + " positions, not " +
                       std::to_string(arm_.axes().size()));
    if (!std::isfinite(p.time) || p.time < last)
      throw PlantError("point " + std::to_string(i) + ": time_from_start must be finite and not decrease");
    ArmState s;
    s.q = p.q;
    s.finger = state_.finger;
    if (!arm_.withinLimits(s))
      throw PlantError("point " + std::to_string(i) + " is outside the joint limits or not finite");
    last = p.time;
  }
  trajectory_ = points;
  trajectory_time_ = 0.0;
  stopped_by_ = Contact();
  beginMotion();
}

void Plant::stop()
{
  trajectory_.clear();
}

void Plant::setGripper(double opening)
{
  const bool close = !(opening > 0.0);
  const std::string held_before = held_;
  if (!close && !held_.empty())
  {
    PlantObject& o = objects_.at(held_);
    const Eigen::Isometry3d pose = linkPoses(state_).at(arm_.finger().parent) * held_in_hand_;
    o.position = pose.translation();
    o.theta = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) / DEG;
    o.held = false;
    held_.clear();
    scene_.attach("");
    syncObject(o);
    placeAtRest(o);
    updateInstallation(o);
  }
  const std::string released = close ? "" : held_before;
  closing_ = close;
  finger_target_ = close ? arm_.finger().lower : std::min(opening / 2.0, arm_.finger().upper);
  finger_stopped_ = false;
  // the fingers part from the object they let go: it may touch them until they have stopped
  grasping_ = released;
  beginMotion();
}

std::string Plant::graspCandidate(const LinkPoses& poses, double finger, double* width, double* centre) const
{
  const Eigen::Isometry3d& hand = poses.at(arm_.finger().parent);
  const Eigen::Vector3d along = hand.linear().col(0);
  if (along.dot(-Eigen::Vector3d::UnitZ()) < params_.upright_tolerance)
    return "";  // grasps are from above: the fingers must point down
  const Eigen::Vector3d across = hand.linear().col(1);
  const Eigen::Isometry3d inv = hand.inverse();
  std::string best;
  double best_score = 1e9;
  for (const auto& kv : objects_)
  {
    const PlantObject& o = kv.second;
    if (o.held)
      continue;
    const Eigen::Vector3d p = inv * o.position;
    const double h = types_.at(o.type).height();
    const double overlap = std::min(p.x() + h / 2.0, pad_x_max_) - std::max(p.x() - h / 2.0, pad_x_min_);
    if (overlap < params_.pad_overlap || std::abs(p.z()) > pad_half_z_)
      continue;
    double lo, hi;
    types_.at(o.type).extentRange(o.theta, std::atan2(across.y(), across.x()) / DEG, &lo, &hi);
    if (p.y() + hi > finger + 1e-4 || p.y() + lo < -finger - 1e-4)
      continue;  // not between the fingers
    const double score = std::abs(p.y()) + std::abs(p.z());
    if (score < best_score)
    {
      best_score = score;
      best = o.id;
      *width = hi - lo;
      *centre = (lo + hi) / 2.0;
    }
  }
  return best;
}

bool Plant::inCollision(const ArmState& s, Contact* contact)
{
  return scene_.check(s, contact, grasping_);
}

void Plant::setArm(const ArmState& s)
{
  if (!arm_.withinLimits(s))
    throw PlantError("the configuration is outside the joint limits");
  Contact c;
  if (inCollision(s, &c))
  {
    scene_.pose(state_);
    throw PlantError("the configuration collides: " + c.link + " with " + c.object);
  }
  state_ = s;
}

void Plant::step(double dt)
{
  time_ += dt;
  ArmState next = state_;
  if (!trajectory_.empty())
  {
    const TrajectoryPoint& wp = trajectory_.front();
    double t_limit = 0.0;
    for (std::size_t j = 0; j < next.q.size(); ++j)
      t_limit = std::max(t_limit, std::abs(wp.q[j] - next.q[j]) / arm_.axes()[j].velocity);
    const double t_asked = wp.time - trajectory_time_;
    const double t = std::max(t_limit, t_asked);
    const double frac = t <= dt ? 1.0 : dt / t;
    for (std::size_t j = 0; j < next.q.size(); ++j)
      next.q[j] += frac * (wp.q[j] - next.q[j]);
    trajectory_time_ += dt;
    if (frac >= 1.0)
      trajectory_.erase(trajectory_.begin());
  }
  bool grasp_now = false;
  bool releasing_done = false;
  if (!finger_stopped_)
  {
    const double lower = arm_.finger().lower, upper = arm_.finger().upper;
    if (closing_)
    {
      // the first object found between the closing fingers is the one they close on (its width and
      // where its outline's middle is are kept: the fingers push it to the middle as they close)
      if (held_.empty() && grasping_.empty())
        grasping_ = graspCandidate(linkPoses(state_), state_.finger, &grasp_width_, &grasp_centre_);
      const double target = grasping_.empty() ? lower : grasp_width_ / 2.0;
      next.finger = std::max(target, state_.finger - params_.finger_speed * dt);
      if (next.finger <= target + 1e-9)
      {
        finger_stopped_ = true;
        grasp_now = !grasping_.empty();
      }
    }
    else
    {
      const double d = finger_target_ - state_.finger;
      const double stepd = params_.finger_speed * dt;
      next.finger = std::abs(d) <= stepd ? finger_target_ : state_.finger + (d > 0 ? stepd : -stepd);
      next.finger = std::min(std::max(next.finger, lower), upper);
      finger_stopped_ = next.finger == finger_target_;
      if (finger_stopped_)
        releasing_done = true;
    }
  }
  // an arm that does not move cannot run into anything (what others put near it is checked as they
  // put it there)
  const bool still = next.q == state_.q && next.finger == state_.finger;
  Contact c;
  if (!still && inCollision(next, &c) && pressesIn(next, &c))
  {
    scene_.pose(state_);
    trajectory_.clear();
    finger_stopped_ = true;
    stopped_by_ = c;
    grasping_.clear();
    return;
  }
  state_ = next;
  if (releasing_done)
    grasping_.clear();
  if (grasp_now)
  {
    PlantObject& o = objects_.at(grasping_);
    const Eigen::Isometry3d hand = linkPoses(state_).at(arm_.finger().parent);
    held_in_hand_ = hand.inverse() * objectPose(o);
    held_in_hand_.translation().y() = -grasp_centre_;  // the closing fingers centre the object's outline
    held_ = o.id;
    scene_.attach(held_, held_in_hand_);
    o.held = true;
    o.compartment.clear();
    grasping_.clear();
  }
  if (!held_.empty())
  {
    PlantObject& o = objects_.at(held_);
    const Eigen::Isometry3d pose = linkPoses(state_).at(arm_.finger().parent) * held_in_hand_;
    o.position = pose.translation();
    o.theta = std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) / DEG;
    syncObject(o);
  }
}

void Plant::beginMotion()
{
  start_touches_ = scene_.contacts(state_, grasping_, params_.touching);
  start_touched_.clear();
  for (const auto& t : start_touches_)
    start_touched_.insert(t.first.second);
  start_poses_ = linkPoses(state_);
  start_held_ = held_.empty() ? Eigen::Vector3d::Zero() : objects_.at(held_).position;
}

bool Plant::pressesIn(const ArmState& next, Contact* contact)
{
  // A real arm stopped with a finger against a part can still rise along the part's side or back
  // away from it. Judged by the depth of the contact it could not: Bullet's penetration depth of two
  // convex shapes, and its normal, are no geometric figures (a finger that slides up a part's side,
  // or passes its rim, reads 1 to 10 mm deep from one step to the next, and so may the other finger
  // behind it). So a contact with something the motion began touching is judged by whether the link
  // (or the held object) came nearer to it than it was where the motion began: nearer to a part's
  // centre, lower over the table, or, for the bin's walls, along the normal the motion began touching
  // them by. Anything else is judged by the tolerance, as before.
  for (const auto& d : scene_.contacts(next, grasping_, 0.0))
  {
    if (d.second.distance >= -params_.penetration)
      continue;
    const std::string& link = d.first.first;
    const std::string& what = d.first.second;
    if (start_touched_.count(what))
    {
      const Eigen::Vector3d was = link == held_ ? start_held_ : start_poses_.at(link).translation();
      const Eigen::Vector3d& now = d.second.origin;
      double approach = 1.0;  // how much nearer, m
      const auto part = objects_.find(what);
      const auto touch = start_touches_.find(d.first);
      if (part != objects_.end())
        approach = (was - part->second.position).norm() - (now - part->second.position).norm();
      else if (what == "table")
        approach = was.z() - now.z();
      else if (touch != start_touches_.end())
        approach = -touch->second.normal.dot(now - was);
      if (approach <= params_.penetration)
        continue;
    }
    *contact = Contact{ link, what };
    return true;
  }
  return false;
}

PlantSnapshot Plant::snapshot() const
{
  PlantSnapshot s;
  s.time = time_;
  s.arm = state_;
  s.closing = closing_;
  s.finger_target = finger_target_;
  s.held = held_;
  s.held_in_hand = held_in_hand_;
  s.counters = counters_;
  for (const auto& kv : objects_)
    s.objects.push_back(kv.second);
  return s;
}

void Plant::restore(const PlantSnapshot& s)
{
  std::map<std::string, PlantObject> objects;
  for (const auto& o : s.objects)
  {
    if (!types_.count(o.type))
      throw PlantError("the snapshot's object " + o.id + " is of the unknown type '" + o.type + "'");
    if (!objects.emplace(o.id, o).second)
      throw PlantError("the snapshot has the object " + o.id + " twice");
  }
  if (!s.held.empty() && !objects.count(s.held))
    throw PlantError("the snapshot's hand holds " + s.held + ", which is not among its objects");
  if (!arm_.withinLimits(s.arm))
    throw PlantError("the snapshot's arm is outside the joint limits");
  for (const auto& kv : objects_)
    scene_.removeObject(kv.first);
  scene_.attach("");
  objects_ = objects;
  for (auto& kv : objects_)
  {
    kv.second.held = kv.first == s.held;
    syncObject(kv.second);
  }
  held_ = s.held;
  held_in_hand_ = s.held_in_hand;
  if (!held_.empty())
    scene_.attach(held_, held_in_hand_);
  counters_ = s.counters;
  state_ = s.arm;
  scene_.pose(state_);
  time_ = s.time;
  closing_ = s.closing;
  finger_target_ = s.finger_target;
  finger_stopped_ = true;
  grasping_.clear();
  trajectory_.clear();
  trajectory_time_ = 0.0;
  stopped_by_ = Contact();
  beginMotion();
}

namespace
{
std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string word(const std::string& s)
{
  return s.empty() ? "-" : s;
}
}  // namespace

std::string toText(const PlantSnapshot& s)
{
  std::ostringstream out;
  out << "workcell_sim plant 1\n";
  out << "time " << num(s.time) << "\n";
  out << "arm";
  for (double q : s.arm.q)
    out << " " << num(q);
  out << " " << num(s.arm.finger) << "\n";
  out << "gripper " << (s.closing ? 1 : 0) << " " << num(s.finger_target) << "\n";
  out << "held " << word(s.held);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      out << " " << num(s.held_in_hand.matrix()(r, c));
  out << "\n";
  for (const auto& kv : s.counters)
    out << "counter " << kv.first << " " << kv.second << "\n";
  for (const auto& o : s.objects)
    out << "object " << o.id << " " << o.type << " " << num(o.position.x()) << " " << num(o.position.y()) << " "
        << num(o.position.z()) << " " << num(o.theta) << " " << (o.failed ? 1 : 0) << " " << word(o.compartment)
        << " " << num(o.installed_at) << "\n";
  out << "end\n";
  return out.str();
}

PlantSnapshot snapshotFromText(const std::string& text)
{
  PlantSnapshot s;
  std::istringstream in(text);
  std::string line;
  int n = 0;
  bool header = false, end = false;
  auto bad = [&](const std::string& why) { return PlantError("plant state, line " + std::to_string(n) + ": " + why); };
  while (std::getline(in, line))
  {
    ++n;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (!header)
    {
      if (line != "workcell_sim plant 1")
        throw bad("not a plant state (the first line must be 'workcell_sim plant 1')");
      header = true;
      continue;
    }
    if (key == "time")
      ls >> s.time;
    else if (key == "arm")
    {
      s.arm.q.assign(5, 0.0);
      for (double& q : s.arm.q)
        ls >> q;
      ls >> s.arm.finger;
    }
    else if (key == "gripper")
    {
      int closing = 0;
      ls >> closing >> s.finger_target;
      s.closing = closing != 0;
    }
    else if (key == "held")
    {
      ls >> s.held;
      if (s.held == "-")
        s.held.clear();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
          ls >> s.held_in_hand.matrix()(r, c);
    }
    else if (key == "counter")
    {
      std::string type;
      int k = 0;
      ls >> type >> k;
      s.counters[type] = k;
    }
    else if (key == "object")
    {
      PlantObject o;
      int failed = 0;
      ls >> o.id >> o.type >> o.position.x() >> o.position.y() >> o.position.z() >> o.theta >> failed >>
          o.compartment >> o.installed_at;
      o.failed = failed != 0;
      if (o.compartment == "-")
        o.compartment.clear();
      s.objects.push_back(o);
    }
    else if (key == "end")
    {
      end = true;
      break;
    }
    else
      throw bad("unknown item '" + key + "'");
    if (ls.fail())
      throw bad("'" + line + "' is not a well-formed " + key);
  }
  if (!header)
    throw PlantError("plant state: empty");
  if (!end)
    throw PlantError("plant state: cut short (no 'end' line after line " + std::to_string(n) + ")");
  return s;
}

namespace
{
const char* const kStateMagic = "arm_sim state 1";
}

std::string savedStateToText(const SavedState& s)
{
  char head[96];
  std::snprintf(head, sizeof head, "saved_wall %.6f\ncounts %lu %lu\n", s.saved_wall, s.trajectories,
                s.gripper_commands);
  return std::string(kStateMagic) + "\nrun " + s.key + "\n" + head + toText(s.plant);
}

bool savedStateFromText(const std::string& text, const std::string& key, SavedState* out)
{
  std::istringstream in(text);
  std::string magic, run, saved_wall_line, counts_line;
  std::getline(in, magic);
  std::getline(in, run);
  if (magic != kStateMagic || run != "run " + key)
    return false;
  std::getline(in, saved_wall_line);
  std::getline(in, counts_line);
  SavedState s;
  s.key = key;
  if (std::sscanf(saved_wall_line.c_str(), "saved_wall %lf", &s.saved_wall) != 1 || !std::isfinite(s.saved_wall))
    throw PlantError("the state file's header is malformed: '" + saved_wall_line + "' is not 'saved_wall <seconds>'");
  if (std::sscanf(counts_line.c_str(), "counts %lu %lu", &s.trajectories, &s.gripper_commands) != 2)
    throw PlantError("the state file's header is malformed: '" + counts_line + "' is not 'counts <n> <n>'");
  const std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  s.plant = snapshotFromText(rest);
  *out = s;
  return true;
}

double carriedOnTime(const SavedState& s, double now_wall, double real_time_factor)
{
  const double away = std::max(0.0, now_wall - s.saved_wall);
  return real_time_factor > 0.0 ? s.plant.time + away * real_time_factor : s.plant.time;
}

std::vector<std::pair<std::string, bool>> Plant::health() const
{
  // once over the objects, then once over the compartments: arm_sim asks every step, and the large
  // breadboard's 100 compartments times its objects, asked so, held its runs to 33 x real time
  std::set<std::string> operating;
  for (const auto& kv : objects_)
    if (!kv.second.compartment.empty() && !kv.second.failed)
      operating.insert(kv.second.compartment);
  std::vector<std::pair<std::string, bool>> out;
  out.reserve(workcell_.compartments.size());
  for (const auto& c : workcell_.compartments)
    out.emplace_back(c.id, operating.count(c.id) > 0);
  return out;
}

}  // namespace workcell_sim
