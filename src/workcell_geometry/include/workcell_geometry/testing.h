// What the gtests of TLRPS and of the simulated plant share: the Alpha I, the component types and the
// default workcell from workcell_description, and a top-down pose from the real IK. The including
// test target defines DESCRIPTION_DIR (the workcell_description source folder).
#pragma once

#include <gtest/gtest.h>

#include "workcell_geometry/kinematics.h"
#include "workcell_description/config.h"

namespace workcell_geometry
{
namespace test
{
const std::string DIR = DESCRIPTION_DIR;

struct Description
{
  ArmModel arm = ArmModel::fromFile(DIR + "/urdf/alpha1.urdf");
  workcell_description::ComponentTypes types =
      workcell_description::loadComponentTypes(DIR + "/config/component_types.yaml");
  workcell_description::Workcell wc = workcell_description::loadWorkcell(DIR + "/config/workcell.yaml", types);
  Kinematics ik{ arm, Eigen::Isometry3d::Identity() };

  Description() = default;
  /** @brief The component types and the workcell of a scenario of workcell_description's config
   *  (e.g. "large" for config/scenarios/large.yaml; "" for the defaults). */
  explicit Description(const std::string& scenario)
  {
    if (scenario.empty())
      return;
    const auto s = workcell_description::loadScenario(DIR + "/config/scenarios/" + scenario + ".yaml");
    types = s.component_types;
    wc = s.workcell;
  }

  /** @brief The grasp point at (x y z), the hand down, fingers opening along `opening` degrees. */
  ArmState at(double x, double y, double z, double finger = 0.0, double opening = 90.0) const
  {
    const IkResult r = ik.topDown(x, y, z, opening, finger);
    EXPECT_TRUE(r.ok) << r.why;
    return r.state;
  }
};

}  // namespace test
}  // namespace workcell_geometry
