// Loaders for the workcell description files: component types, the workcell, scenarios.
//
// No ROS here: the structs are plain data and the loaders only read YAML. Every problem throws
// ConfigError naming the file, the key (a dotted path) and the problem, in the same words as the
// Python loader (src/workcell_description/config.py); both are tested against test/bad_configs/.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace workcell_description
{
/** @brief A description file is malformed: carries the file, the dotted key and the problem. */
class ConfigError : public std::runtime_error
{
public:
  ConfigError(const std::string& file, const std::string& key, const std::string& problem)
    : std::runtime_error(file + ": " + key + ": " + problem), file_(file), key_(key), problem_(problem)
  {
  }
  const std::string& file() const
  {
    return file_;
  }
  const std::string& key() const
  {
    return key_;
  }
  const std::string& problem() const
  {
    return problem_;
  }

private:
  std::string file_;
  std::string key_;
  std::string problem_;
};

/** @brief The shapes a component type can have. A new shape is added here, in the functions of
 *  ComponentType that switch on it (config.cpp), in the Python loader's SHAPES (config.py), and in
 *  the classifier's training data; nothing else names a shape. */
enum class Shape
{
  CYLINDER,  // size: [diameter, height]
  BOX,       // size: [x, y, z]
  TRIANGLE,  // an equilateral prism, size: [side, height]
};

/** @brief "cylinder", "box" or "triangle": the shape's name in the description files. */
const std::string& shapeName(Shape shape);
/** @brief The shape of that name; false for an unknown name. */
bool shapeFromName(const std::string& name, Shape* shape);
/** @brief The known names, for error messages: "cylinder, box or triangle". */
std::string shapeNames();

/** @brief One component type: shape, size (m), MTTF (s), failure distribution, replace_after (s). */
struct ComponentType
{
  std::string name;
  Shape shape = Shape::CYLINDER;
  std::vector<double> size;   // cylinder: [diameter, height]; box: [x, y, z]; triangle: [side, height]
  double mttf = 0.0;
  std::string distribution;   // exponential | weibull
  double weibull_shape = 1.0;
  double replace_after = 0.0;
  /** s between the breadboard's self-tests: a failure shows only at the next one (0: at once). */
  double self_test = 0.0;

  /** @brief How many numbers `size` holds for a shape. */
  static std::size_t sizeCount(Shape shape);
  /** @brief Height of the component above its resting face. */
  double height() const
  {
    return size.back();
  }
  /** @brief Diameter of the smallest circle holding the outline seen from above. */
  double footprint() const;
  /** @brief Area of the outline seen from above (m^2). */
  double area() const;
  /** @brief The outline seen from above, around the centre, counter-clockwise (m): the rectangle x by y,
   *  the triangle with a vertex along +x, a cylinder as a polygon of circle_points vertices. */
  std::vector<std::pair<double, double>> outline(int circle_points = 48) const;
  /** @brief The outline, turned by theta_deg, as an interval along the table direction direction_deg
   *  from its centre (a triangle's is not symmetric: its centroid is nearer a side than a vertex). */
  void extentRange(double theta_deg, double direction_deg, double* lo, double* hi) const;
  /** @brief Width of that interval: what the fingers must open to when they close along direction_deg. */
  double extentAcross(double theta_deg, double direction_deg) const;
  /** @brief Degrees after which the outline repeats: box 180, triangle 120, cylinder 0 (any turn). */
  double symmetry() const
  {
    return shapeSymmetry(shape);
  }
  static double shapeSymmetry(Shape shape);
};

using ComponentTypes = std::map<std::string, ComponentType>;

/** @brief One compartment of the bin: id, row, column, centre (table frame) and label. */
struct Compartment
{
  std::string id;
  int row = 0;
  int col = 0;
  double x = 0.0;
  double y = 0.0;
  std::vector<std::string> accepts;

  /** @brief True if the label accepts this component type. */
  bool acceptsType(const std::string& type) const;
};

/** @brief An axis-aligned rectangle on the tabletop centred at (x y). */
struct Area
{
  std::string name;
  double x = 0.0;
  double y = 0.0;
  double size_x = 0.0;
  double size_y = 0.0;

  bool contains(double px, double py, double margin = 0.0) const;
  std::vector<std::pair<double, double>> corners() const;
};

/** @brief The N x M bin, the tabletop, its areas and the arm's reach band. */
struct Workcell
{
  int rows = 0;
  int cols = 0;
  double x = 0.0;  // bin centre, table frame
  double y = 0.0;
  double theta = 0.0;  // degrees
  double pitch_x = 0.0;
  double pitch_y = 0.0;
  double size_x = 0.0;  // inner size of one compartment
  double size_y = 0.0;
  double depth = 0.0;
  std::vector<Compartment> compartments;  // row-major
  Area table;
  std::map<std::string, Area> areas;  // staging, scrap, and store if given
  double base_x = 0.0;
  double base_y = 0.0;
  double base_theta = 0.0;
  double reach_min = 0.0;
  double reach_max = 0.0;

  /** @brief The compartment with this id, or nullptr. */
  const Compartment* compartment(const std::string& id) const;
  /** @brief The compartment whose inner area holds (px py), or nullptr. */
  const Compartment* compartmentAt(double px, double py) const;
  /** @brief Centre of compartment-row-col in the table frame (interface.md). */
  std::pair<double, double> compartmentCenter(int row, int col) const;
  /** @brief Table point in the bin frame (origin at the bin centre). */
  std::pair<double, double> toBin(double px, double py) const;
  /** @brief True if (px py) lies over the bin's outer footprint, grown by margin. */
  bool inBin(double px, double py, double margin = 0.0) const;
  bool onTable(double px, double py) const
  {
    return table.contains(px, py);
  }
  double distanceFromBase(double px, double py) const;
  bool inReach(double px, double py) const;
};

/** @brief An object present at the start: in a compartment, or on the table at (x y theta). */
struct ScenarioObject
{
  std::string id;
  std::string type;
  std::string compartment;  // empty: on the table
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/** @brief A scripted external-agent event: add, move, remove or break, at time t. */
struct ScenarioEvent
{
  double t = 0.0;
  std::string action;
  std::string object;  // move, remove, break
  std::string type;    // add
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
};

/** @brief A scenario: its files, initial objects, seed, duration, spare supply and events. */
struct Scenario
{
  std::string path;
  std::string name;
  std::string description;
  std::string component_types_file;
  std::string workcell_file;
  ComponentTypes component_types;
  Workcell workcell;
  int seed = 0;
  double duration = 0.0;
  std::vector<ScenarioObject> initial_objects;
  double spare_rate = 0.0;
  std::map<std::string, double> spare_types;
  std::string spare_area = "staging";
  int max_spares = 0;
  /** s between the scrap area's emptying by whoever brings the spares (0: never). */
  double collect_scrap = 0.0;
  std::vector<ScenarioEvent> events;  // sorted by t
  std::map<std::string, double> random_rates;
  bool adversarial = false;
};

/** @brief Where the fixed overhead camera looks from: camera.yaml's pose (table frame, metres). */
struct CameraViewpoint
{
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;  // above the tabletop
};

/** @brief The viewpoint of a camera file (camera.yaml). Throws ConfigError. */
CameraViewpoint loadCameraViewpoint(const std::string& path);

/** @brief Load and validate a component types file. Throws ConfigError. */
ComponentTypes loadComponentTypes(const std::string& path);

/** @brief Load and validate a workcell file against the component types. Throws ConfigError. */
Workcell loadWorkcell(const std::string& path, const ComponentTypes& types);

/** @brief Load and validate a scenario and the two files it names. Throws ConfigError. */
Scenario loadScenario(const std::string& path);

/** @brief A node's description files: given a scenario (scenario_file not ""), the component types and
 *  the workcell it names replace the ones given, so that every node of a run reads the same ones
 *  (workcell_file may be null for a node that needs only the types). Throws ConfigError. */
void useScenarioFiles(const std::string& scenario_file, std::string* component_types_file, std::string* workcell_file);

}  // namespace workcell_description
