// camera_sim's core, no master: when a scene is the same picture again, and how a held object is
// carried with the tool from the ground truth's instant to the picture's.
#include <gtest/gtest.h>

#include <cmath>

#include "workcell_sim/camera_scene.h"
#include <workcell_geometry/testing.h>

using namespace workcell_sim;
using workcell_geometry::ArmState;

namespace
{
using World = workcell_geometry::test::Description;

CameraScene scene(const ArmState& arm)
{
  CameraScene s;
  s.objects = { SeenObject{ "box-1", "box", 0.18, -0.06, 0.02, 0.0, false },
                SeenObject{ "cylinder-1", "cylinder", 0.10, 0.21, 0.025, 20.0, false } };
  s.has_arm = true;
  s.arm = arm;
  return s;
}

double angleDiff(double a, double b)
{
  return std::remainder(a - b, 360.0);
}
}  // namespace

TEST(CameraScene, TheSameTruthAndArmAreTheSamePictureAndAnyChangeIsNot)
{
  const World w;
  const ArmState arm = w.at(0.24, 0.0, 0.10, 0.02);
  const CameraScene a = scene(arm);
  EXPECT_TRUE(sameScene(a, a));
  EXPECT_TRUE(sameScene(a, scene(arm)));

  CameraScene moved = a;
  moved.objects[1].x += 1e-9;  // exactly: a picture of a scene that moved at all is drawn again
  EXPECT_FALSE(sameScene(a, moved));
  CameraScene turned = a;
  turned.objects[0].theta = 0.5;
  EXPECT_FALSE(sameScene(a, turned));
  CameraScene picked = a;
  picked.objects[0].held = true;
  EXPECT_FALSE(sameScene(a, picked));
  CameraScene renamed = a;
  renamed.objects[0].id = "box-2";
  EXPECT_FALSE(sameScene(a, renamed));
  CameraScene gone = a;
  gone.objects.pop_back();
  EXPECT_FALSE(sameScene(a, gone));
  CameraScene reordered = a;
  std::swap(reordered.objects[0], reordered.objects[1]);
  EXPECT_FALSE(sameScene(a, reordered)) << "the order is the ground truth's: another order is another message";

  CameraScene fingers = a;
  fingers.arm.finger += 0.001;
  EXPECT_FALSE(sameScene(a, fingers));
  CameraScene joint = a;
  joint.arm.q[2] += 1e-6;
  EXPECT_FALSE(sameScene(a, joint));
  CameraScene no_arm = a;
  no_arm.has_arm = false;
  EXPECT_FALSE(sameScene(no_arm, no_arm)) << "without a joint state the arm may come into view any moment";
  EXPECT_FALSE(sameScene(a, no_arm));
}

TEST(CameraScene, AHeldObjectMovesRigidlyWithTheToolAndTurnsWithTheWrist)
{
  const World w;
  const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // the test description's arm base
  const ArmState then = w.at(0.20, 0.0, 0.05, 0.02, 90.0);
  const ArmState now = w.at(0.25, 0.05, 0.10, 0.02, 120.0);
  const auto tool_then = w.arm.forward(then).at("tool_link"), tool_now = w.arm.forward(now).at("tool_link");

  // an object held 1 cm below and 3 mm to the side of the tool point, yawed 30 degrees
  const Eigen::Vector3d offset(0.01, 0.003, 0.0);  // in the tool frame (x along the fingers, down)
  const Eigen::Vector3d p = tool_then * offset;
  const SeenObject o{ "box-1", "box", p.x(), p.y(), p.z(), 30.0, true };
  const SeenObject c = carried(o, toolMotion(w.arm, base, then, now));
  const Eigen::Vector3d expected = tool_now * offset;
  EXPECT_NEAR(c.x, expected.x(), 1e-9);
  EXPECT_NEAR(c.y, expected.y(), 1e-9);
  EXPECT_NEAR(c.z, expected.z(), 1e-9);
  // the hand pointing down, the object turns as the fingers' opening direction does
  const double turn = std::atan2(tool_now.linear()(1, 1), tool_now.linear()(0, 1)) -
                      std::atan2(tool_then.linear()(1, 1), tool_then.linear()(0, 1));
  EXPECT_NEAR(angleDiff(c.theta, 30.0 + turn * 180.0 / M_PI), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(angleDiff(c.theta, 30.0)), 30.0, 1e-6) << "the opening turned by 30 degrees";
  EXPECT_EQ(c.id, "box-1");
  EXPECT_TRUE(c.held);

  // the arm base elsewhere on the table: the same motion, seen from the table
  Eigen::Isometry3d shifted = Eigen::Isometry3d::Identity();
  shifted.translation() = Eigen::Vector3d(0.1, -0.2, 0.0);
  shifted.linear() = Eigen::AngleAxisd(M_PI / 2.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d q = shifted * p;
  const SeenObject o2{ "box-1", "box", q.x(), q.y(), q.z(), 30.0 + 90.0, true };
  const SeenObject c2 = carried(o2, toolMotion(w.arm, shifted, then, now));
  const Eigen::Vector3d expected2 = shifted * expected;
  EXPECT_NEAR(c2.x, expected2.x(), 1e-9);
  EXPECT_NEAR(c2.y, expected2.y(), 1e-9);
  EXPECT_NEAR(angleDiff(c2.theta, c.theta + 90.0), 0.0, 1e-6);
}

TEST(CameraScene, OnlyHeldObjectsAreCarriedAndOnlyWhenBothInstantsHaveAnArm)
{
  const World w;
  const Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  const ArmState then = w.at(0.20, 0.0, 0.05, 0.02);
  const ArmState now = w.at(0.20, 0.0, 0.15, 0.02);  // straight up 10 cm
  std::vector<SeenObject> truth = scene(then).objects;
  truth.push_back(SeenObject{ "triangle-1", "triangle", 0.20, 0.0, 0.04, 10.0, true });

  const CameraScene s = sceneAt(truth, w.arm, base, &then, &now);
  ASSERT_EQ(s.objects.size(), 3u);
  EXPECT_TRUE(s.has_arm);
  EXPECT_EQ(s.arm.q, now.q);
  EXPECT_EQ(s.objects[0].x, truth[0].x);
  EXPECT_EQ(s.objects[1].theta, truth[1].theta);
  EXPECT_NEAR(s.objects[2].z, 0.14, 1e-9) << "lifted with the hand";
  EXPECT_NEAR(s.objects[2].x, 0.20, 1e-9);
  EXPECT_NEAR(angleDiff(s.objects[2].theta, 10.0), 0.0, 1e-6);

  // no joint state at the ground truth's instant, or none at all: nothing to carry by
  EXPECT_EQ(sceneAt(truth, w.arm, base, nullptr, &now).objects[2].z, 0.04);
  const CameraScene blind = sceneAt(truth, w.arm, base, &then, nullptr);
  EXPECT_FALSE(blind.has_arm);
  EXPECT_EQ(blind.objects[2].z, 0.04);
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
