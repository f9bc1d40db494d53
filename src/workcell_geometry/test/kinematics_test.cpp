// Kinematics of grasps from above, no master: FK/IK round trip over the workspace; unreachable refused.
#include <gtest/gtest.h>

#include <cmath>

#include "workcell_geometry/kinematics.h"
#include "workcell_geometry/testing.h"

using namespace workcell_geometry;
namespace wd = workcell_description;

namespace
{
struct Fixture : test::Description
{
};

double openingOf(const Kinematics& k, const ArmState& s)
{
  const Eigen::Vector3d across = k.tool(s).linear().col(1);
  return std::atan2(across.y(), across.x()) * 180.0 / M_PI;
}

double mod180(double a)
{
  a = std::fmod(a, 180.0);
  return a < 0 ? a + 180.0 : a;
}
}  // namespace

TEST(Kinematics, RoundTripOverTheWorkspace)
{
  Fixture f;
  int solved = 0;
  for (double r = 0.12; r <= 0.34 + 1e-9; r += 0.02)
    for (double a = -80.0; a <= 80.0; a += 20.0)
      for (double z : { 0.02, 0.05, 0.10 })
        for (double opening : { 0.0, 35.0, 120.0 })
        {
          const double x = r * std::cos(a * M_PI / 180.0), y = r * std::sin(a * M_PI / 180.0);
          const IkResult res = f.ik.topDown(x, y, z, opening);
          ASSERT_TRUE(res.ok) << res.why << " at r " << r << " angle " << a << " z " << z;
          const Eigen::Isometry3d t = f.ik.tool(res.state);
          EXPECT_NEAR((t.translation() - Eigen::Vector3d(x, y, z)).norm(), 0.0, 1e-9);
          EXPECT_NEAR(t.linear().col(0).z(), -1.0, 1e-9);  // the hand points down
          const double diff = std::abs(mod180(openingOf(f.ik, res.state)) - mod180(opening));
          EXPECT_NEAR(std::min(diff, 180.0 - diff), 0.0, 1e-6);
          EXPECT_TRUE(f.arm.withinLimits(res.state));
          ++solved;
        }
  EXPECT_EQ(solved, 12 * 9 * 3 * 3);
}

TEST(Kinematics, UnreachableTargetsAreRefusedWithAReason)
{
  Fixture f;
  const IkResult far = f.ik.topDown(0.50, 0.0, 0.02, 0.0);
  EXPECT_FALSE(far.ok);
  EXPECT_NE(far.why.find("out of reach"), std::string::npos) << far.why;
  // (a point next to the base axis is kinematically reachable with the elbow folded: it is the
  // collision check, not IK, that refuses it, since the hand would pass through the base)
  EXPECT_FALSE(f.ik.topDown(-0.25, 0.0, 0.02, 0.0).ok);         // behind: the base turns only +-90 deg
  EXPECT_FALSE(f.ik.topDown(0.25, 0.0, NAN, 0.0).ok);
  EXPECT_EQ(f.ik.topDown(0.25, 0.0, NAN, 0.0).why, "the target is not finite");
}

TEST(Kinematics, EveryCompartmentAndAreaOfTheWorkcellIsReachable)
{
  // the workcell file's reach band must agree with the arm: every corner of every compartment and
  // area can be grasped at the heights pick and place use
  Fixture f;
  std::vector<std::pair<double, double>> points;
  for (const auto& c : f.wc.compartments)
    for (double dx : { -f.wc.size_x / 2, f.wc.size_x / 2 })
      for (double dy : { -f.wc.size_y / 2, f.wc.size_y / 2 })
        points.emplace_back(c.x + dx, c.y + dy);
  for (const auto& kv : f.wc.areas)
    for (const auto& p : kv.second.corners())
      points.push_back(p);
  for (const auto& p : points)
    for (double z : { 0.025, 0.12 })
    {
      const IkResult res = f.ik.topDown(p.first, p.second, z, 0.0);
      EXPECT_TRUE(res.ok) << res.why;
    }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
