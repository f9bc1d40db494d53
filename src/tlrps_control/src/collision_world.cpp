#include "tlrps_control/collision_world.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tlrps_control
{
CollisionWorld::CollisionWorld(const ArmModel& arm, const workcell_description::ComponentTypes& types,
                               const workcell_description::Workcell& workcell, double penetration)
  : arm_(arm), types_(types), scene_(arm, types, workcell, penetration)
{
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
  ++checks_;
  if (!arm_.withinLimits(s))
  {
    if (contact)
      *contact = Contact{ "", "joint limits" };
    return false;
  }
  return !scene_.check(s, contact, grasped);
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
                                 ArmState* last_valid, const std::string& grasped)
{
  double span = std::abs(b.finger - a.finger) / 0.01;  // fingers: a step per centimetre
  for (std::size_t j = 0; j < a.q.size(); ++j)
    span = std::max(span, std::abs(b.q[j] - a.q[j]) / resolution);
  const int steps = std::max(1, static_cast<int>(std::ceil(span)));
  ArmState prev = a;
  for (int k = 1; k <= steps; ++k)
  {
    const double t = static_cast<double>(k) / steps;
    ArmState s = a;
    for (std::size_t j = 0; j < a.q.size(); ++j)
      s.q[j] = a.q[j] + t * (b.q[j] - a.q[j]);
    s.finger = a.finger + t * (b.finger - a.finger);
    if (!valid(s, contact, grasped))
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
