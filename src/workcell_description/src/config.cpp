// The C++ loader of the workcell description files. It mirrors src/workcell_description/config.py
// check for check, so that both refuse the same files with the same words.
#include "workcell_description/config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

namespace workcell_description
{
namespace
{
const std::vector<std::string> ACTIONS = { "add", "move", "remove", "break" };
const std::vector<std::string> AREA_NAMES = { "staging", "scrap" };
const std::vector<std::string> OPTIONAL_AREA_NAMES = { "store" };  // CSR's place for spares (none: it keeps none)
const std::regex TYPE_NAME("^[a-z][a-z0-9_]*$");
const std::regex COMPARTMENT_ID("^compartment-([0-9]+)-([0-9]+)$");
const std::regex OBJECT_ID("^([a-z][a-z0-9_]*)-([1-9][0-9]*)$");

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0)
{
  char buf[256];
  std::snprintf(buf, sizeof(buf), format, a, b, c);
  return buf;
}

bool contains(const std::vector<std::string>& v, const std::string& s)
{
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string join(const std::string& key, const std::string& name)
{
  return key.empty() ? name : key + "." + name;
}

// Typed access to a parsed YAML tree that names the file and the dotted key in every error.
class Reader
{
public:
  explicit Reader(std::string path) : path_(std::move(path))
  {
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const
  {
    throw ConfigError(path_, key, problem);
  }

  const YAML::Node& mapping(const YAML::Node& node, const std::string& key) const
  {
    if (!node.IsMap())
      fail(key, "must be a mapping");
    return node;
  }

  bool has(const YAML::Node& node, const std::string& name) const
  {
    const YAML::Node c = node[name];
    return c.IsDefined() && !c.IsNull();
  }

  YAML::Node child(const YAML::Node& node, const std::string& name, const std::string& key) const
  {
    mapping(node, key);
    if (!has(node, name))
      fail(join(key, name), "missing key");
    return node[name];
  }

  double checkNumber(const YAML::Node& value, const std::string& full, bool positive = false,
                     bool non_negative = false) const
  {
    if (!value.IsScalar())
      fail(full, "must be a number");
    double v = 0.0;
    const std::string& s = value.Scalar();
    if (s == "true" || s == "false" || s == "True" || s == "False")
      fail(full, "must be a number");
    try
    {
      v = value.as<double>();
    }
    catch (const YAML::Exception&)
    {
      fail(full, "must be a number");
    }
    if (!std::isfinite(v))
      fail(full, "must be a finite number");
    if (positive && v <= 0.0)
      fail(full, "must be positive");
    if (non_negative && v < 0.0)
      fail(full, "must not be negative");
    return v;
  }

  double number(const YAML::Node& node, const std::string& name, const std::string& key, bool positive = false,
                bool non_negative = false) const
  {
    return checkNumber(child(node, name, key), join(key, name), positive, non_negative);
  }

  double numberOr(const YAML::Node& node, const std::string& name, const std::string& key, double fallback,
                  bool positive = false, bool non_negative = false) const
  {
    mapping(node, key);
    if (!has(node, name))
      return fallback;
    return number(node, name, key, positive, non_negative);
  }

  int integer(const YAML::Node& node, const std::string& name, const std::string& key, int minimum) const
  {
    const YAML::Node value = child(node, name, key);
    const std::string full = join(key, name);
    if (!value.IsScalar() || !std::regex_match(value.Scalar(), std::regex("^[-+]?[0-9]+$")))
      fail(full, "must be an integer");
    const int v = value.as<int>();
    if (v < minimum)
      fail(full, "must be at least " + std::to_string(minimum));
    return v;
  }

  std::string string(const YAML::Node& node, const std::string& name, const std::string& key) const
  {
    const YAML::Node value = child(node, name, key);
    if (!value.IsScalar() || value.Scalar().empty())
      fail(join(key, name), "must be a non-empty string");
    return value.Scalar();
  }

private:
  std::string path_;
};

// PyYAML keeps the last of two equal keys and yaml-cpp the first: refuse them so both loaders agree.
void refuseDuplicateKeys(const std::string& path, const YAML::Node& node)
{
  if (node.IsMap())
  {
    std::set<std::string> seen;
    for (const auto& item : node)
    {
      const std::string key = item.first.IsScalar() ? item.first.Scalar() : "";
      if (!seen.insert(key).second)
        throw ConfigError(path, "(file)", "duplicate key '" + key + "'");
      refuseDuplicateKeys(path, item.second);
    }
  }
  else if (node.IsSequence())
  {
    for (const auto& item : node)
      refuseDuplicateKeys(path, item);
  }
}

YAML::Node parse(const std::string& path)
{
  std::ifstream probe(path);
  if (!probe.good())
    throw ConfigError(path, "(file)", "file not found");
  YAML::Node tree;
  try
  {
    tree = YAML::LoadFile(path);
  }
  catch (const YAML::Exception& e)
  {
    throw ConfigError(path, "(file)", std::string("not valid YAML: ") + e.what());
  }
  refuseDuplicateKeys(path, tree);
  return tree;
}

Area readArea(const Reader& r, const YAML::Node& node, const std::string& key, const std::string& name)
{
  Area a;
  a.name = name;
  a.x = r.number(node, "x", key);
  a.y = r.number(node, "y", key);
  const YAML::Node size = r.child(node, "size", key);
  const std::string skey = key + ".size";
  if (!size.IsSequence() || size.size() != 2)
    r.fail(skey, "expected 2 numbers");
  a.size_x = r.checkNumber(size[0], skey + "[0]", true);
  a.size_y = r.checkNumber(size[1], skey + "[1]", true);
  return a;
}

bool overlaps(const Area& a, const Area& b)
{
  return std::abs(a.x - b.x) < (a.size_x + b.size_x) / 2.0 && std::abs(a.y - b.y) < (a.size_y + b.size_y) / 2.0;
}

// Empty when every point lies in the reach band, else the problem sentence.
std::string reachProblem(const Workcell& wc, const std::vector<std::pair<double, double>>& points)
{
  double lo = 1e300, hi = -1e300;
  for (const auto& p : points)
  {
    const double d = wc.distanceFromBase(p.first, p.second);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  if (hi > wc.reach_max || lo < wc.reach_min)
  {
    const double far = hi > wc.reach_max ? hi : lo;
    return fmt("out of the arm's reach: %.3f m from the base (reach %.3f to %.3f m)", far, wc.reach_min,
               wc.reach_max);
  }
  return "";
}

std::string resolve(const std::string& base_file, const std::string& name)
{
  const std::filesystem::path p(name);
  if (p.is_absolute())
    return name;
  // relative to where the naming file really is (through links), as a person reading it would expect
  std::error_code ec;
  std::filesystem::path base = std::filesystem::canonical(base_file, ec);
  if (ec)
    base = base_file;
  return (base.parent_path() / p).lexically_normal().string();
}
}  // namespace

namespace
{
struct ShapeInfo
{
  Shape shape;
  std::string name;
};
const std::vector<ShapeInfo>& shapes()
{
  static const std::vector<ShapeInfo> s{ { Shape::CYLINDER, "cylinder" }, { Shape::BOX, "box" },
                                         { Shape::TRIANGLE, "triangle" } };
  return s;
}
}  // namespace

const std::string& shapeName(Shape shape)
{
  for (const auto& s : shapes())
    if (s.shape == shape)
      return s.name;
  throw std::invalid_argument("shape " + std::to_string(static_cast<int>(shape)) + " has no name");
}

bool shapeFromName(const std::string& name, Shape* shape)
{
  for (const auto& s : shapes())
    if (s.name == name)
    {
      *shape = s.shape;
      return true;
    }
  return false;
}

std::string shapeNames()
{
  std::string out;
  const auto& s = shapes();
  for (std::size_t i = 0; i < s.size(); ++i)
    out += (i == 0 ? "" : i + 1 == s.size() ? " or " : ", ") + s[i].name;
  return out;
}

std::size_t ComponentType::sizeCount(Shape shape)
{
  switch (shape)
  {
    case Shape::BOX:
      return 3;
    case Shape::CYLINDER:
    case Shape::TRIANGLE:
      return 2;
  }
  return 0;
}

double ComponentType::footprint() const
{
  switch (shape)
  {
    case Shape::CYLINDER:
      return size[0];
    case Shape::BOX:
      return std::hypot(size[0], size[1]);
    case Shape::TRIANGLE:
      return 2.0 * size[0] / std::sqrt(3.0);
  }
  return 0.0;
}

double ComponentType::area() const
{
  switch (shape)
  {
    case Shape::CYLINDER:
      return M_PI * size[0] * size[0] / 4.0;
    case Shape::BOX:
      return size[0] * size[1];
    case Shape::TRIANGLE:
      return std::sqrt(3.0) / 4.0 * size[0] * size[0];
  }
  return 0.0;
}

std::vector<std::pair<double, double>> ComponentType::outline(int circle_points) const
{
  std::vector<std::pair<double, double>> pts;
  int n = 0;
  double r = 0.0;
  switch (shape)
  {
    case Shape::BOX:
      return { { -size[0] / 2, -size[1] / 2 }, { size[0] / 2, -size[1] / 2 }, { size[0] / 2, size[1] / 2 },
               { -size[0] / 2, size[1] / 2 } };
    case Shape::CYLINDER:
      n = circle_points;
      r = size[0] / 2.0;
      break;
    case Shape::TRIANGLE:
      n = 3;
      r = size[0] / std::sqrt(3.0);  // the circumradius
      break;
  }
  for (int k = 0; k < n; ++k)
    pts.emplace_back(r * std::cos(k * 2.0 * M_PI / n), r * std::sin(k * 2.0 * M_PI / n));
  return pts;
}

void ComponentType::extentRange(double theta_deg, double direction_deg, double* lo, double* hi) const
{
  if (shape == Shape::CYLINDER)
  {
    *lo = -size[0] / 2.0;
    *hi = size[0] / 2.0;
    return;
  }
  const double t = theta_deg * M_PI / 180.0, d = direction_deg * M_PI / 180.0;
  const double c = std::cos(t), s = std::sin(t), dx = std::cos(d), dy = std::sin(d);
  *lo = 1e9;
  *hi = -1e9;
  for (const auto& p : outline())
  {
    const double v = (c * p.first - s * p.second) * dx + (s * p.first + c * p.second) * dy;
    *lo = std::min(*lo, v);
    *hi = std::max(*hi, v);
  }
}

double ComponentType::extentAcross(double theta_deg, double direction_deg) const
{
  double lo, hi;
  extentRange(theta_deg, direction_deg, &lo, &hi);
  return hi - lo;
}

double ComponentType::shapeSymmetry(Shape shape)
{
  switch (shape)
  {
    case Shape::BOX:
      return 180.0;
    case Shape::TRIANGLE:
      return 120.0;
    case Shape::CYLINDER:
      return 0.0;
  }
  return 0.0;
}

bool Compartment::acceptsType(const std::string& type) const
{
  return contains(accepts, type);
}

bool Area::contains(double px, double py, double margin) const
{
  return std::abs(px - x) <= size_x / 2.0 - margin && std::abs(py - y) <= size_y / 2.0 - margin;
}

std::vector<std::pair<double, double>> Area::corners() const
{
  const double hx = size_x / 2.0, hy = size_y / 2.0;
  return { { x - hx, y - hy }, { x - hx, y + hy }, { x + hx, y - hy }, { x + hx, y + hy } };
}

const Compartment* Workcell::compartment(const std::string& id) const
{
  for (const auto& c : compartments)
    if (c.id == id)
      return &c;
  return nullptr;
}

std::pair<double, double> Workcell::compartmentCenter(int row, int col) const
{
  const double u = (col - (cols + 1) / 2.0) * pitch_x;
  const double v = ((rows + 1) / 2.0 - row) * pitch_y;
  const double c = std::cos(theta * M_PI / 180.0), s = std::sin(theta * M_PI / 180.0);
  return { x + c * u - s * v, y + s * u + c * v };
}

std::pair<double, double> Workcell::toBin(double px, double py) const
{
  const double c = std::cos(theta * M_PI / 180.0), s = std::sin(theta * M_PI / 180.0);
  const double dx = px - x, dy = py - y;
  return { c * dx + s * dy, -s * dx + c * dy };
}

const Compartment* Workcell::compartmentAt(double px, double py) const
{
  const auto uv = toBin(px, py);
  const int col = static_cast<int>(std::lround(uv.first / pitch_x + (cols + 1) / 2.0));
  const int row = static_cast<int>(std::lround((rows + 1) / 2.0 - uv.second / pitch_y));
  if (row < 1 || row > rows || col < 1 || col > cols)
    return nullptr;
  const double cu = (col - (cols + 1) / 2.0) * pitch_x;
  const double cv = ((rows + 1) / 2.0 - row) * pitch_y;
  if (std::abs(uv.first - cu) > size_x / 2.0 || std::abs(uv.second - cv) > size_y / 2.0)
    return nullptr;
  return &compartments[static_cast<std::size_t>((row - 1) * cols + (col - 1))];
}

bool Workcell::inBin(double px, double py, double margin) const
{
  const auto uv = toBin(px, py);
  return std::abs(uv.first) <= cols * pitch_x / 2.0 + margin && std::abs(uv.second) <= rows * pitch_y / 2.0 + margin;
}

double Workcell::distanceFromBase(double px, double py) const
{
  return std::hypot(px - base_x, py - base_y);
}

bool Workcell::inReach(double px, double py) const
{
  const double d = distanceFromBase(px, py);
  return d >= reach_min && d <= reach_max;
}

CameraViewpoint loadCameraViewpoint(const std::string& path)
{
  const Reader r(path);
  const YAML::Node tree = parse(path);
  if (!tree.IsMap())
    r.fail("camera", "missing key");
  const YAML::Node pose = r.child(r.child(tree, "camera", ""), "pose", "camera");
  CameraViewpoint v;
  v.x = r.number(pose, "x", "camera.pose");
  v.y = r.number(pose, "y", "camera.pose");
  v.z = r.number(pose, "z", "camera.pose");
  if (!(v.z > 0.0))
    r.fail("camera.pose.z", "the camera must be above the tabletop (z > 0)");
  return v;
}

ComponentTypes loadComponentTypes(const std::string& path)
{
  const Reader r(path);
  const YAML::Node tree = parse(path);
  if (!tree.IsMap())
    r.fail("component_types", "missing key");
  const YAML::Node types_node = r.child(tree, "component_types", "");
  const std::string key = "component_types";
  r.mapping(types_node, key);
  if (types_node.size() == 0)
    r.fail(key, "must list at least one type");
  ComponentTypes types;
  for (const auto& item : types_node)
  {
    const std::string name = item.first.Scalar();
    const YAML::Node node = item.second;
    const std::string tkey = key + "." + name;
    if (!std::regex_match(name, TYPE_NAME) || name == "workcell")
      r.fail(tkey, "invalid type name (lower case letters, digits and _, not \"workcell\")");
    r.mapping(node, tkey);
    ComponentType t;
    t.name = name;
    const std::string shape = r.string(node, "shape", tkey);
    if (!shapeFromName(shape, &t.shape))
      r.fail(tkey + ".shape", "unknown shape '" + shape + "' (expected " + shapeNames() + ")");
    const std::size_t expected = ComponentType::sizeCount(t.shape);
    const YAML::Node size = r.child(node, "size", tkey);
    const std::string skey = tkey + ".size";
    if (!size.IsSequence() || size.size() != expected)
      r.fail(skey, "expected " + std::to_string(expected) + " numbers for a " + shape);
    for (std::size_t i = 0; i < size.size(); ++i)
      t.size.push_back(r.checkNumber(size[i], skey + "[" + std::to_string(i) + "]", true));
    t.mttf = r.number(node, "mttf", tkey, true);
    const YAML::Node failure = r.child(node, "failure", tkey);
    const std::string fkey = tkey + ".failure";
    t.distribution = r.string(failure, "distribution", fkey);
    if (t.distribution != "exponential" && t.distribution != "weibull")
      r.fail(fkey + ".distribution",
             "unknown distribution '" + t.distribution + "' (expected exponential or weibull)");
    t.weibull_shape = t.distribution == "weibull" ? r.number(failure, "shape", fkey, true) : 1.0;
    t.self_test = r.numberOr(failure, "self_test", fkey, 0.0, false, true);
    t.replace_after = r.numberOr(node, "replace_after", tkey, t.mttf, true);
    types[name] = t;
  }
  return types;
}

Workcell loadWorkcell(const std::string& path, const ComponentTypes& types)
{
  const Reader r(path);
  const YAML::Node tree = parse(path);
  if (!tree.IsMap())
    r.fail("workcell", "missing key");
  Workcell wc;
  const std::string wkey = "workcell";
  const YAML::Node w = r.child(tree, "workcell", "");
  r.mapping(w, wkey);
  wc.rows = r.integer(w, "rows", wkey, 1);
  wc.cols = r.integer(w, "cols", wkey, 1);
  const YAML::Node pose = r.child(w, "pose", wkey);
  wc.x = r.number(pose, "x", wkey + ".pose");
  wc.y = r.number(pose, "y", wkey + ".pose");
  wc.theta = r.number(pose, "theta", wkey + ".pose");
  const YAML::Node pitch = r.child(w, "pitch", wkey);
  wc.pitch_x = r.number(pitch, "x", wkey + ".pitch", true);
  wc.pitch_y = r.number(pitch, "y", wkey + ".pitch", true);
  const std::string ckey = wkey + ".compartment_size";
  const YAML::Node csize = r.child(w, "compartment_size", wkey);
  wc.size_x = r.number(csize, "x", ckey, true);
  wc.size_y = r.number(csize, "y", ckey, true);
  wc.depth = r.number(csize, "depth", ckey, true);
  if (wc.size_x > wc.pitch_x)
    r.fail(ckey + ".x", fmt("compartments overlap: size %.3f m exceeds pitch %.3f m", wc.size_x, wc.pitch_x));
  if (wc.size_y > wc.pitch_y)
    r.fail(ckey + ".y", fmt("compartments overlap: size %.3f m exceeds pitch %.3f m", wc.size_y, wc.pitch_y));

  const YAML::Node table = r.child(tree, "table", "");
  const double x_min = r.number(table, "x_min", "table"), x_max = r.number(table, "x_max", "table");
  const double y_min = r.number(table, "y_min", "table"), y_max = r.number(table, "y_max", "table");
  if (x_min >= x_max)
    r.fail("table.x_max", "must be greater than x_min");
  if (y_min >= y_max)
    r.fail("table.y_max", "must be greater than y_min");
  wc.table = Area{ "table", (x_min + x_max) / 2.0, (y_min + y_max) / 2.0, x_max - x_min, y_max - y_min };

  const YAML::Node robot = r.child(tree, "robot", "");
  const YAML::Node base = r.child(robot, "base", "robot");
  wc.base_x = r.number(base, "x", "robot.base");
  wc.base_y = r.number(base, "y", "robot.base");
  wc.base_theta = r.number(base, "theta", "robot.base");
  const YAML::Node reach = r.child(robot, "reach", "robot");
  wc.reach_min = r.number(reach, "min", "robot.reach", false, true);
  wc.reach_max = r.number(reach, "max", "robot.reach", true);
  if (wc.reach_min >= wc.reach_max)
    r.fail("robot.reach.max", "must be greater than min");
  if (!wc.onTable(wc.base_x, wc.base_y))
    r.fail("robot.base", "off the table");

  const std::string lkey = wkey + ".compartments";
  const YAML::Node labels = r.child(w, "compartments", wkey);
  r.mapping(labels, lkey);
  for (const auto& item : labels)
  {
    const std::string id = item.first.Scalar();
    std::smatch m;
    if (!std::regex_match(id, m, COMPARTMENT_ID) || std::stoi(m[1]) < 1 || std::stoi(m[1]) > wc.rows ||
        std::stoi(m[2]) < 1 || std::stoi(m[2]) > wc.cols)
      r.fail(lkey + "." + id,
             "not a compartment of a " + std::to_string(wc.rows) + " x " + std::to_string(wc.cols) + " bin");
  }
  const double inner = std::min(wc.size_x, wc.size_y);
  for (int row = 1; row <= wc.rows; ++row)
  {
    for (int col = 1; col <= wc.cols; ++col)
    {
      Compartment comp;
      comp.id = "compartment-" + std::to_string(row) + "-" + std::to_string(col);
      comp.row = row;
      comp.col = col;
      const std::string ikey = lkey + "." + comp.id;
      const YAML::Node label = r.child(labels, comp.id, lkey);
      if (!label.IsSequence())
        r.fail(ikey, "must be a list of component types");
      if (label.size() == 0)
        r.fail(ikey, "label is empty");
      for (const auto& t : label)
      {
        const std::string type = t.IsScalar() ? t.Scalar() : "";
        const auto it = types.find(type);
        if (it == types.end())
          r.fail(ikey, "unknown type '" + type + "'");
        if (it->second.footprint() > inner)
          r.fail(ikey, "type '" + type + "'" +
                           fmt(" (footprint %.3f m) does not fit the compartment (%.3f m)", it->second.footprint(), inner));
        comp.accepts.push_back(type);
      }
      const auto centre = wc.compartmentCenter(row, col);
      comp.x = centre.first;
      comp.y = centre.second;
      wc.compartments.push_back(comp);
    }
  }

  const double c = std::cos(wc.theta * M_PI / 180.0), s = std::sin(wc.theta * M_PI / 180.0);
  const double bhx = wc.cols * wc.pitch_x / 2.0, bhy = wc.rows * wc.pitch_y / 2.0;
  for (double u : { -bhx, bhx })
    for (double v : { -bhy, bhy })
      if (!wc.onTable(wc.x + c * u - s * v, wc.y + s * u + c * v))
        r.fail(wkey + ".pose", "the bin does not lie on the table");
  for (const auto& comp : wc.compartments)
  {
    std::vector<std::pair<double, double>> pts;
    for (double u : { -wc.size_x / 2.0, wc.size_x / 2.0 })
      for (double v : { -wc.size_y / 2.0, wc.size_y / 2.0 })
        pts.emplace_back(comp.x + c * u - s * v, comp.y + s * u + c * v);
    const std::string problem = reachProblem(wc, pts);
    if (!problem.empty())
      r.fail(lkey + "." + comp.id, problem);
  }

  const YAML::Node areas = r.child(tree, "areas", "");
  r.mapping(areas, "areas");
  for (const auto& name : AREA_NAMES)
    wc.areas[name] = readArea(r, r.child(areas, name, "areas"), "areas." + name, name);
  for (const auto& name : OPTIONAL_AREA_NAMES)
    if (areas[name])
      wc.areas[name] = readArea(r, r.child(areas, name, "areas"), "areas." + name, name);
  const Area bin_box{ "bin", wc.x, wc.y, 2 * (std::abs(c) * bhx + std::abs(s) * bhy),
                      2 * (std::abs(s) * bhx + std::abs(c) * bhy) };
  for (const auto& kv : wc.areas)
  {
    const std::string& name = kv.first;
    const Area& area = kv.second;
    const std::string nkey = "areas." + name;
    auto corners = area.corners();
    for (const auto& p : corners)
      if (!wc.onTable(p.first, p.second))
        r.fail(nkey, "off the table");
    corners.emplace_back(area.x, area.y);
    const std::string problem = reachProblem(wc, corners);
    if (!problem.empty())
      r.fail(nkey, problem);
    if (overlaps(area, bin_box))
      r.fail(nkey, "overlaps the bin");
  }
  if (overlaps(wc.areas["staging"], wc.areas["scrap"]))
    r.fail("areas.scrap", "overlaps the staging area");
  const auto store = wc.areas.find("store");
  if (store != wc.areas.end())
    for (const auto& other : AREA_NAMES)
      if (overlaps(store->second, wc.areas[other]))
        r.fail("areas.store", "overlaps the " + other + " area");
  return wc;
}

Scenario loadScenario(const std::string& path)
{
  const Reader r(path);
  const YAML::Node tree = parse(path);
  if (!tree.IsMap())
    r.fail("scenario", "missing key");
  Scenario sc;
  sc.path = path;
  const std::string skey = "scenario";
  const YAML::Node s = r.child(tree, "scenario", "");
  r.mapping(s, skey);
  sc.name = r.string(s, "name", skey);
  if (r.has(s, "description"))
    sc.description = s["description"].Scalar();
  sc.component_types_file = resolve(path, r.string(s, "component_types", skey));
  sc.workcell_file = resolve(path, r.string(s, "workcell", skey));
  for (const auto& entry : { std::make_pair(std::string("component_types"), sc.component_types_file),
                             std::make_pair(std::string("workcell"), sc.workcell_file) })
  {
    std::ifstream probe(entry.second);
    if (!probe.good())
      r.fail(skey + "." + entry.first, "file not found: " + entry.second);
  }
  sc.component_types = loadComponentTypes(sc.component_types_file);
  sc.workcell = loadWorkcell(sc.workcell_file, sc.component_types);
  sc.seed = r.integer(s, "seed", skey, 0);
  sc.duration = r.number(s, "duration", skey, true);
  const ComponentTypes& types = sc.component_types;
  const Workcell& wc = sc.workcell;
  for (const auto& a : ACTIONS)
    sc.random_rates[a] = 0.0;

  std::map<std::string, int> counters;
  auto newId = [&counters](const std::string& t) { return t + "-" + std::to_string(++counters[t]); };
  auto onTable = [&](double x, double y, const std::string& key) {
    if (!wc.onTable(x, y))
      r.fail(key, fmt("off the table at (%.3f, %.3f)", x, y));
  };

  const std::string okey = skey + ".initial_objects";
  const YAML::Node objects = r.child(s, "initial_objects", skey);
  if (!objects.IsSequence())
    r.fail(okey, "must be a list");
  std::map<std::string, std::string> used;
  for (std::size_t i = 0; i < objects.size(); ++i)
  {
    const YAML::Node node = objects[i];
    const std::string ikey = okey + "[" + std::to_string(i) + "]";
    r.mapping(node, ikey);
    ScenarioObject o;
    o.type = r.string(node, "type", ikey);
    if (!types.count(o.type))
      r.fail(ikey + ".type", "unknown type '" + o.type + "'");
    if (node["compartment"].IsDefined())
    {
      o.compartment = r.string(node, "compartment", ikey);
      const Compartment* comp = wc.compartment(o.compartment);
      if (!comp)
        r.fail(ikey + ".compartment", "unknown compartment '" + o.compartment + "'");
      if (used.count(o.compartment))
        r.fail(ikey + ".compartment", o.compartment + " already holds " + used[o.compartment]);
      o.id = newId(o.type);
      used[o.compartment] = o.id;
      o.x = comp->x;
      o.y = comp->y;
    }
    else
    {
      o.x = r.number(node, "x", ikey);
      o.y = r.number(node, "y", ikey);
      o.theta = r.numberOr(node, "theta", ikey, 0.0);
      onTable(o.x, o.y, ikey);
      o.id = newId(o.type);
    }
    sc.initial_objects.push_back(o);
  }

  if (r.has(s, "spare_supply"))
  {
    const std::string sup = skey + ".spare_supply";
    const YAML::Node supply = s["spare_supply"];
    r.mapping(supply, sup);
    sc.spare_rate = r.number(supply, "rate", sup, false, true);
    const YAML::Node mix = r.child(supply, "types", sup);
    r.mapping(mix, sup + ".types");
    double total = 0.0;
    for (const auto& item : mix)
    {
      const std::string t = item.first.Scalar();
      const std::string tkey = sup + ".types." + t;
      if (!types.count(t))
        r.fail(tkey, "unknown type '" + t + "'");
      sc.spare_types[t] = r.checkNumber(item.second, tkey, false, true);
      total += sc.spare_types[t];
    }
    if (total <= 0.0)
      r.fail(sup + ".types", "weights must add up to more than zero");
    sc.spare_area = r.string(supply, "area", sup);
    if (!wc.areas.count(sc.spare_area))
      r.fail(sup + ".area", "unknown area '" + sc.spare_area + "'");
    sc.max_spares = r.integer(supply, "max_spares", sup, 0);
    sc.collect_scrap = r.numberOr(supply, "collect_scrap", sup, 0.0, false, true);
  }

  const std::string ekey = skey + ".events";
  if (r.has(s, "events"))
  {
    const YAML::Node events = s["events"];
    if (!events.IsSequence())
      r.fail(ekey, "must be a list");
    for (std::size_t i = 0; i < events.size(); ++i)
    {
      const YAML::Node node = events[i];
      const std::string ikey = ekey + "[" + std::to_string(i) + "]";
      r.mapping(node, ikey);
      ScenarioEvent ev;
      ev.t = r.number(node, "t", ikey, false, true);
      if (ev.t > sc.duration)
        r.fail(ikey + ".t", fmt("after the end of the scenario (%.1f s)", sc.duration));
      ev.action = r.string(node, "action", ikey);
      if (!contains(ACTIONS, ev.action))
        r.fail(ikey + ".action", "unknown action '" + ev.action + "' (expected add, move, remove or break)");
      if (ev.action == "add")
      {
        ev.type = r.string(node, "type", ikey);
        if (!types.count(ev.type))
          r.fail(ikey + ".type", "unknown type '" + ev.type + "'");
      }
      else
      {
        ev.object = r.string(node, "object", ikey);
        std::smatch m;
        if (!std::regex_match(ev.object, m, OBJECT_ID) || !types.count(m[1]))
          r.fail(ikey + ".object", "unknown object id '" + ev.object + "'");
      }
      if (ev.action == "add" || ev.action == "move")
      {
        ev.x = r.number(node, "x", ikey);
        ev.y = r.number(node, "y", ikey);
        ev.theta = r.numberOr(node, "theta", ikey, 0.0);
        onTable(ev.x, ev.y, ikey);
      }
      sc.events.push_back(ev);
    }
    std::stable_sort(sc.events.begin(), sc.events.end(),
                     [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t < b.t; });
  }

  if (r.has(s, "random_events"))
  {
    const std::string rkey = skey + ".random_events";
    const YAML::Node rnd = s["random_events"];
    r.mapping(rnd, rkey);
    if (r.has(rnd, "rates"))
    {
      const YAML::Node rates = rnd["rates"];
      r.mapping(rates, rkey + ".rates");
      for (const auto& item : rates)
      {
        const std::string a = item.first.Scalar();
        const std::string akey = rkey + ".rates." + a;
        if (!contains(ACTIONS, a))
          r.fail(akey, "unknown action '" + a + "' (expected add, move, remove or break)");
        sc.random_rates[a] = r.checkNumber(item.second, akey, false, true);
      }
    }
    if (r.has(rnd, "adversarial"))
    {
      const std::string v = rnd["adversarial"].Scalar();
      if (v != "true" && v != "false")
        r.fail(rkey + ".adversarial", "must be true or false");
      sc.adversarial = v == "true";
    }
  }
  return sc;
}

void useScenarioFiles(const std::string& scenario_file, std::string* component_types_file, std::string* workcell_file)
{
  if (scenario_file.empty())
    return;
  const Scenario sc = loadScenario(scenario_file);
  *component_types_file = sc.component_types_file;
  if (workcell_file)
    *workcell_file = sc.workcell_file;
}

}  // namespace workcell_description
