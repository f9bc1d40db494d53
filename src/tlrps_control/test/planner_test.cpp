// The planner, no master: direct paths, paths around obstacles valid at a fine resolution and within
// the limits, timing within the velocity limits, and refusals that say why.
#include <gtest/gtest.h>

#include <cmath>

#include "tlrps_control/geometry.h"
#include <workcell_geometry/testing.h>
#include "tlrps_control/planner.h"

using namespace tlrps_control;
namespace wd = workcell_description;

namespace
{
struct Fixture : workcell_geometry::test::Description
{
  WorldModel model;
  CollisionWorld world{ arm, types, wc };
  Planner planner{ world, arm };  // OMPL after the direct path: no kinematics, no up, over and down
  Planner lifting{ world, arm, PlannerParams(), &ik };

  double highest(const Plan& p) const
  {
    double z = -1.0;
    for (const auto& s : p.waypoints)
      z = std::max(z, ik.tool(s).translation().z());
    return z;
  }

  void see(const std::vector<Detection>& d)
  {
    for (int i = 0; i < 3; ++i)
      model.update(d, {});
    world.sync(model);
  }
};

void expectValid(Fixture& f, const Plan& p)
{
  ASSERT_TRUE(p.ok) << p.why;
  ASSERT_EQ(p.waypoints.size(), p.times.size());
  for (std::size_t i = 1; i < p.waypoints.size(); ++i)
  {
    // at a resolution five times finer than the planner's
    Contact c;
    EXPECT_TRUE(f.world.motionValid(p.waypoints[i - 1], p.waypoints[i], 0.002, &c)) << c.link << " " << c.object;
    EXPECT_TRUE(f.arm.withinLimits(p.waypoints[i]));
    for (std::size_t j = 0; j < 5; ++j)
    {
      const double speed = std::abs(p.waypoints[i].q[j] - p.waypoints[i - 1].q[j]) / (p.times[i] - p.times[i - 1] + 1e-12);
      EXPECT_LE(speed, f.arm.axes()[j].velocity + 1e-6);
    }
  }
}
}  // namespace

TEST(Planner, AFreeStraightPathIsTakenDirectly)
{
  Fixture f;
  const Plan p = f.planner.plan(f.at(0.22, -0.15, 0.12), f.at(0.10, 0.22, 0.12));
  expectValid(f, p);
  EXPECT_TRUE(p.direct);
  EXPECT_EQ(p.waypoints.size(), 2u);
}

TEST(Planner, GoesAroundAnObstacleInTheWay)
{
  Fixture f;
  // a row of boxes between two low poses over the table
  f.see({ { "box", 0.16, 0.10, 0.0, 1.0 }, { "box", 0.12, 0.14, 0.0, 1.0 }, { "box", 0.14, 0.12, 0.0, 1.0 } });
  const ArmState a = f.at(0.10, 0.22, 0.03), b = f.at(0.25, -0.17, 0.03);
  ASSERT_FALSE(f.world.motionValid(a, b, 0.01));
  const Plan p = f.planner.plan(a, b);
  expectValid(f, p);
  EXPECT_FALSE(p.direct);
}

TEST(Planner, FromInsideOneCompartmentIntoAnotherGoesUpOverAndDown)
{
  Fixture f;
  const auto& a = *f.wc.compartment("compartment-1-1");
  const auto& b = *f.wc.compartment("compartment-3-3");
  const ArmState s0 = f.at(a.x, a.y, 0.025, 0.016, 0.0), s1 = f.at(b.x, b.y, 0.025, 0.016, 90.0);
  ASSERT_FALSE(f.world.motionValid(s0, s1, 0.01)) << "the straight path goes through the bin's walls";
  const Plan p = f.lifting.plan(s0, s1);
  expectValid(f, p);
  EXPECT_FALSE(p.direct);
  EXPECT_TRUE(p.transit);
  EXPECT_NEAR(f.highest(p), 0.10, 1e-6) << "the lowest transit height that is free";
  // straight up out of the first compartment and straight down into the second
  const Eigen::Vector3d first = f.ik.tool(p.waypoints[1]).translation(), last = f.ik.tool(p.waypoints[p.waypoints.size() - 2]).translation();
  EXPECT_NEAR(first.x(), a.x, 1e-6);
  EXPECT_NEAR(first.y(), a.y, 1e-6);
  EXPECT_NEAR(last.x(), b.x, 1e-6);
  EXPECT_NEAR(last.y(), b.y, 1e-6);
}

