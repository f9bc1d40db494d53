// TLRPS's collision world, no master: queries on the world model's belief name what would be hit.
#include <gtest/gtest.h>

#include "tlrps_control/collision_world.h"
#include "tlrps_control/geometry.h"
#include <workcell_geometry/testing.h>

#include <cstdio>
#include <random>

using namespace tlrps_control;
namespace wd = workcell_description;

namespace
{
struct Fixture : workcell_geometry::test::Description
{
  WorldModel model;
  CollisionWorld world{ arm, types, wc };

  void see(const std::vector<Detection>& d)
  {
    for (int i = 0; i < 3; ++i)
      model.update(d, {});
    world.sync(model);
  }
};
}  // namespace

TEST(CollisionWorld, QueriesNameWhatWouldBeHit)
{
  Fixture f;
  f.see({ { "box", 0.22, -0.15, 0.0, 1.0 } });
  Contact c;
  EXPECT_TRUE(f.world.valid(f.at(0.22, -0.15, 0.12, 0.038), &c)) << c.link << " " << c.object;
  EXPECT_FALSE(f.world.valid(f.at(0.22, -0.15, 0.01, 0.0), &c));
  EXPECT_EQ(c.object, "box-1");
  // half open (30 mm a side): a finger comes down on the wall between compartments (26-34 mm out)
  EXPECT_FALSE(f.world.valid(f.at(0.30, 0.06, 0.025, 0.030), &c));
  EXPECT_EQ(c.object, "bin");
  ArmState bad = f.at(0.22, -0.15, 0.12, 0.038);
  bad.q[1] = 4.0;
  EXPECT_FALSE(f.world.valid(bad, &c));
  EXPECT_EQ(c.object, "joint limits");
}

// Session 13: with Bullet in metres, EPA read this pose (compartment-2-1, the fingers 35.4 mm apart
// across 120 deg, the left pad's corner 2.2 mm into the wall at y = 26 mm) as 1.2 mm clear of the wall:
// TLRPS took the grasp, and the arm stopped against the wall as the fingers closed, again and again.
TEST(CollisionWorld, AFingerCornerTwoMillimetresIntoAWallIsACollisionAndItsDepthIsRead)
{
  Fixture f;
  f.see({});
  const ArmState s = f.at(0.177585, 0.002684, 0.03151, 0.0177, 120.0);
  Contact c;
  EXPECT_FALSE(f.world.valid(s, &c));
  EXPECT_EQ(c.object, "bin");
  const auto touches = f.world.scene().contacts(s, "", 0.003);
  const auto it = touches.find({ "finger_left_link", "bin" });
  ASSERT_NE(it, touches.end());
  EXPECT_NEAR(it->second.distance, -0.0022, 0.0003) << "the nearest of the bin's walls, its depth";
  // 3 mm further from the wall (along the opening, away from it): clear
  const ArmState off = f.at(0.177585 + 0.0015, 0.002684 - 0.0026, 0.03151, 0.0177, 120.0);
  EXPECT_TRUE(f.world.valid(off, &c)) << c.link << " " << c.object;
}

TEST(CollisionWorld, AMotionIsCheckedAlongItsLengthAndStopsBeforeTheContact)
{
  Fixture f;
  f.see({ { "box", 0.22, -0.15, 0.0, 1.0 } });
  const ArmState high = f.at(0.22, -0.15, 0.12, 0.0), low = f.at(0.22, -0.15, 0.0, 0.0);
  Contact c;
  ArmState last;
  EXPECT_FALSE(f.world.motionValid(high, low, 0.01, &c, &last));
  EXPECT_EQ(c.object, "box-1");
  EXPECT_TRUE(f.world.valid(last));
  const double tool_z = f.ik.tool(last).translation().z();
  EXPECT_GT(tool_z, 0.04);   // stopped above the box's top (40 mm) ...
  EXPECT_LT(tool_z, 0.07);   // ... near it
  EXPECT_TRUE(f.world.motionValid(high, f.at(0.10, 0.22, 0.12, 0.0), 0.01, &c)) << c.link << " " << c.object;
}

