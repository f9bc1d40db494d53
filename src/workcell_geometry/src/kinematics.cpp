#include "workcell_geometry/kinematics.h"

#include <cmath>
#include <cstdio>

namespace workcell_geometry
{
namespace
{
double wrapPi(double a)
{
  while (a > M_PI)
    a -= 2.0 * M_PI;
  while (a < -M_PI)
    a += 2.0 * M_PI;
  return a;
}

std::string fmt(const char* f, double a, double b = 0.0, double c = 0.0)
{
  char buf[200];
  std::snprintf(buf, sizeof(buf), f, a, b, c);
  return buf;
}
}  // namespace

Kinematics::Kinematics(const ArmModel& arm, const Eigen::Isometry3d& base) : arm_(arm), base_(base)
{
  const auto& a = arm_.axes();
  h_ = a[0].origin.translation().z() + a[1].origin.translation().z();
  l1_ = a[2].origin.translation().x();
  l2_ = a[3].origin.translation().x();
  // wrist pitch axis -> wrist roll -> hand -> tool_link, along the hand's x axis
  tool_ = a[4].origin.translation().x() + arm_.joint("tool_joint").origin.translation().x();
}

Eigen::Isometry3d Kinematics::tool(const ArmState& s) const
{
  return base_ * arm_.forward(s).at("tool_link");
}

IkResult Kinematics::topDown(double x, double y, double z, double opening_deg, double finger) const
{
  IkResult r;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z) || !std::isfinite(opening_deg))
  {
    r.why = "the target is not finite";
    return r;
  }
  const Eigen::Vector3d p = base_.inverse() * Eigen::Vector3d(x, y, z);
  const double radial = std::hypot(p.x(), p.y());
  const double dz = p.z() + tool_ - h_;  // wrist pitch axis relative to the shoulder axis
  const double d2 = radial * radial + dz * dz;
  const double c3 = (d2 - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
  if (c3 > 1.0 || c3 < -1.0)
  {
    r.why = fmt("(%.3f, %.3f) at %.3f m is out of reach", x, y, z);
    return r;
  }
  ArmState& s = r.state;
  s.q[0] = std::atan2(p.y(), p.x());
  s.q[2] = -std::acos(c3);  // elbow up
  s.q[1] = std::atan2(dz, radial) - std::atan2(l2_ * std::sin(s.q[2]), l1_ + l2_ * std::cos(s.q[2]));
  s.q[3] = -M_PI / 2.0 - s.q[1] - s.q[2];
  // the opening direction at roll 0 is tangential (base yaw + 90 deg); rolling turns it the other way.
  // The two fingers are symmetric, so the roll is taken modulo 180 deg, nearest to zero.
  const double base_yaw = std::atan2(base_.linear()(1, 0), base_.linear()(0, 0)) + s.q[0];
  double roll = wrapPi(base_yaw + M_PI / 2.0 - opening_deg * M_PI / 180.0);
  if (roll > M_PI / 2.0)
    roll -= M_PI;
  if (roll < -M_PI / 2.0)
    roll += M_PI;
  s.q[4] = roll;
  s.finger = finger;
  const auto& axes = arm_.axes();
  for (std::size_t i = 0; i < axes.size(); ++i)
    if (s.q[i] < axes[i].lower - 1e-9 || s.q[i] > axes[i].upper + 1e-9)
    {
      r.why = fmt("(%.3f, %.3f) at %.3f m needs ", x, y, z) + axes[i].name + " outside its limits";
      return r;
    }
  r.ok = true;
  return r;
}

}  // namespace workcell_geometry
