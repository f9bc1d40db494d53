#include "workcell_geometry/scene.h"

#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace workcell_geometry
{
namespace
{
enum Kind
{
  TABLE = 0,
  WALL = 1,
  OBJECT = 2,
  LINK = 3,
  OBSTACLE = 4   // something the arm ran into that no sensor names (setObstacle)
};

// Bullet works in decimetres here. Its GJK and EPA solvers have absolute tolerances (about 1e-4 of a
// unit, in single precision: Debian's Bullet is built with float) that are tuned for shapes of a unit
// or so; with the arm's fingers 6 mm thick and the bin's walls 8 mm, in metres, EPA gave a penetration
// wrong by more than half a millimetre for 62 % of 5817 penetrating finger-wall poses (worst 10 mm; a
// finger 2.2 mm into a wall read 1.2 mm clear of it), and none in decimetres (btBoxBoxDetector's exact
// depths as the reference). Everything passed to Bullet is scaled by UNIT, everything read back
// divided by it; nothing outside this file sees the unit.
const double UNIT = 10.0;            // Bullet units per metre
const double MARGIN = 0.0005;        // m
const double DEG = M_PI / 180.0;  // degrees to radians

btVector3 toBt(double x, double y, double z)
{
  return btVector3(x * UNIT, y * UNIT, z * UNIT);
}

btTransform toBt(const Eigen::Isometry3d& t)
{
  const Eigen::Matrix3d& r = t.linear();
  btMatrix3x3 m(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
  return btTransform(m, toBt(t.translation().x(), t.translation().y(), t.translation().z()));
}

Eigen::Vector3d fromBt(const btVector3& v)
{
  return Eigen::Vector3d(v.x(), v.y(), v.z()) / UNIT;
}

using Touch = Scene::Touch;

// Collects the first contact deeper than the tolerance that the filter does not ignore (and, asked,
// each object's closest point).
// the lowest point of a link's collision shape (a box or a cylinder) with the link at `pose`
double lowestZ(const LinkShape& ls, const Eigen::Isometry3d& pose)
{
  const Eigen::Isometry3d t = pose * ls.origin;
  const Eigen::Matrix3d& r = t.linear();
  double low = t.translation().z();
  if (ls.type == LinkShape::BOX)
    return low - (std::abs(r(2, 0)) * ls.size.x() + std::abs(r(2, 1)) * ls.size.y() + std::abs(r(2, 2)) * ls.size.z()) / 2.0;
  const double az = std::abs(r(2, 2));
  return low - (az * ls.size.y() / 2.0 + ls.size.x() * std::sqrt(std::max(0.0, 1.0 - az * az)));
}

struct Collector : public btCollisionWorld::ContactResultCallback
{
  const btCollisionObject* self = nullptr;
  double tolerance = 0.0;
  bool skip_table = false;  // the table is tested analytically for the arm's links
  std::function<bool(const btCollisionObject*)> ignore;
  const btCollisionObject* hit = nullptr;
  std::map<const btCollisionObject*, Touch>* touches = nullptr;  // given: each object's closest point

  // pairs the filter ignores (the arm's own links, the held object, the table) are dropped here, before
  // Bullet's narrowphase: adjacent links always overlap, and their penetration depths are expensive
  bool needsCollision(btBroadphaseProxy* proxy) const override
  {
    const auto* other = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    if (other == self || (skip_table && other->getUserIndex() == TABLE) || ignore(other))
      return false;
    return btCollisionWorld::ContactResultCallback::needsCollision(proxy);
  }

  btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* w0, int, int,
                           const btCollisionObjectWrapper* w1, int, int) override
  {
    const btCollisionObject* other =
        w0->getCollisionObject() == self ? w1->getCollisionObject() : w0->getCollisionObject();
    if (!touches)
    {
      // check(): the planner's hot path, as before (the filter only for a contact deep enough)
      if (!hit && cp.getDistance() / UNIT < -tolerance && !ignore(other))
        hit = other;
      return 0;
    }
    if (ignore(other))
      return 0;
    const double distance = cp.getDistance() / UNIT;
    if (!hit && distance < -tolerance)
      hit = other;
    const auto it = touches->find(other);
    if (it == touches->end() || distance < it->second.distance)
    {
      // Bullet's normal on B points from B towards A: turned, if need be, to point at this link
      const btVector3 n = w0->getCollisionObject() == self ? cp.m_normalWorldOnB : -cp.m_normalWorldOnB;
      (*touches)[other] = Touch{ distance, Eigen::Vector3d(n.x(), n.y(), n.z()), Eigen::Vector3d::Zero() };
    }
    return 0;
  }
};

// Several Bullet objects share a name (the bin's walls are one box each): the nearest of them is the
// name's touch, not whichever came last.
void nearest(Scene::Touches* all, const std::pair<std::string, std::string>& key, const Touch& t)
{
  const auto it = all->find(key);
  if (it == all->end() || t.distance < it->second.distance)
    (*all)[key] = t;
}

// A downward sweep that passes through the swept object itself and the arm.
struct RestSweep : public btCollisionWorld::ClosestConvexResultCallback
{
  RestSweep(const btVector3& from, const btVector3& to, std::function<bool(const btCollisionObject*)> skip)
    : btCollisionWorld::ClosestConvexResultCallback(from, to), skip_(std::move(skip))
  {
  }
  bool needsCollision(btBroadphaseProxy* proxy) const override
  {
    if (skip_(static_cast<const btCollisionObject*>(proxy->m_clientObject)))
      return false;
    return btCollisionWorld::ClosestConvexResultCallback::needsCollision(proxy);
  }
  std::function<bool(const btCollisionObject*)> skip_;
};
}  // namespace

struct Scene::Bullet
{
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{ &config };
  btDbvtBroadphase broadphase;
  btCollisionWorld world{ &dispatcher, &broadphase, &config };
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::map<std::string, btConvexShape*> type_shapes;
  std::map<std::string, btConvexShape*> narrow_shapes;   // 5 % narrower (restHeight)
  std::map<std::string, btConvexShape*> inflated_types;  // larger by the inflation (clear())
  std::vector<btCollisionShape*> inflated_links;         // per link, larger by the inflation
  std::vector<std::unique_ptr<btCollisionObject>> statics;
  std::map<std::string, std::unique_ptr<btCollisionObject>> objects;
  std::vector<std::pair<LinkShape, std::unique_ptr<btCollisionObject>>> links;
  std::map<const btCollisionObject*, std::string> names;
  std::map<std::string, std::string> types;  // object id -> component type

  ~Bullet()
  {
    for (int i = world.getNumCollisionObjects() - 1; i >= 0; --i)
      world.removeCollisionObject(world.getCollisionObjectArray()[i]);
  }

  template <typename Shape, typename... Args>
  Shape* shape(Args&&... args)
  {
    auto s = std::make_unique<Shape>(std::forward<Args>(args)...);
    s->setMargin(MARGIN * UNIT);
    Shape* raw = s.get();
    shapes.push_back(std::move(s));
    return raw;
  }

  btCollisionObject* add(std::unique_ptr<btCollisionObject> o, btCollisionShape* s, const btTransform& t, Kind kind,
                         const std::string& name)
  {
    o->setCollisionShape(s);
    o->setWorldTransform(t);
    o->setUserIndex(kind);
    world.addCollisionObject(o.get());
    names[o.get()] = name;
    return o.release();
  }
};

Scene::Scene(const ArmModel& arm, const workcell_description::ComponentTypes& types,
             const workcell_description::Workcell& workcell, double penetration, double inflate)
  : arm_(arm)
  , types_(types)
  , penetration_(penetration)
  , inflate_(std::max(0.0, inflate))
  , bullet_(std::make_unique<Bullet>())
{
  Bullet& b = *bullet_;
  base_.translation() = Eigen::Vector3d(workcell.base_x, workcell.base_y, 0.0);
  base_.linear() = Eigen::AngleAxisd(workcell.base_theta * DEG, Eigen::Vector3d::UnitZ()).toRotationMatrix();

  // the tabletop: a slab whose top is z = 0
  const auto& t = workcell.table;
  auto* table = b.shape<btBoxShape>(toBt(t.size_x / 2.0, t.size_y / 2.0, 0.025));
  Eigen::Isometry3d tp = Eigen::Isometry3d::Identity();
  tp.translation() = Eigen::Vector3d(t.x, t.y, -0.025);
  b.statics.emplace_back(b.add(std::make_unique<btCollisionObject>(), table, toBt(tp), TABLE, "table"));

  // the bin: walls between and around the compartments, compartment floors at table level
  const double lx = workcell.cols * workcell.pitch_x, ly = workcell.rows * workcell.pitch_y;
  const double wx = std::max(workcell.pitch_x - workcell.size_x, 0.002);
  const double wy = std::max(workcell.pitch_y - workcell.size_y, 0.002);
  Eigen::Isometry3d bin = Eigen::Isometry3d::Identity();
  bin.translation() = Eigen::Vector3d(workcell.x, workcell.y, 0.0);
  bin.linear() = Eigen::AngleAxisd(workcell.theta * DEG, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  auto wall = [&](double u, double v, double sx, double sy) {
    auto* s = b.shape<btBoxShape>(toBt(sx / 2.0, sy / 2.0, workcell.depth / 2.0));
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.translation() = Eigen::Vector3d(u, v, workcell.depth / 2.0);
    b.statics.emplace_back(b.add(std::make_unique<btCollisionObject>(), s, toBt(bin * p), WALL, "bin"));
  };
  for (int i = 0; i <= workcell.cols; ++i)
    wall(-lx / 2.0 + i * workcell.pitch_x, 0.0, wx, ly + wy);
  for (int j = 0; j <= workcell.rows; ++j)
    wall(0.0, -ly / 2.0 + j * workcell.pitch_y, lx + wx, wy);

  // one shape per component type, centred on the component's centre; one 5 % narrower, for
  // restHeight's second cast; and, with an inflation, one that much larger on every side (clear())
  for (const auto& kv : types)
  {
    const auto& ty = kv.second;
    for (const double k : { 1.0, 0.95, -1.0 })
    {
      if (k < 0.0 && inflate_ <= 0.0)
        continue;
      const double f = k < 0.0 ? 1.0 : k, e = k < 0.0 ? inflate_ : 0.0;
      btConvexShape* shape = nullptr;
      if (ty.shape == workcell_description::Shape::CYLINDER)
        shape = b.shape<btCylinderShapeZ>(
            toBt(f * ty.size[0] / 2.0 + e, f * ty.size[0] / 2.0 + e, ty.size[1] / 2.0 + e));
      else if (ty.shape == workcell_description::Shape::BOX)
        shape = b.shape<btBoxShape>(toBt(f * ty.size[0] / 2.0 + e, f * ty.size[1] / 2.0 + e, ty.size[2] / 2.0 + e));
      else  // any other outline, as a convex prism (inflated: its margin, which GJK adds all round)
      {
        auto* hull = b.shape<btConvexHullShape>();
        for (const auto& p : ty.outline())
          for (double z : { -ty.size[1] / 2.0, ty.size[1] / 2.0 })
            hull->addPoint(toBt(f * p.first, f * p.second, z));
        if (e > 0.0)
          hull->setMargin((MARGIN + e) * UNIT);
        shape = hull;
      }
      (k == 1.0 ? b.type_shapes : k > 0.0 ? b.narrow_shapes : b.inflated_types)[kv.first] = shape;
    }
  }

  // the arm's links
  for (const auto& ls : arm_.shapes())
  {
    btCollisionShape* s = nullptr;
    if (ls.type == LinkShape::BOX)
      s = b.shape<btBoxShape>(toBt(ls.size.x() / 2.0, ls.size.y() / 2.0, ls.size.z() / 2.0));
    else
      s = b.shape<btCylinderShapeZ>(toBt(ls.size.x(), ls.size.x(), ls.size.y() / 2.0));
    std::unique_ptr<btCollisionObject> o(
        b.add(std::make_unique<btCollisionObject>(), s, btTransform::getIdentity(), LINK, ls.link));
    b.links.emplace_back(ls, std::move(o));
    const double e = inflate_;
    if (e > 0.0)
      b.inflated_links.push_back(
          ls.type == LinkShape::BOX ?
              static_cast<btCollisionShape*>(
                  b.shape<btBoxShape>(toBt(ls.size.x() / 2.0 + e, ls.size.y() / 2.0 + e, ls.size.z() / 2.0 + e))) :
              b.shape<btCylinderShapeZ>(toBt(ls.size.x() + e, ls.size.x() + e, ls.size.y() / 2.0 + e)));
  }

  const std::vector<std::string> bases = arm_.baseLinks();
  for (const auto& entry : bullet_->links)
    base_link_.push_back(std::find(bases.begin(), bases.end(), entry.first.link) != bases.end());
  pose(ArmState());
}

Scene::~Scene() = default;

LinkPoses Scene::linkPoses(const ArmState& s) const
{
  LinkPoses poses = arm_.forward(s);
  for (auto& kv : poses)
    kv.second = base_ * kv.second;
  return poses;
}

void Scene::setObject(const std::string& id, const std::string& type, const Eigen::Isometry3d& pose)
{
  Bullet& b = *bullet_;
  auto it = b.objects.find(id);
  if (it == b.objects.end())
  {
    std::unique_ptr<btCollisionObject> obj(
        b.add(std::make_unique<btCollisionObject>(), b.type_shapes.at(type), toBt(pose), OBJECT, id));
    b.objects[id] = std::move(obj);
    b.types[id] = type;
    return;
  }
  it->second->setWorldTransform(toBt(pose));
  b.world.updateSingleAabb(it->second.get());
}

void Scene::setObstacle(const std::string& id, double x, double y, double radius, double height)
{
  removeObject(id);
  Bullet& b = *bullet_;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(x, y, height / 2.0);
  btConvexShape* shape = b.shape<btCylinderShapeZ>(toBt(radius, radius, height / 2.0));
  std::unique_ptr<btCollisionObject> obj(b.add(std::make_unique<btCollisionObject>(), shape, toBt(pose), OBSTACLE, id));
  b.objects[id] = std::move(obj);
  b.types[id] = "";
}

void Scene::removeObject(const std::string& id)
{
  Bullet& b = *bullet_;
  auto it = b.objects.find(id);
  if (it == b.objects.end())
    return;
  if (attached_ == id)
    attached_.clear();
  b.world.removeCollisionObject(it->second.get());
  b.names.erase(it->second.get());
  b.types.erase(id);
  b.objects.erase(it);
}

bool Scene::hasObject(const std::string& id) const
{
  return bullet_->objects.count(id) > 0;
}

bool Scene::objectPose(const std::string& id, Eigen::Isometry3d* pose) const
{
  const auto it = bullet_->objects.find(id);
  if (it == bullet_->objects.end())
    return false;
  const btTransform& t = it->second->getWorldTransform();
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      m(r, c) = t.getBasis()[r][c];
  pose->linear() = m;
  pose->translation() = fromBt(t.getOrigin());
  return true;
}

std::map<std::string, double> symmetries(const workcell_description::ComponentTypes& types)
{
  std::map<std::string, double> s;
  for (const auto& kv : types)
    s[kv.first] = kv.second.symmetry();
  return s;
}

double Scene::restHeight(const std::string& id, const Eigen::Isometry3d& from)
{
  Bullet& b = *bullet_;
  const btCollisionObject* self = b.objects.at(id).get();
  const auto it = b.objects.find(attached_);
  const btCollisionObject* held = it == b.objects.end() ? nullptr : it->second.get();
  const std::string& type = b.types.at(id);
  Eigen::Isometry3d to = from;
  to.translation().z() = -0.2;
  // what an object never rests on: itself, the held object, the arm, an unseen obstacle
  const auto skip = [&](const btCollisionObject* c) {
    return c == self || c == held || c->getUserIndex() == LINK || c->getUserIndex() == OBSTACLE;
  };
  RestSweep sweep(btVector3(0, 0, 0), btVector3(0, 0, 0), skip);
  b.world.convexSweepTest(b.type_shapes.at(type), toBt(from), toBt(to), sweep, 0.0);
  const double h = types_.at(type).height();
  double z = h / 2.0;
  if (sweep.hasHit())
    z = from.translation().z() + sweep.m_closestHitFraction * (to.translation().z() - from.translation().z());
  z = std::max(z, h / 2.0) + 1e-5;
  if (z > h / 2.0 + 1e-3)
  {
    // on another object: Bullet's cast of a shape whose sides line up with the other's (a box 30 mm
    // wide, square over a cylinder of 30 mm, within 3 mm of its axis) can end a centimetre inside it;
    // cast again a shape 5 % narrower (never higher than the true rest), and take the higher
    const Eigen::Isometry3d& turned = from;
    Eigen::Isometry3d down = turned;
    down.translation().z() = -0.2;
    RestSweep again(btVector3(0, 0, 0), btVector3(0, 0, 0), skip);
    b.world.convexSweepTest(b.narrow_shapes.at(type), toBt(turned), toBt(down), again, 0.0);
    if (again.hasHit())
      z = std::max(z, turned.translation().z() +
                          again.m_closestHitFraction * (down.translation().z() - turned.translation().z()) + 1e-5);
  }
  return z;
}

void Scene::attach(const std::string& id, const Eigen::Isometry3d& in_hand)
{
  attached_ = id;
  in_hand_ = in_hand;
}

void Scene::pose(const ArmState& s)
{
  pose(s, linkPoses(s));
}

void Scene::pose(const ArmState& /*s*/, const LinkPoses& poses)
{
  Bullet& b = *bullet_;
  for (auto& entry : b.links)
  {
    entry.second->setWorldTransform(toBt(poses.at(entry.first.link) * entry.first.origin));
    b.world.updateSingleAabb(entry.second.get());
  }
  const auto it = b.objects.find(attached_);
  if (it != b.objects.end())  // (an attached object the scene does not have is not carried along)
  {
    btCollisionObject* o = it->second.get();
    o->setWorldTransform(toBt(poses.at(arm_.finger().parent) * in_hand_));
    b.world.updateSingleAabb(o);
  }
}

bool Scene::check(const ArmState& s, Contact* contact, const std::string& grasped, const std::vector<bool>* only)
{
  return probe(s, grasped, contact, nullptr, 0.0, only);
}

bool Scene::clear(const ArmState& s, const std::string& grasped, std::vector<bool>* near)
{
  if (near)
    near->assign(bullet_->links.size() + 1, true);
  if (inflate_ <= 0.0)
    return false;
  inflating_ = true;
  const bool hit = probe(s, grasped, nullptr, nullptr, 0.0, nullptr, near);
  inflating_ = false;
  return !hit;
}

double Scene::lowest(const ArmState& s, const std::string& part) const
{
  const LinkPoses poses = linkPoses(s);
  double low = std::numeric_limits<double>::infinity();
  for (const auto& entry : bullet_->links)
    if (entry.first.link.find(part) != std::string::npos)
      low = std::min(low, lowestZ(entry.first, poses.at(entry.first.link)));
  return low;
}

Scene::Touches Scene::contacts(const ArmState& s, const std::string& grasped, double within)
{
  Touches all;
  probe(s, grasped, nullptr, &all, within);
  return all;
}

bool Scene::probe(const ArmState& s, const std::string& grasped, Contact* contact, Touches* all, double within,
                  const std::vector<bool>* only, std::vector<bool>* hits)
{
  // hits (clear()): every part tested, each flagged whether it met anything
  if (hits)
    hits->assign(bullet_->links.size() + 1, false);
  bool any = false;
  Bullet& b = *bullet_;
  const LinkPoses poses = linkPoses(s);
  pose(s, poses);
  const auto it = b.objects.find(attached_);
  const btCollisionObject* held = it == b.objects.end() ? nullptr : it->second.get();
  const btCollisionObject* candidate = grasped.empty() || !b.objects.count(grasped) ? nullptr : b.objects.at(grasped).get();
  for (std::size_t li = 0; li < b.links.size(); ++li)
  {
    if (only && !(*only)[li])
      continue;
    auto& entry = b.links[li];
    const std::string& link = entry.first.link;
    const bool base_link = base_link_[li];
    const bool finger = link.find("finger") != std::string::npos;
    Collector c;
    c.self = entry.second.get();
    c.tolerance = inflating_ ? 0.0 : penetration_;
    c.skip_table = true;
    std::map<const btCollisionObject*, Touch> touches;
    if (all)
    {
      c.touches = &touches;
      c.m_closestDistanceThreshold = static_cast<btScalar>(within * UNIT);
    }
    c.ignore = [&](const btCollisionObject* other) {
      if (other->getUserIndex() == LINK || other == held)
        return true;
      if (other->getUserIndex() == TABLE && base_link)
        return true;  // the base stands on the table
      if (other == candidate && finger)
        return true;  // the fingers closing on the object they grasp
      return false;
    };
    // clear(): the link's inflated shape, for this test only (nothing else tests against a link)
    btCollisionShape* own = entry.second->getCollisionShape();
    if (inflating_)
      entry.second->setCollisionShape(b.inflated_links[li]);
    b.world.contactTest(entry.second.get(), c);
    entry.second->setCollisionShape(own);
    for (auto& t : touches)
    {
      t.second.origin = poses.at(link).translation();
      nearest(all, { link, b.names.at(t.first) }, t.second);
    }
    if (c.hit && hits)
    {
      (*hits)[li] = any = true;
      continue;
    }
    if (c.hit && !all)
    {
      if (contact)
        *contact = Contact{ link, b.names.at(c.hit) };
      return true;
    }
  }
  // the tabletop is the plane z = 0: a link is in it when its lowest point is below (exact for boxes
  // and cylinders, and far cheaper than Bullet's penetration solver on a large box)
  for (std::size_t li = 0; li < b.links.size(); ++li)
  {
    if (base_link_[li] || (only && !(*only)[li]))
      continue;  // the base stands on the table
    const LinkShape& ls = b.links[li].first;
    const double low = lowestZ(ls, poses.at(ls.link));
    if (all && low < within)
      (*all)[{ ls.link, "table" }] = Touch{ low, Eigen::Vector3d::UnitZ(), poses.at(ls.link).translation() };
    const bool in_table = inflating_ ? low < inflate_ : low < -penetration_;
    if (in_table && hits)
    {
      (*hits)[li] = any = true;
      continue;
    }
    if (in_table && !all)
    {
      if (contact)
        *contact = Contact{ ls.link, "table" };
      return true;
    }
  }
  if (held && (!only || (*only)[b.links.size()]))
  {
    Collector c;
    c.self = held;
    c.tolerance = inflating_ ? 0.0 : penetration_;
    c.ignore = [&](const btCollisionObject* other) { return other->getUserIndex() == LINK; };
    std::map<const btCollisionObject*, Touch> touches;
    if (all)
    {
      c.touches = &touches;
      c.m_closestDistanceThreshold = static_cast<btScalar>(within * UNIT);
    }
    btCollisionObject* h = const_cast<btCollisionObject*>(held);
    btCollisionShape* own = h->getCollisionShape();
    const auto inflated = b.inflated_types.find(b.types[attached_]);
    if (inflating_ && inflated != b.inflated_types.end())
      h->setCollisionShape(inflated->second);
    b.world.contactTest(h, c);
    h->setCollisionShape(own);
    if (c.hit && hits)
      (*hits)[b.links.size()] = any = true;
    const Eigen::Vector3d o = fromBt(held->getWorldTransform().getOrigin());
    for (auto& t : touches)
    {
      t.second.origin = o;
      nearest(all, { attached_, b.names.at(t.first) }, t.second);
    }
    if (c.hit && !all && !hits)
    {
      if (contact)
        *contact = Contact{ attached_, b.names.at(c.hit) };
      return true;
    }
  }
  if (hits)
    return any;
  if (all)
    for (const auto& d : *all)
      if (d.second.distance < -penetration_)
      {
        if (contact)
          *contact = Contact{ d.first.first, d.first.second };
        return true;
      }
  return false;
}

}  // namespace workcell_geometry