// Session 24: checked at 0.01 rad a joint, a motion's states lie up to 7 mm apart at the fingers, and a
// finger clipped a wall's edge between two states found free (busy, 140 x: "finger_right_link would
// hit bin", the arm stopped at contact with the bin, an unseen obstacle marked on the wall, then ten
// UNREACHABLE_LOCATIONs). With a check step, a motion found free is free at every state along it by the
// arm's own controller (0.2 mm), and a re-check from anywhere along it finds it free again.
TEST(CollisionWorld, AMotionFoundFreeTouchesNothingBetweenItsStatesAndARecheckAgrees)
{
  Fixture f;
  f.see({});
  CollisionWorld stepped{ f.arm, f.types, f.wc, -0.001, 0.0004 };
  stepped.sync(f.model);
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int coarse_missed = 0, found_free = 0, tried = 0;
  for (int i = 0; i < 1000; ++i)
  {
    // from over one compartment to over another, the finger tips near the walls' top, the fingers open
    const double x = 0.18 + 0.12 * u(rng), y = -0.09 + 0.18 * u(rng), z = 0.028 + 0.014 * u(rng);
    const double finger = 0.012 + 0.012 * u(rng), deg = 180.0 * u(rng);
    const IkResult ra = f.ik.topDown(x, y, z, deg, finger);
    const IkResult rb = f.ik.topDown(0.18 + 0.12 * u(rng), -0.09 + 0.18 * u(rng), 0.040 + 0.02 * u(rng),
                                     180.0 * u(rng), finger);
    if (!ra.ok || !rb.ok || !f.world.valid(ra.state) || !f.world.valid(rb.state))
      continue;
    ++tried;
    // every 1/4000 of the way, as the arm's controller would meet it (0.2 mm deep)
    bool touches = false;
    for (int k = 0; k <= 4000 && !touches; ++k)
    {
      ArmState s = ra.state;
      for (std::size_t j = 0; j < s.q.size(); ++j)
        s.q[j] += (rb.state.q[j] - ra.state.q[j]) * k / 4000.0;
      touches = !f.world.valid(s);
    }
    if (touches && f.world.motionValid(ra.state, rb.state, 0.01))
      ++coarse_missed;
    if (!stepped.motionValid(ra.state, rb.state, 0.01))
      continue;
    ++found_free;
    EXPECT_FALSE(touches) << "a motion found free touches the bin at x " << x << " y " << y << " z " << z;
    ArmState from = ra.state;
    const double t = u(rng);
    for (std::size_t j = 0; j < from.q.size(); ++j)
      from.q[j] += (rb.state.q[j] - ra.state.q[j]) * t;
    EXPECT_TRUE(stepped.motionValid(from, rb.state, 0.01, nullptr, nullptr, "", true))
        << "a re-check from " << t << " of the way stops a motion the plan found free";
  }
  std::printf("%d motions, %d free at the coarse states only, %d found free\n", tried, coarse_missed, found_free);
  EXPECT_GT(tried, 100);
  EXPECT_GT(coarse_missed, 0) << "no motion here that 0.01 rad a joint finds free but touches: the test shows nothing";
  EXPECT_GT(found_free, 20);
}

