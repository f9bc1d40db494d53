#include "vision_classifier/camera_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <stdexcept>

namespace vision_classifier
{
namespace
{
double number(const YAML::Node& node, const std::string& file, const std::string& key)
{
  if (!node[key])
    throw std::runtime_error(file + ": camera." + key + ": missing key");
  try
  {
    const double v = node[key].as<double>();
    if (!std::isfinite(v))
      throw std::runtime_error(file + ": camera." + key + ": must be finite");
    return v;
  }
  catch (const YAML::Exception&)
  {
    throw std::runtime_error(file + ": camera." + key + ": must be a number");
  }
}
}  // namespace

CameraModel CameraModel::fromFile(const std::string& path)
{
  YAML::Node root;
  try
  {
    root = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  const YAML::Node c = root["camera"];
  if (!c || !c.IsMap())
    throw std::runtime_error(path + ": camera: missing key");
  CameraModel m;
  m.width = static_cast<int>(number(c, path, "width"));
  m.height = static_cast<int>(number(c, path, "height"));
  m.fx = number(c, path, "fx");
  m.fy = number(c, path, "fy");
  m.cx = number(c, path, "cx");
  m.cy = number(c, path, "cy");
  if (c["rate"])
    m.rate = number(c, path, "rate");
  if (m.width <= 0 || m.height <= 0 || m.fx <= 0.0 || m.fy <= 0.0 || m.rate <= 0.0)
    throw std::runtime_error(path + ": camera: width, height, fx, fy and rate must be positive");
  const YAML::Node p = c["pose"];
  if (!p || !p.IsMap())
    throw std::runtime_error(path + ": camera.pose: missing key");
  const double x = number(p, path, "x"), y = number(p, path, "y"), z = number(p, path, "z");
  const double roll = number(p, path, "roll"), pitch = number(p, path, "pitch"), yaw = number(p, path, "yaw");
  m.table_T_camera.translation() = Eigen::Vector3d(x, y, z);
  m.table_T_camera.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
  return m;
}

bool CameraModel::project(const Eigen::Vector3d& table, double* u, double* v) const
{
  const Eigen::Vector3d c = table_T_camera.inverse() * table;
  if (c.z() <= 1e-9)
    return false;
  *u = fx * c.x() / c.z() + cx;
  *v = fy * c.y() / c.z() + cy;
  return true;
}

bool CameraModel::pixelToTable(double u, double v, double z, double* x, double* y) const
{
  const Eigen::Vector3d dir_cam((u - cx) / fx, (v - cy) / fy, 1.0);
  const Eigen::Vector3d dir = table_T_camera.linear() * dir_cam;
  const Eigen::Vector3d o = table_T_camera.translation();
  if (std::abs(dir.z()) < 1e-12)
    return false;
  const double t = (z - o.z()) / dir.z();
  if (t <= 0.0)
    return false;
  *x = o.x() + t * dir.x();
  *y = o.y() + t * dir.y();
  return true;
}

double CameraModel::metresPerPixel(double z) const
{
  return (table_T_camera.translation().z() - z) / fx;
}

}  // namespace vision_classifier
