// The C++ loader accepts the shipped files and refuses every bad file as cases.yaml says
// (the same cases as test/test_config.py).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "workcell_description/config.h"

using namespace workcell_description;

namespace
{
const std::string TEST_DIR_PATH = TEST_DIR;
const std::string CONFIG = TEST_DIR_PATH + "/../config";
const std::string BAD = TEST_DIR_PATH + "/bad_configs";
}  // namespace

TEST(Config, ShippedFilesLoad)
{
  const ComponentTypes types = loadComponentTypes(CONFIG + "/component_types.yaml");
  ASSERT_EQ(types.size(), 3u);
  EXPECT_EQ(shapeName(types.at("cylinder").shape), "cylinder");
  EXPECT_DOUBLE_EQ(types.at("cylinder").replace_after, 480.0);
  EXPECT_EQ(types.at("cylinder").distribution, "weibull");
  EXPECT_DOUBLE_EQ(types.at("cylinder").weibull_shape, 2.0);
  EXPECT_NEAR(types.at("box").footprint(), std::hypot(0.030, 0.024), 1e-12);

  const Workcell wc = loadWorkcell(CONFIG + "/workcell.yaml", types);
  EXPECT_EQ(wc.rows, 3);
  EXPECT_EQ(wc.cols, 3);
  ASSERT_EQ(wc.compartments.size(), 9u);
  const Compartment* c = wc.compartment("compartment-1-1");
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->x, 0.18, 1e-12);
  EXPECT_NEAR(c->y, 0.06, 1e-12);
  ASSERT_NE(wc.compartmentAt(0.32, -0.08), nullptr);
  EXPECT_EQ(wc.compartmentAt(0.32, -0.08)->id, "compartment-3-3");
  EXPECT_EQ(wc.compartmentAt(0.21, 0.03), nullptr);
  EXPECT_EQ(wc.compartmentAt(0.10, 0.22), nullptr);
  EXPECT_TRUE(wc.areas.at("staging").contains(0.10, 0.22));
  EXPECT_TRUE(wc.compartment("compartment-1-2")->acceptsType("box"));
  EXPECT_FALSE(wc.compartment("compartment-1-1")->acceptsType("box"));
}

TEST(Config, ScenariosLoad)
{
  const Scenario def = loadScenario(CONFIG + "/scenarios/default.yaml");
  ASSERT_GE(def.initial_objects.size(), 3u);
  EXPECT_EQ(def.initial_objects[0].id, "cylinder-1");
  EXPECT_EQ(def.initial_objects[1].id, "box-1");
  EXPECT_EQ(def.initial_objects[2].id, "box-2");
  EXPECT_EQ(def.events.size(), 4u);
  EXPECT_GT(def.spare_rate, 0.0);

  const Scenario large = loadScenario(CONFIG + "/scenarios/large.yaml");
  EXPECT_EQ(large.workcell.compartments.size(), 100u);
  int installed = 0;
  for (const auto& o : large.initial_objects)
    installed += o.compartment.empty() ? 0 : 1;
  EXPECT_EQ(installed, 90);
}

TEST(Config, EveryBadFileIsRefusedNamingFileKeyAndProblem)
{
  const YAML::Node cases = YAML::LoadFile(BAD + "/cases.yaml")["cases"];
  ASSERT_GE(cases.size(), 25u);
  const ComponentTypes types = loadComponentTypes(CONFIG + "/component_types.yaml");
  for (const auto& c : cases)
  {
    const std::string file = c["file"].as<std::string>();
    const std::string kind = c["kind"].as<std::string>();
    const std::string path = BAD + "/" + file;
    SCOPED_TRACE(file);
    try
    {
      if (kind == "component_types")
        loadComponentTypes(path);
      else if (kind == "workcell")
        loadWorkcell(path, types);
      else
        loadScenario(path);
      ADD_FAILURE() << file << " was accepted";
    }
    catch (const ConfigError& e)
    {
      const std::string base = e.file().substr(e.file().find_last_of('/') + 1);
      EXPECT_EQ(base, file) << e.what();
      EXPECT_EQ(e.key(), c["key"].as<std::string>()) << e.what();
      EXPECT_NE(e.problem().find(c["problem"].as<std::string>()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos);
    }
  }
}

TEST(Shape, NamesRoundTripAndUnknownNamesAreNoShape)
{
  for (Shape s : { Shape::CYLINDER, Shape::BOX, Shape::TRIANGLE })
  {
    Shape back = Shape::CYLINDER;
    ASSERT_TRUE(shapeFromName(shapeName(s), &back)) << shapeName(s);
    EXPECT_EQ(back, s);
  }
  Shape s;
  EXPECT_FALSE(shapeFromName("hexagon", &s));
  EXPECT_FALSE(shapeFromName("Box", &s));
  EXPECT_EQ(shapeNames(), "cylinder, box or triangle");
}

TEST(Shape, TheGeometryOfEachShapeLivesOnTheType)
{
  ComponentType c;
  c.shape = Shape::CYLINDER;
  c.size = { 0.03, 0.05 };
  ComponentType b;
  b.shape = Shape::BOX;
  b.size = { 0.04, 0.02, 0.03 };
  ComponentType t;
  t.shape = Shape::TRIANGLE;
  t.size = { 0.03, 0.02 };
  EXPECT_NEAR(c.area(), M_PI * 0.03 * 0.03 / 4.0, 1e-12);
  EXPECT_NEAR(b.area(), 0.04 * 0.02, 1e-12);
  EXPECT_NEAR(t.area(), std::sqrt(3.0) / 4.0 * 0.03 * 0.03, 1e-12);
  EXPECT_NEAR(b.footprint(), std::hypot(0.04, 0.02), 1e-12);
  EXPECT_NEAR(c.extentAcross(37.0, 10.0), 0.03, 1e-12);         // any turn, any direction
  EXPECT_NEAR(b.extentAcross(0.0, 0.0), 0.04, 1e-12);           // along x
  EXPECT_NEAR(b.extentAcross(90.0, 0.0), 0.02, 1e-12);          // turned a quarter
  EXPECT_NEAR(b.extentAcross(0.0, 90.0), 0.02, 1e-12);
  double lo, hi;
  t.extentRange(0.0, 0.0, &lo, &hi);                            // vertex along +x
  EXPECT_NEAR(hi, 0.03 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(lo, -0.03 / (2.0 * std::sqrt(3.0)), 1e-12);       // the opposite side, nearer the centroid
  EXPECT_EQ(ComponentType::sizeCount(Shape::BOX), 3u);
  EXPECT_EQ(ComponentType::sizeCount(Shape::TRIANGLE), 2u);
  EXPECT_DOUBLE_EQ(b.symmetry(), 180.0);
  EXPECT_DOUBLE_EQ(t.symmetry(), 120.0);
  EXPECT_DOUBLE_EQ(c.symmetry(), 0.0);
}

TEST(Config, MissingFile)
{
  try
  {
    loadComponentTypes(BAD + "/no_such_file.yaml");
    FAIL() << "a missing file was accepted";
  }
  catch (const ConfigError& e)
  {
    EXPECT_EQ(e.problem(), "file not found");
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