TEST(CollisionWorld, SyncFollowsTheWorldModelAndTheHeldObjectCounts)
{
  Fixture f;
  f.see({ { "cylinder", 0.10, 0.22, 0.0, 1.0 } });
  const ArmState grasp = f.at(0.10, 0.22, 0.025, 0.015);
  EXPECT_TRUE(f.world.valid(grasp, nullptr, "cylinder-1"));
  // the cylinder is picked up: carried across the bin with the finger tips (24 mm) above the walls
  // (20 mm) but the cylinder's bottom (17 mm) below them, it is the cylinder that hits
  f.model.setHeld("cylinder-1");
  f.world.sync(f.model);
  const Eigen::Isometry3d hand = f.world.scene().linkPoses(grasp).at("hand_link");
  Eigen::Isometry3d obj = Eigen::Isometry3d::Identity();
  obj.translation() = Eigen::Vector3d(0.10, 0.22, 0.02);
  f.world.attach("cylinder-1", hand.inverse() * obj);
  Contact c;
  EXPECT_FALSE(f.world.valid(f.at(0.21, 0.03, 0.042, 0.015), &c));
  EXPECT_EQ(c.link, "cylinder-1");
  EXPECT_EQ(c.object, "bin");
  // gone from the model: gone from the world
  f.model.setHeld("");
  f.world.attach("");
  for (int i = 0; i < WorldModelParams().delete_frames; ++i)
    f.model.update({}, {});
  f.world.sync(f.model);
  Contact free;
  EXPECT_TRUE(f.world.valid(f.at(0.10, 0.22, 0.02, 0.0), &free)) << free.link << " " << free.object;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// A part the world model has seen put on another (WorldObject::under) rests on it, whatever the order
// of their ids: the one below on the table, the one on top on it (a box square over a cylinder as wide,
// near its axis: Bullet's cast alone put it a centimetre inside)
TEST(CollisionWorld, APartOnAnotherRestsOnIt)
{
  Fixture f;
  WorldModelParams p;
  for (int i = 0; i < 3; ++i)
    f.model.update({ { "cylinder", 0.10, -0.15, 0.0, 1.0 } }, {});
  for (int i = 0; i < p.stack_frames + p.add_frames; ++i)
    f.model.update({ { "box", 0.102, -0.15, 0.0, 1.0 } }, {});
  ASSERT_NE(f.model.find("box-1"), nullptr);
  ASSERT_EQ(f.model.find("box-1")->under, "cylinder-1");
  f.world.sync(f.model);
  Eigen::Isometry3d box, cyl;
  ASSERT_TRUE(f.world.scene().objectPose("box-1", &box));
  ASSERT_TRUE(f.world.scene().objectPose("cylinder-1", &cyl));
  EXPECT_NEAR(cyl.translation().z(), 0.02, 1e-3);
  EXPECT_NEAR(box.translation().z(), 0.06, 2e-3);
  f.world.sync(f.model);   // and again: the same
  ASSERT_TRUE(f.world.scene().objectPose("box-1", &box));
  EXPECT_NEAR(box.translation().z(), 0.06, 2e-3);
}

// What the arm ran into and nobody sees: an obstacle for the arm until its time is up; the world
// model's objects do not come to rest on it
TEST(CollisionWorld, AnUnseenObstacleStopsTheArmUntilItsTimeIsUp)
{
  Fixture f;
  f.see({ { "cylinder", 0.22, -0.15, 0.0, 1.0 } });
  const ArmState over = f.at(0.22, -0.15, 0.05, 0.038);   // the open hand round the cylinder's top
  Contact c;
  ASSERT_TRUE(f.world.valid(over, &c)) << c.link << " " << c.object;
  const std::string id = f.world.markUnseen(0.22, -0.15, 0.025, 0.08, 100.0);
  EXPECT_EQ(id, "unseen-1");
  EXPECT_TRUE(f.world.unseen(id));
  EXPECT_FALSE(f.world.valid(over, &c));
  EXPECT_EQ(c.object, "unseen-1");
  f.model.update({ { "cylinder", 0.221, -0.15, 0.0, 1.0 } }, {});
  f.world.sync(f.model);
  Eigen::Isometry3d cyl;
  ASSERT_TRUE(f.world.scene().objectPose("cylinder-1", &cyl));
  EXPECT_NEAR(cyl.translation().z(), 0.02, 1e-3) << "on the table, not on the obstacle";
  f.world.expireUnseen(99.0);
  EXPECT_EQ(f.world.unseenCount(), 1u);
  f.world.expireUnseen(100.0);
  EXPECT_EQ(f.world.unseenCount(), 0u);
  EXPECT_TRUE(f.world.valid(over, &c)) << c.link << " " << c.object;
}

// The arm ran into what the model did not have yet (a spare put down where the arm was going, seen
// only after: default, seed 1, 130 x): once the model has an object there, the mark is explained and
// goes, and the object can be grasped. One the model had beside the mark when it was made does not
// explain it (the part on the hidden one, the part the fingers went down beside)
TEST(CollisionWorld, AnUnseenObstacleGoesWhenTheCameraComesToSeeWhatItWas)
{
  Fixture f;
  f.see({ { "cylinder", 0.10, -0.15, 0.0, 1.0 } });
  const std::string beside = f.world.markUnseen(0.12, -0.15, 0.025, 0.08, 100.0);
  const std::string spare = f.world.markUnseen(0.05, 0.195, 0.025, 0.06, 100.0);
  EXPECT_EQ(f.world.unseenCount(), 2u);
  f.see({ { "cylinder", 0.10, -0.15, 0.0, 1.0 } });   // nothing new: both stay
  EXPECT_EQ(f.world.unseenCount(), 2u);
  f.see({ { "cylinder", 0.101, -0.15, 0.0, 1.0 }, { "box", 0.052, 0.195, 0.0, 1.0 } });
  EXPECT_TRUE(f.world.unseen(beside));
  EXPECT_FALSE(f.world.unseen(spare)) << "explained by the box now seen there";
  ASSERT_NE(f.model.find("box-1"), nullptr);
  Contact c;
  EXPECT_TRUE(f.world.valid(f.at(0.052, 0.195, 0.10, 0.0), &c)) << c.link << " " << c.object;
}

// The arm stopped at contact where the check finds nothing (a touch shallower than its tolerance, a
// shape a little off): the object right there is named, not taken for something the camera missed
TEST(CollisionWorld, TheObjectATouchingArmStoppedAtIsNamed)
{
  Fixture f;
  f.see({ { "cylinder", 0.22, -0.15, 0.0, 1.0 } });
  Contact c;
  // the hand round the cylinder (15 mm in radius), each finger 19 mm out: nothing within 3 mm
  const ArmState open = f.at(0.22, -0.15, 0.03, 0.019);
  ASSERT_TRUE(f.world.valid(open, &c)) << c.link << " " << c.object;
  EXPECT_EQ(f.world.nearestObject(open, 0.003, {}), "");
  // 15.5 mm out: a finger half a millimetre from it; the check passes, the cylinder is named
  const ArmState near = f.at(0.22, -0.15, 0.03, 0.0155);
  ASSERT_TRUE(f.world.valid(near, &c)) << c.link << " " << c.object;
  EXPECT_EQ(f.world.nearestObject(near, 0.003, {}), "cylinder-1");
  EXPECT_EQ(f.world.nearestObject(near, 0.003, { "cylinder-1" }), "") << "left out when asked";
  EXPECT_EQ(f.world.nearestObject(near, 0.0002, {}), "") << "beyond the reach asked";
  // an unseen obstacle as near is no object of the world model's
  f.world.markUnseen(0.30, -0.15, 0.015, 0.04, 100.0);
  const ArmState by_unseen = f.at(0.30, -0.15, 0.03, 0.015);
  ASSERT_TRUE(f.world.valid(by_unseen, &c)) << c.link << " " << c.object;
  EXPECT_EQ(f.world.nearestObject(by_unseen, 0.003, {}), "");
}
