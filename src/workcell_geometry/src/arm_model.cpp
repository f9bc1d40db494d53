#include "workcell_geometry/arm_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>

namespace workcell_geometry
{
namespace
{
const char* const AXES[] = { "base_joint", "shoulder_joint", "elbow_joint", "wrist_pitch_joint", "wrist_roll_joint" };
const char* const FINGER = "finger_left_joint";

Eigen::Isometry3d toEigen(const urdf::Pose& p)
{
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

Eigen::Isometry3d jointMotion(const ArmJoint& j, double value)
{
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.type == ArmJoint::REVOLUTE)
    m.linear() = Eigen::AngleAxisd(value, j.axis).toRotationMatrix();
  else if (j.type == ArmJoint::PRISMATIC)
    m.translation() = value * j.axis;
  return m;
}
}  // namespace

ArmModel ArmModel::fromFile(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error("cannot read URDF file " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return fromString(ss.str());
}

ArmModel ArmModel::fromString(const std::string& xml)
{
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model)
    throw std::runtime_error("the URDF could not be parsed");
  ArmModel arm;
  arm.root_ = model->getRoot()->name;
  // breadth-first from the root, so that parents come before children
  std::deque<urdf::LinkConstSharedPtr> todo{ model->getRoot() };
  while (!todo.empty())
  {
    const urdf::LinkConstSharedPtr link = todo.front();
    todo.pop_front();
    for (const auto& c : link->collision_array)
    {
      if (!c || !c->geometry)
        continue;
      LinkShape s;
      s.link = link->name;
      s.origin = toEigen(c->origin);
      if (c->geometry->type == urdf::Geometry::BOX)
      {
        const auto* b = static_cast<const urdf::Box*>(c->geometry.get());
        s.type = LinkShape::BOX;
        s.size = Eigen::Vector3d(b->dim.x, b->dim.y, b->dim.z);
      }
      else if (c->geometry->type == urdf::Geometry::CYLINDER)
      {
        const auto* y = static_cast<const urdf::Cylinder*>(c->geometry.get());
        s.type = LinkShape::CYLINDER;
        s.size = Eigen::Vector3d(y->radius, y->length, 0.0);
      }
      else
        throw std::runtime_error("link " + link->name + ": only box and cylinder collision shapes are supported");
      arm.shapes_.push_back(s);
    }
    for (const auto& child : link->child_links)
    {
      const urdf::JointConstSharedPtr uj = child->parent_joint;
      ArmJoint j;
      j.name = uj->name;
      j.parent = link->name;
      j.child = child->name;
      j.origin = toEigen(uj->parent_to_joint_origin_transform);
      j.axis = Eigen::Vector3d(uj->axis.x, uj->axis.y, uj->axis.z);
      if (uj->type == urdf::Joint::REVOLUTE)
        j.type = ArmJoint::REVOLUTE;
      else if (uj->type == urdf::Joint::PRISMATIC)
        j.type = ArmJoint::PRISMATIC;
      else if (uj->type == urdf::Joint::FIXED)
        j.type = ArmJoint::FIXED;
      else
        throw std::runtime_error("joint " + uj->name + ": only revolute, prismatic and fixed joints are supported");
      if (uj->limits)
      {
        j.lower = uj->limits->lower;
        j.upper = uj->limits->upper;
        j.velocity = uj->limits->velocity;
      }
      if (uj->mimic)
      {
        j.mimic = uj->mimic->joint_name;
        j.multiplier = uj->mimic->multiplier;
        j.offset = uj->mimic->offset;
      }
      arm.joints_.push_back(j);
      todo.push_back(child);
    }
  }
  for (const char* name : AXES)
  {
    bool found = false;
    for (const auto& j : arm.joints_)
      if (j.name == name && j.type == ArmJoint::REVOLUTE)
      {
        arm.axes_.push_back(j);
        found = true;
      }
    if (!found)
      throw std::runtime_error(std::string("the URDF has no revolute joint ") + name);
  }
  bool finger = false;
  for (const auto& j : arm.joints_)
    if (j.name == FINGER)
    {
      arm.finger_ = j;
      finger = true;
    }
  if (!finger)
    throw std::runtime_error(std::string("the URDF has no finger joint ") + FINGER);
  return arm;
}

const ArmJoint& ArmModel::joint(const std::string& name) const
{
  for (const auto& j : joints_)
    if (j.name == name)
      return j;
  throw std::out_of_range("the arm has no joint " + name);
}

std::vector<std::string> ArmModel::baseLinks() const
{
  std::vector<std::string> base{ root_ };
  for (const auto& j : joints_)  // parents come before children
    if (j.type == ArmJoint::FIXED && std::find(base.begin(), base.end(), j.parent) != base.end())
      base.push_back(j.child);
  return base;
}

std::vector<std::string> ArmModel::jointNames() const
{
  std::vector<std::string> names;
  for (const auto& j : joints_)
    if (j.type != ArmJoint::FIXED)
      names.push_back(j.name);
  return names;
}

std::vector<double> ArmModel::jointPositions(const ArmState& s) const
{
  std::map<std::string, double> value;
  for (std::size_t i = 0; i < axes_.size(); ++i)
    value[axes_[i].name] = s.q[i];
  value[finger_.name] = s.finger;
  std::vector<double> out;
  for (const auto& j : joints_)
  {
    if (j.type == ArmJoint::FIXED)
      continue;
    if (!j.mimic.empty())
      value[j.name] = j.multiplier * value[j.mimic] + j.offset;
    out.push_back(value.count(j.name) ? value[j.name] : 0.0);
  }
  return out;
}

LinkPoses ArmModel::forward(const ArmState& s) const
{
  std::map<std::string, double> value;
  for (std::size_t i = 0; i < axes_.size(); ++i)
    value[axes_[i].name] = s.q[i];
  value[finger_.name] = s.finger;
  LinkPoses poses;
  poses[root_] = Eigen::Isometry3d::Identity();
  for (const auto& j : joints_)
  {
    double v = 0.0;
    if (!j.mimic.empty())
      v = j.multiplier * value[j.mimic] + j.offset;
    else if (value.count(j.name))
      v = value[j.name];
    poses[j.child] = poses[j.parent] * j.origin * jointMotion(j, v);
  }
  return poses;
}

bool ArmModel::withinLimits(const ArmState& s) const
{
  const double eps = 1e-6;
  for (std::size_t i = 0; i < axes_.size(); ++i)
    if (!std::isfinite(s.q[i]) || s.q[i] < axes_[i].lower - eps || s.q[i] > axes_[i].upper + eps)
      return false;
  return std::isfinite(s.finger) && s.finger >= finger_.lower - eps && s.finger <= finger_.upper + eps;
}

ArmState ArmModel::clamp(const ArmState& s) const
{
  ArmState c = s;
  for (std::size_t i = 0; i < axes_.size(); ++i)
    c.q[i] = std::min(std::max(c.q[i], axes_[i].lower), axes_[i].upper);
  c.finger = std::min(std::max(c.finger, finger_.lower), finger_.upper);
  return c;
}

}  // namespace workcell_geometry
