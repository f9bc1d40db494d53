#include "tlrps_control/collision_world.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tlrps_control
{
CollisionWorld::CollisionWorld(const ArmModel& arm, const workcell_description::ComponentTypes& types,
                               const workcell_description::Workcell& workcell, double penetration, double step,
                               double stride)
  : arm_(arm)
  , types_(types)
  , scene_(arm, types, workcell, penetration, step > 0.0 ? std::max(0.0, stride) : 0.0)
  , step_(std::max(0.0, step))
  , stride_(step > 0.0 ? std::max(0.0, stride) : 0.0)
{
  // each axis's lever: the farthest the frame of a link it moves comes from the axis (through the
  // frame of its child link), over configurations spread across the limits, plus what lies beyond
  // a link's frame (its shape, the fingers' length and a held part: 8 cm is more than them). Only a
  // check step reads them
  const auto& axes = arm_.axes();
  levers_.assign(axes.size(), 0.0);
  if (step_ <= 0.0)
    return;
  std::vector<ArmState> states;
  const int per = 5;
  for (int k = 0; k < 400; ++k)
  {
    ArmState s;
    int code = k;
    for (std::size_t j = 0; j < axes.size(); ++j)
    {
      const int i = code % per;
      code /= per;
      s.q[j] = axes[j].lower + (axes[j].upper - axes[j].lower) * (i + 0.5 * (k % 2)) / per;
    }
    states.push_back(s);
  }
  for (const auto& s : states)
  {
    const LinkPoses poses = arm_.forward(s);
    for (std::size_t j = 0; j < axes.size(); ++j)
    {
      const auto o = poses.find(axes[j].child);
      if (o == poses.end())
        continue;
      ArmState t = s;
      t.q[j] += 1e-3;
      const LinkPoses moved = arm_.forward(t);
      for (const auto& kv : poses)
      {
        const auto m = moved.find(kv.first);
        if (m == moved.end() || !m->second.isApprox(kv.second, 1e-9))
        {
          // the distance from the axis's line
          const Eigen::Vector3d u = (o->second.linear() * axes[j].axis).normalized();
          const Eigen::Vector3d d = kv.second.translation() - o->second.translation();
          levers_[j] = std::max(levers_[j], (d - d.dot(u) * u).norm());
        }
      }
    }
  }
  for (auto& l : levers_)
    l += 0.08;
}

void CollisionWorld::sync(const WorldModel& model)
{
  where_.clear();
  for (const auto& kv : model.objects())
    if (!kv.second.held)
      where_[kv.first] = { kv.second.x, kv.second.y };
  for (auto it = unseen_.begin(); it != unseen_.end();)
  {
    bool explained = false;
    for (const auto& w : where_)
      if (!it->second.near.count(w.first) &&
          std::hypot(w.second.first - it->second.x, w.second.second - it->second.y) <= it->second.radius)
        explained = true;
    if (explained)
    {
      scene_.removeObject(it->first);
      it = unseen_.erase(it);
    }
    else
      ++it;
  }
  for (auto it = present_.begin(); it != present_.end();)
  {
    if (!model.find(it->first))
    {
      scene_.removeObject(it->first);
      it = present_.erase(it);
    }
    else
      ++it;
  }
  // the model is 2-D (what the camera sees from above): drop each object onto what is below it, what
  // another was seen put on (WorldObject::under) before that one
  std::vector<std::pair<int, const WorldObject*>> order;
  for (const auto& kv : model.objects())
  {
    int depth = 0;
    for (const WorldObject* b = model.find(kv.second.under); b && !b->held && depth < 8; b = model.find(b->under))
      ++depth;
    order.emplace_back(depth, &kv.second);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  // what rests on another is out of the way while the one below drops (else that one would come to
  // rest on it, where the last sync put it)
  for (const auto& entry : order)
    if (entry.first > 0 && present_.count(entry.second->id) && types_.count(entry.second->type))
    {
      Eigen::Isometry3d away = Eigen::Isometry3d::Identity();
      away.translation() = Eigen::Vector3d(entry.second->x, entry.second->y, -10.0);
      scene_.setObject(entry.second->id, entry.second->type, away);
    }
  for (const auto& entry : order)
  {
    const WorldObject& o = *entry.second;
    if (!types_.count(o.type) || o.held)
      continue;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(o.theta * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = Eigen::Vector3d(o.x, o.y, 0.5);
    scene_.setObject(o.id, o.type, pose);
    pose.translation().z() = scene_.restHeight(o.id, pose);
    scene_.setObject(o.id, o.type, pose);
    present_[o.id] = o.type;
  }
}

std::string CollisionWorld::markUnseen(double x, double y, double radius, double height, double until)
{
  const std::string id = "unseen-" + std::to_string(++unseen_count_);
  scene_.setObstacle(id, x, y, radius, std::max(height, 0.005));
  Unseen u{ until, x, y, radius, {} };
  // what the model has there already does not explain it later (a part on the hidden one, the part
  // the fingers were going down beside): only one that comes
  for (const auto& w : where_)
    if (std::hypot(w.second.first - x, w.second.second - y) <= radius + 0.05)
      u.near.insert(w.first);
  unseen_[id] = u;
  return id;
}

void CollisionWorld::removeUnseen(const std::string& id)
{
  if (unseen_.erase(id))
    scene_.removeObject(id);
}

void CollisionWorld::expireUnseen(double now)
{
  for (auto it = unseen_.begin(); it != unseen_.end();)
    if (it->second.until <= now)
    {
      scene_.removeObject(it->first);
      it = unseen_.erase(it);
    }
    else
      ++it;
}

void CollisionWorld::attach(const std::string& id, const Eigen::Isometry3d& in_hand)
{
  scene_.attach(id, in_hand);
}

bool CollisionWorld::valid(const ArmState& s, Contact* contact, const std::string& grasped)
{
  return validOnly(s, contact, grasped, nullptr);
}

bool CollisionWorld::validOnly(const ArmState& s, Contact* contact, const std::string& grasped,
                               const std::vector<bool>* only)
{
  ++checks_;
  if (!arm_.withinLimits(s))
  {
    if (contact)
      *contact = Contact{ "", "joint limits" };
    return false;
  }
  return !scene_.check(s, contact, grasped, only);
}

std::string CollisionWorld::nearestObject(const ArmState& s, double within, const std::set<std::string>& exclude,
                                          const std::string& grasped)
{
  std::string best;
  double nearest = within;
  for (const auto& kv : scene_.contacts(s, grasped, within))
  {
    const std::string& thing = kv.first.second;
    if (!present_.count(thing) || exclude.count(thing) || kv.second.distance > nearest)
      continue;
    nearest = kv.second.distance;
    best = thing;
  }
  return best;
}

bool CollisionWorld::motionValid(const ArmState& a, const ArmState& b, double resolution, Contact* contact,
                                 ArmState* last_valid, const std::string& grasped, bool recheck)
{
  double span = std::abs(b.finger - a.finger) / 0.01;  // fingers: a step per centimetre
  for (std::size_t j = 0; j < a.q.size(); ++j)
    span = std::max(span, std::abs(b.q[j] - a.q[j]) / resolution);
  const int coarse = std::max(1, static_cast<int>(std::ceil(span)));
  // how far any point of the arm or what it holds may move from a to b (m); none for a re-check (the
  // world changed under a motion found free): the plan's guarantee stands between its states, and
  // only a change is to be found, at the joint resolution (the fine states cost their time at every
  // picture the camera sends: busy with the camera, 100 x asked, ran at 33 x)
  double sweep = 0.0;
  if (step_ > 0.0 && !recheck)
  {
    sweep = std::abs(b.finger - a.finger);
    for (std::size_t j = 0; j < a.q.size() && j < levers_.size(); ++j)
      sweep += std::abs(b.q[j] - a.q[j]) * levers_[j];
  }
  struct Tolerance
  {
    Scene& scene;
    double was;
    ~Tolerance()
    {
      scene.setPenetration(was);
    }
  } tolerance{ scene_, scene_.penetration() };
  if (recheck && step_ > 0.0)
    scene_.setPenetration(std::max(tolerance.was, 0.5 * step_ + 5e-5));
  const auto at = [&](double t) {
    ArmState s = a;
    for (std::size_t j = 0; j < a.q.size(); ++j)
      s.q[j] = a.q[j] + t * (b.q[j] - a.q[j]);
    s.finger = a.finger + t * (b.finger - a.finger);
    return s;
  };
  // the states checked: at most `resolution` apart in each joint, and with a step, no point of the
  // arm moving more than it between two (between them the arm comes at most half a step into
  // anything; at 0.01 rad a joint alone, up to 7 mm: a finger clipped a wall's edge between two
  // states found free, and the arm ran into the bin). Where the arm is `stride` clear of everything
  // (Scene::clear) nothing it can reach within a stride's sweep is hit: the next state is that far on
  const double fine = step_ > 0.0 && sweep > 0.0 ? step_ / sweep : 1.0;
  const double far = step_ > 0.0 && sweep > 0.0 ? stride_ / sweep : 1.0;
  // the parts (links, the held object) not clear at the last look: the others cannot meet anything
  // within a stride's sweep of it, and the states in between check only these
  std::vector<bool> near;
  double t = 0.0, since_clear = 0.0;
  bool clear = stride_ > 0.0 && sweep > 0.0 && arm_.withinLimits(a) && scene_.clear(a, grasped, &near);
  ArmState prev = a;
  while (t < 1.0)
  {
    const double dt = std::min(1.0 / coarse, clear ? far : fine);
    t = std::min(1.0, t + dt);
    since_clear += dt;
    const ArmState s = at(t);
    // a state clear of everything by a stride is valid (the stride exceeds the clearance a check keeps)
    const bool in_limits = arm_.withinLimits(s);
    clear = false;
    if (stride_ > 0.0 && sweep > 0.0 && in_limits && since_clear * sweep >= 0.5 * stride_)
    {
      since_clear = 0.0;
      ++checks_;
      clear = scene_.clear(s, grasped, &near);
    }
    if (!clear && !validOnly(s, contact, grasped, near.empty() ? nullptr : &near))
    {
      if (last_valid)
        *last_valid = prev;
      return false;
    }
    prev = s;
  }
  return true;
}

}  // namespace tlrps_control
