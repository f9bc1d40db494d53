#include "workcell_sim/camera_scene.h"

#include <cmath>

namespace workcell_sim
{
namespace
{
bool sameObject(const SeenObject& p, const SeenObject& q)
{
  return p.id == q.id && p.type == q.type && p.x == q.x && p.y == q.y && p.z == q.z && p.theta == q.theta &&
         p.held == q.held;
}
}  // namespace

bool sameScene(const CameraScene& a, const CameraScene& b)
{
  if (!a.has_arm || !b.has_arm || a.arm.q != b.arm.q || a.arm.finger != b.arm.finger ||
      a.objects.size() != b.objects.size())
    return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    if (!sameObject(a.objects[i], b.objects[i]))
      return false;
  return true;
}

Eigen::Isometry3d toolMotion(const workcell_geometry::ArmModel& arm, const Eigen::Isometry3d& base,
                             const workcell_geometry::ArmState& then, const workcell_geometry::ArmState& now)
{
  const auto now_poses = arm.forward(now);
  const auto then_poses = arm.forward(then);
  const auto a = now_poses.find("tool_link"), b = then_poses.find("tool_link");
  if (a == now_poses.end() || b == then_poses.end())
    return Eigen::Isometry3d::Identity();
  return (base * a->second) * (base * b->second).inverse();
}

SeenObject carried(const SeenObject& o, const Eigen::Isometry3d& motion)
{
  SeenObject out = o;
  const Eigen::Vector3d at = motion * Eigen::Vector3d(o.x, o.y, o.z);
  const double th = o.theta * M_PI / 180.0;
  const Eigen::Vector3d axis = motion.linear() * Eigen::Vector3d(std::cos(th), std::sin(th), 0.0);
  out.x = at.x();
  out.y = at.y();
  out.z = at.z();
  out.theta = std::atan2(axis.y(), axis.x()) * 180.0 / M_PI;
  return out;
}

CameraScene sceneAt(const std::vector<SeenObject>& truth, const workcell_geometry::ArmModel& arm,
                    const Eigen::Isometry3d& base, const workcell_geometry::ArmState* then,
                    const workcell_geometry::ArmState* now)
{
  CameraScene s;
  s.has_arm = now != nullptr;
  if (now)
    s.arm = *now;
  const Eigen::Isometry3d motion = then && now ? toolMotion(arm, base, *then, *now) : Eigen::Isometry3d::Identity();
  s.objects.reserve(truth.size());
  for (const auto& o : truth)
    s.objects.push_back(o.held ? carried(o, motion) : o);
  return s;
}
}  // namespace workcell_sim