TEST(Planner, WhereUpOverAndDownIsBlockedOmplFindsTheWay)
{
  Fixture f;
  // the detour of GoesAroundAnObstacleInTheWay, with the transit heights too low to clear the boxes
  f.see({ { "box", 0.16, 0.10, 0.0, 1.0 }, { "box", 0.12, 0.14, 0.0, 1.0 }, { "box", 0.14, 0.12, 0.0, 1.0 } });
  PlannerParams low;
  low.transit_heights = { 0.035 };
  Planner planner(f.world, f.arm, low, &f.ik);
  const Plan p = planner.plan(f.at(0.10, 0.22, 0.03), f.at(0.25, -0.17, 0.03));
  expectValid(f, p);
  EXPECT_FALSE(p.direct);
  EXPECT_FALSE(p.transit);
  // with its heights, over the boxes
  const Plan q = f.lifting.plan(f.at(0.10, 0.22, 0.03), f.at(0.25, -0.17, 0.03));
  expectValid(f, q);
  EXPECT_TRUE(q.transit);
  EXPECT_GE(f.highest(q), 0.10 - 1e-6);
}

TEST(Planner, RefusesAGoalInContactAndSaysWith)
{
  Fixture f;
  f.see({ { "box", 0.22, -0.15, 0.0, 1.0 } });
  const Plan p = f.planner.plan(f.at(0.10, 0.22, 0.12), f.at(0.22, -0.15, 0.02));
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.contact.object, "box-1");
  EXPECT_NE(p.why.find("goal"), std::string::npos) << p.why;
  EXPECT_EQ(p.failure, Plan::GOAL_IN_CONTACT);
}

TEST(Planner, SaysTypedWhyTheStartIsInContact)
{
  Fixture f;
  f.see({ { "box", 0.22, -0.15, 0.0, 1.0 } });
  const Plan p = f.planner.plan(f.at(0.22, -0.15, 0.02), f.at(0.10, 0.22, 0.12));
  EXPECT_FALSE(p.ok);
  EXPECT_EQ(p.failure, Plan::START_IN_CONTACT);
}

TEST(Planner, KnowsItsPlannersByNameAndRefusesOthers)
{
  EXPECT_EQ(plannerNames(), (std::vector<std::string>{ "RRTConnect", "RRT", "PRM" }));
  Fixture f;
  // the row of boxes of GoesAroundAnObstacleInTheWay: each planner must find its way around them
  f.see({ { "box", 0.16, 0.10, 0.0, 1.0 }, { "box", 0.12, 0.14, 0.0, 1.0 }, { "box", 0.14, 0.12, 0.0, 1.0 } });
  for (const auto& name : plannerNames())
  {
    PlannerParams p;
    p.planner = name;
    Planner planner(f.world, f.arm, p);
    const Plan plan = planner.plan(f.at(0.10, 0.22, 0.03), f.at(0.25, -0.17, 0.03));
    EXPECT_TRUE(plan.ok) << name << ": " << plan.why;
    EXPECT_FALSE(plan.direct) << name;
  }
  PlannerParams bad;
  bad.planner = "rrtconnect";
  try
  {
    Planner planner(f.world, f.arm, bad);
    FAIL() << "an unknown planner name was taken";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("unknown planner 'rrtconnect': use one of RRTConnect, RRT, PRM"),
              std::string::npos)
        << e.what();
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
