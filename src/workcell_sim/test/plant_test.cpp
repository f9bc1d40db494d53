// The plant core, no master: grasping by the force switch, resting, installation, stopping at contact.
#include <gtest/gtest.h>

#include <cmath>

#include "workcell_sim/lockstep.h"
#include "workcell_sim/plant.h"
#include <workcell_geometry/testing.h>

using namespace workcell_sim;
namespace wd = workcell_description;

namespace
{
using World = workcell_geometry::test::Description;

// Grasp from above with the hand pointing down, the fingers opening across the radial direction, as
// the tests were written for (roll 0): the real IK, asked for the tangential opening.
ArmState topDown(double x, double y, double z, double roll = 0.0, double finger = 0.038)
{
  static const World w;
  const double tangential = std::atan2(y, x) * 180.0 / M_PI + 90.0 - roll * 180.0 / M_PI;
  return w.at(x, y, z, finger, tangential);
}

void run(Plant& p, double seconds, double dt = 0.005)
{
  for (double t = 0.0; t < seconds; t += dt)
    p.step(dt);
}

void moveTo(Plant& p, const ArmState& s, double seconds = 6.0)
{
  p.followTrajectory({ TrajectoryPoint{ s.q, 0.0 } });
  run(p, seconds);
}

// Along a straight line of the tool point, hand down, fingers as they are: waypoints 1 mm apart.
void moveLine(Plant& p, const Eigen::Vector3d& from, const Eigen::Vector3d& to)
{
  std::vector<TrajectoryPoint> pts;
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / 0.001)));
  for (int i = 1; i <= n; ++i)
  {
    const Eigen::Vector3d x = from + (to - from) * (static_cast<double>(i) / n);
    pts.push_back(TrajectoryPoint{ topDown(x.x(), x.y(), x.z(), 0.0, p.arm().finger).q, 0.0 });
  }
  p.followTrajectory(pts);
  run(p, 8.0);
}

// Up to a safe height over the current grasp point, across at that height, then down to (x y z).
void approach(Plant& p, double x, double y, double z)
{
  const Eigen::Vector3d tool = p.linkPoses(p.arm()).at("tool_link").translation();
  moveTo(p, topDown(tool.x(), tool.y(), 0.12, 0.0, p.arm().finger));
  moveTo(p, topDown(x, y, 0.12, 0.0, p.arm().finger));
  moveTo(p, topDown(x, y, z, 0.0, p.arm().finger));
}
}  // namespace

TEST(ArmModel, ForwardKinematicsMatchesTheUrdf)
{
  World w;
  ASSERT_EQ(w.arm.axes().size(), 5u);
  const LinkPoses poses = w.arm.forward(ArmState());
  EXPECT_NEAR(poses.at("tool_link").translation().x(), 0.43425, 1e-9);
  EXPECT_NEAR(poses.at("tool_link").translation().z(), 0.195, 1e-9);
  const ArmState s = topDown(0.24, 0.0, 0.02);
  const LinkPoses down = w.arm.forward(s);
  EXPECT_NEAR(down.at("tool_link").translation().x(), 0.24, 1e-9);
  EXPECT_NEAR(down.at("tool_link").translation().z(), 0.02, 1e-9);
  EXPECT_NEAR(down.at("hand_link").linear().col(0).z(), -1.0, 1e-9);
  EXPECT_TRUE(w.arm.withinLimits(s));
  ArmState bad = s;
  bad.q[1] = 3.0;
  EXPECT_FALSE(w.arm.withinLimits(bad));
}

TEST(Plant, ObjectsRestOnTheTableAndInstallOnlyWhenAccepted)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string spare = p.addObject("cylinder", 0.05, 0.21, 0.0);
  EXPECT_EQ(spare, "cylinder-1");
  EXPECT_NEAR(p.objects().at(spare).position.z(), 0.02, 1e-3);
  EXPECT_TRUE(p.objects().at(spare).compartment.empty());
  const auto* c11 = w.wc.compartment("compartment-1-1");  // accepts cylinder
  const auto* c13 = w.wc.compartment("compartment-1-3");  // accepts box only
  run(p, 1.0);
  const std::string in = p.addObject("cylinder", c11->x, c11->y, 0.0);
  EXPECT_EQ(p.objects().at(in).compartment, "compartment-1-1");
  EXPECT_NEAR(p.objects().at(in).installed_at, 1.0, 0.01);
  const std::string wrong = p.addObject("cylinder", c13->x, c13->y, 0.0);
  EXPECT_TRUE(p.objects().at(wrong).compartment.empty());
  // a second component dropped on the first rests on top of it and is not installed
  const std::string stacked = p.addObject("cylinder", c11->x, c11->y, 0.0);
  EXPECT_NEAR(p.objects().at(stacked).position.z(), 0.06, 2e-3);
  EXPECT_TRUE(p.objects().at(stacked).compartment.empty());
  const auto health = p.health();
  EXPECT_EQ(health[0].first, "compartment-1-1");
  EXPECT_TRUE(health[0].second);
  p.breakObject(in);
  EXPECT_FALSE(p.health()[0].second);
}

// A part a person puts down on another: centred, it stays on top of it; on its edge (its centre beyond
// the other's top) it slides off beside it, onto the table, outwards
TEST(Plant, APartPutOnTheEdgeOfAnotherSlidesOff)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string low = p.addObject("cylinder", 0.10, -0.15, 0.0);
  const std::string on = p.addObject("box", 0.105, -0.15, 0.0);   // 5 mm off: over the cylinder's top
  EXPECT_NEAR(p.objects().at(on).position.z(), 0.04 + 0.02, 2e-3);
  const std::string edge = p.addObject("triangle", 0.10, -0.128, 0.0);   // 22 mm off: beyond its 15 mm radius
  const PlantObject& t = p.objects().at(edge);
  EXPECT_NEAR(t.position.z(), 0.02, 1e-3) << "slid off onto the table";
  EXPECT_GT(t.position.y(), -0.128) << "outwards";
  EXPECT_NEAR(t.position.x(), 0.10, 3e-3);
  EXPECT_FALSE(p.inCollision(p.arm()));
  // a move does the same: the box moved to the cylinder's edge slides off; moved back on, it stays
  p.moveObject(on, 0.10, -0.172, 0.0);
  EXPECT_NEAR(p.objects().at(on).position.z(), 0.02, 1e-3);
  EXPECT_LT(p.objects().at(on).position.y(), -0.172);
  p.moveObject(on, 0.10, -0.15, 0.0);
  EXPECT_NEAR(p.objects().at(on).position.z(), 0.06, 2e-3);
  EXPECT_NEAR(p.objects().at(low).position.z(), 0.02, 1e-3);
}

TEST(Plant, RequestsAreCheckedAndChangeNothing)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  EXPECT_THROW(p.addObject("sphere", 0.1, 0.2, 0.0), PlantError);
  EXPECT_THROW(p.addObject("box", 5.0, 0.2, 0.0), PlantError);
  EXPECT_THROW(p.addObject("box", NAN, 0.2, 0.0), PlantError);
  EXPECT_THROW(p.removeObject("box-7"), PlantError);
  EXPECT_THROW(p.breakObject("box-7"), PlantError);
  EXPECT_TRUE(p.objects().empty());
  EXPECT_THROW(p.followTrajectory({}), PlantError);
  EXPECT_THROW(p.followTrajectory({ TrajectoryPoint{ { 0.0, 0.0, 0.0 }, 1.0 } }), PlantError);
  EXPECT_THROW(p.followTrajectory({ TrajectoryPoint{ { 0.0, 5.0, 0.0, 0.0, 0.0 }, 1.0 } }), PlantError);
  EXPECT_FALSE(p.moving());
}

TEST(Plant, GraspSucceedsOnlyWithTheObjectBetweenTheFingers)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string obj = p.addObject("cylinder", 0.10, 0.22, 0.0);
  // beside the object: the force switch stays open
  moveTo(p, topDown(0.24, 0.0, 0.12));
  approach(p, 0.10, 0.22 + 0.06, 0.02);
  EXPECT_FALSE(p.moving());
  EXPECT_TRUE(p.stoppedBy().empty()) << p.stoppedBy().link << " hit " << p.stoppedBy().object;
  p.setGripper(0.0);
  run(p, 3.0);
  EXPECT_FALSE(p.forceSwitch());
  EXPECT_NEAR(p.arm().finger, 0.0, 1e-9);
  // over it, fingers open, at mid height: the switch closes and the object comes along
  p.setGripper(0.076);
  run(p, 3.0);
  // the palm is 18 mm above the grasp point: for a 40 mm component the grasp point is at 25 mm
  approach(p, 0.10, 0.22, 0.025);
  ASSERT_TRUE(p.stoppedBy().empty()) << p.stoppedBy().link << " hit " << p.stoppedBy().object;
  p.setGripper(0.0);
  run(p, 3.0);
  EXPECT_TRUE(p.forceSwitch());
  EXPECT_EQ(p.held(), obj);
  EXPECT_NEAR(p.arm().finger, 0.015, 1e-6);
  moveTo(p, topDown(0.10, 0.22, 0.08));
  // it rose as far as the hand did: grasped 5 mm below the grasp point, it stays 5 mm below it
  EXPECT_NEAR(p.objects().at(obj).position.z(), 0.02 + (0.08 - 0.025), 1e-3);
  EXPECT_TRUE(p.objects().at(obj).held);
}

TEST(Plant, ReleasedObjectRestsBelowAndInstallsInAnAcceptingCompartment)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string obj = p.addObject("cylinder", 0.05, 0.21, 0.0);
  const auto* c = w.wc.compartment("compartment-1-1");
  moveTo(p, topDown(0.05, 0.21, 0.06));
  moveTo(p, topDown(0.05, 0.21, 0.025));
  ASSERT_TRUE(p.stoppedBy().empty()) << p.stoppedBy().link << " hit " << p.stoppedBy().object;
  p.setGripper(0.0);
  run(p, 3.0);
  ASSERT_EQ(p.held(), obj);
  moveTo(p, topDown(0.05, 0.21, 0.08));
  moveTo(p, topDown(c->x, c->y, 0.08));
  moveTo(p, topDown(c->x, c->y, 0.025));
  ASSERT_TRUE(p.stoppedBy().empty()) << p.stoppedBy().link << " hit " << p.stoppedBy().object;
  p.setGripper(0.040);   // open just enough, inside the compartment's walls
  run(p, 1.0);
  EXPECT_TRUE(p.held().empty());
  EXPECT_NEAR(p.objects().at(obj).position.x(), c->x, 1e-3);
  EXPECT_NEAR(p.objects().at(obj).position.z(), 0.02, 2e-3);
  EXPECT_EQ(p.objects().at(obj).compartment, "compartment-1-1");
  EXPECT_TRUE(p.health()[0].second);
}

TEST(Plant, ThePalmCannotGoBelowTheComponentsTop)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  p.addObject("cylinder", 0.10, 0.22, 0.0);
  Contact c;
  EXPECT_FALSE(p.inCollision(topDown(0.10, 0.22, 0.025), &c)) << c.link << " hit " << c.object;
  EXPECT_TRUE(p.inCollision(topDown(0.10, 0.22, 0.019), &c));
  EXPECT_EQ(c.link, "hand_link");
  EXPECT_EQ(c.object, "cylinder-1");
}

TEST(Plant, TrajectoryIntoAnObstacleStopsAtContact)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string box = p.addObject("box", 0.22, -0.15, 0.0);
  moveTo(p, topDown(0.22, -0.15, 0.10));
  ASSERT_TRUE(p.stoppedBy().empty());
  const double before = p.objects().at(box).position.z();
  // straight down onto the box's top with the fingers closed
  p.setGripper(0.0);
  run(p, 3.0);
  moveTo(p, topDown(0.22, -0.15, 0.0));
  EXPECT_FALSE(p.moving());
  EXPECT_EQ(p.stoppedBy().object, box);
  EXPECT_NE(p.stoppedBy().link.find("finger"), std::string::npos) << p.stoppedBy().link;
  // it stopped above the box, which did not move
  const Eigen::Vector3d tool = p.linkPoses(p.arm()).at("tool_link").translation();
  EXPECT_GT(tool.z(), 0.04 - 0.02);
  EXPECT_DOUBLE_EQ(p.objects().at(box).position.z(), before);
  EXPECT_FALSE(p.inCollision(p.arm()));
}

// Stopped with a finger against a part, the arm can still leave it: straight up (sliding along its
// side) and straight back the way it came. (Found in a long run: a release whose finger met the
// neighbouring part left an arm that every later motion, the rise out included, stopped at once.)
TEST(Plant, AnArmStoppedAgainstAPartCanRiseAndBackAway)
{
  World w;
  for (const std::string type : { "cylinder", "box", "triangle" })
    for (const double theta : { 0.0, 30.0, 45.0 })
    {
      Plant p(w.arm, w.types, w.wc);
      const std::string part = p.addObject(type, 0.20, 0.10, theta);
      const double top = p.objects().at(part).position.z() + w.types.at(type).height() / 2.0;
      // beside it, the fingers closed and their tips below its top, then sideways into it
      moveTo(p, topDown(0.20, 0.16, 0.12, 0.0, 0.0));
      p.setGripper(0.0);
      run(p, 3.0);
      moveTo(p, topDown(0.20, 0.16, top - 0.012, 0.0, 0.0));
      ASSERT_TRUE(p.stoppedBy().empty()) << type << " " << theta << ": " << p.stoppedBy().object;
      moveTo(p, topDown(0.20, 0.10, top - 0.012, 0.0, 0.0));
      ASSERT_EQ(p.stoppedBy().object, part) << type << " " << theta;
      const Eigen::Vector3d at = p.linkPoses(p.arm()).at("tool_link").translation();
      // straight up, along its side (a line of waypoints 1 mm apart, as TLRPS's escape rises)
      moveLine(p, at, Eigen::Vector3d(at.x(), at.y(), top + 0.03));
      const Eigen::Vector3d up = p.linkPoses(p.arm()).at("tool_link").translation();
      EXPECT_NEAR(up.z(), top + 0.03, 2e-3) << type << " " << theta << ": stopped by " << p.stoppedBy().object;
      // and again: down beside it, into it, and straight back
      moveTo(p, topDown(0.20, 0.16, top - 0.012, 0.0, 0.0));
      moveTo(p, topDown(0.20, 0.10, top - 0.012, 0.0, 0.0));
      const Eigen::Vector3d again = p.linkPoses(p.arm()).at("tool_link").translation();
      moveLine(p, again, Eigen::Vector3d(0.20, 0.17, top - 0.012));
      const Eigen::Vector3d back = p.linkPoses(p.arm()).at("tool_link").translation();
      EXPECT_NEAR(back.y(), 0.17, 2e-3) << type << " " << theta << ": stopped by " << p.stoppedBy().object;
      EXPECT_FALSE(p.inCollision(p.arm()));
    }
}

// A plant carried on from its snapshot (what a restarted arm_sim does): the same objects, the same
// object in the hand, the same ids to come, the same clock; and it goes on as the original does.
TEST(Plant, ASnapshotCarriesOnAsTheOriginal)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string obj = p.addObject("cylinder", 0.10, 0.22, 0.0);
  const std::string box = p.addObject("box", 0.20, 0.10, 30.0);
  p.breakObject(box);
  moveTo(p, topDown(0.24, 0.0, 0.12));
  approach(p, 0.10, 0.22, 0.025);
  p.setGripper(0.0);
  run(p, 3.0);
  ASSERT_EQ(p.held(), obj);
  moveTo(p, topDown(0.10, 0.22, 0.08));
  const PlantSnapshot snap = snapshotFromText(toText(p.snapshot()));

  Plant q(w.arm, w.types, w.wc);
  q.addObject("triangle", 0.25, -0.10, 0.0);  // a fresh plant's own world is replaced
  q.restore(snap);
  EXPECT_EQ(q.held(), obj);
  EXPECT_TRUE(q.forceSwitch());
  EXPECT_DOUBLE_EQ(q.time(), p.time());
  ASSERT_EQ(q.objects().size(), 2u);
  for (const auto& kv : p.objects())
  {
    const PlantObject& o = q.objects().at(kv.first);
    EXPECT_EQ(o.type, kv.second.type);
    EXPECT_TRUE(o.position.isApprox(kv.second.position, 1e-12)) << kv.first;
    EXPECT_EQ(o.failed, kv.second.failed);
    EXPECT_EQ(o.held, kv.second.held);
    EXPECT_EQ(o.compartment, kv.second.compartment);
  }
  for (std::size_t j = 0; j < p.arm().q.size(); ++j)
    EXPECT_DOUBLE_EQ(q.arm().q[j], p.arm().q[j]);
  // the same motion from both: the held object comes along and is let go on the same spot
  for (Plant* x : { &p, &q })
  {
    moveTo(*x, topDown(0.24, 0.0, 0.08));
    moveTo(*x, topDown(0.24, 0.0, 0.03));
    x->setGripper(0.076);
    run(*x, 3.0);
  }
  EXPECT_FALSE(q.forceSwitch());
  EXPECT_TRUE(q.objects().at(obj).position.isApprox(p.objects().at(obj).position, 1e-9));
  // and the next id of a type is the one the original gives
  EXPECT_EQ(q.addObject("cylinder", 0.30, -0.15, 0.0), p.addObject("cylinder", 0.30, -0.15, 0.0));
}

TEST(Plant, ABadSnapshotIsRefusedAndChangesNothing)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string obj = p.addObject("cylinder", 0.10, 0.22, 0.0);
  const std::string text = toText(p.snapshot());
  EXPECT_THROW(snapshotFromText(""), PlantError);
  EXPECT_THROW(snapshotFromText("hello\n"), PlantError);
  EXPECT_THROW(snapshotFromText(text.substr(0, text.size() / 2)), PlantError);      // cut short
  EXPECT_THROW(snapshotFromText("workcell_sim plant 1\ntime x\nend\n"), PlantError);  // not a number
  EXPECT_THROW(snapshotFromText("workcell_sim plant 1\nwhat 3\nend\n"), PlantError);  // unknown item
  PlantSnapshot s = p.snapshot();
  s.objects[0].type = "sphere";
  EXPECT_THROW(p.restore(s), PlantError);
  s = p.snapshot();
  s.held = "box-9";
  EXPECT_THROW(p.restore(s), PlantError);
  s = p.snapshot();
  s.objects.push_back(s.objects[0]);
  EXPECT_THROW(p.restore(s), PlantError);
  ASSERT_EQ(p.objects().size(), 1u);
  EXPECT_TRUE(p.objects().count(obj));
  EXPECT_TRUE(p.held().empty());
}

// arm_sim's state file: its launch's key, the time of writing and the counters round the plant; a file of
// another launch is not carried on, a malformed one of this launch is refused with the reason; the clock
// goes on by the time away times the real-time factor, never back
TEST(Plant, TheStateFileCarriesOnOnlyItsOwnLaunch)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  p.addObject("cylinder", 0.10, 0.22, 0.0);
  run(p, 2.0);
  SavedState s;
  s.key = "run-1 seams.yaml workcell.yaml types.yaml";
  s.saved_wall = 1000.25;
  s.trajectories = 7;
  s.gripper_commands = 3;
  s.plant = p.snapshot();
  const std::string text = savedStateToText(s);

  SavedState back;
  ASSERT_TRUE(savedStateFromText(text, s.key, &back));
  EXPECT_DOUBLE_EQ(back.saved_wall, 1000.25);
  EXPECT_EQ(back.trajectories, 7u);
  EXPECT_EQ(back.gripper_commands, 3u);
  EXPECT_DOUBLE_EQ(back.plant.time, p.time());
  ASSERT_EQ(back.plant.objects.size(), 1u);

  SavedState untouched;
  untouched.trajectories = 99;
  EXPECT_FALSE(savedStateFromText(text, "run-2 seams.yaml workcell.yaml types.yaml", &untouched));
  EXPECT_FALSE(savedStateFromText("", s.key, &untouched));
  EXPECT_FALSE(savedStateFromText("arm_sim state 2\nrun " + s.key + "\n", s.key, &untouched));
  EXPECT_EQ(untouched.trajectories, 99u);

  const std::string head = "arm_sim state 1\nrun " + s.key + "\n";
  const std::string plant = toText(s.plant);
  EXPECT_THROW(savedStateFromText(head + "saved_wall x\ncounts 1 2\n" + plant, s.key, &untouched), PlantError);
  EXPECT_THROW(savedStateFromText(head + "saved_wall nan\ncounts 1 2\n" + plant, s.key, &untouched), PlantError);
  EXPECT_THROW(savedStateFromText(head + "saved_wall 5\ncounts 1\n" + plant, s.key, &untouched), PlantError);
  EXPECT_THROW(savedStateFromText(head + "saved_wall 5\ncounts 1 2\n" + plant.substr(0, plant.size() / 2),
                                  s.key, &untouched), PlantError);
  EXPECT_EQ(untouched.trajectories, 99u);

  EXPECT_DOUBLE_EQ(carriedOnTime(back, 1002.25, 10.0), p.time() + 20.0);
  EXPECT_DOUBLE_EQ(carriedOnTime(back, 1002.25, 0.0), p.time());   // unpaced: as it was
  EXPECT_DOUBLE_EQ(carriedOnTime(back, 990.0, 10.0), p.time());    // a wall clock set back: never back
}

TEST(Plant, NothingIsPutIntoTheWorkingHand)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  const std::string c = p.addObject("cylinder", 0.10, 0.20, 0.0);
  p.setArm(topDown(0.10, 0.20, 0.025, 0.0, 0.038));  // the open hand around the cylinder
  EXPECT_THROW(p.addObject("box", 0.11, 0.20, 0.0), PlantError);
  EXPECT_THROW(p.moveObject(c, 0.105, 0.20, 0.0), PlantError);
  EXPECT_EQ(p.objects().size(), 1u);
  EXPECT_NEAR(p.objects().at(c).position.x(), 0.10, 1e-9) << "a refused move changes nothing";
  EXPECT_NO_THROW(p.addObject("box", 0.10, -0.20, 0.0)) << "elsewhere is fine";
  // the hand up high: under it is fine too
  p.setArm(topDown(0.10, 0.20, 0.12, 0.0, 0.038));
  EXPECT_NO_THROW(p.addObject("box", 0.15, 0.20, 0.0));
}

TEST(Plant, MotionRespectsVelocityLimits)
{
  World w;
  Plant p(w.arm, w.types, w.wc);
  ArmState target = p.arm();
  target.q[0] = 1.0;  // base at 0.8 rad/s: 1.25 s at least
  p.followTrajectory({ TrajectoryPoint{ target.q, 0.0 } });
  run(p, 1.0);
  EXPECT_NEAR(p.arm().q[0], 0.8, 0.01);
  EXPECT_TRUE(p.moving());
  run(p, 0.5);
  EXPECT_NEAR(p.arm().q[0], 1.0, 1e-9);
  EXPECT_FALSE(p.moving());
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}

// arm_sim's lockstep: real-time pace from the arm's coming to rest until the next command, or the limit
TEST(Lockstep, RealTimeFromRestUntilTheNextCommandOrTheLimit)
{
  Lockstep l(0.1);
  EXPECT_FALSE(l.step(10.0, 100.0, true, true));     // moving: full pace
  EXPECT_DOUBLE_EQ(l.factor(100.0), 100.0);
  EXPECT_TRUE(l.step(10.01, 101.0, true, false));    // at rest: real time
  EXPECT_DOUBLE_EQ(l.factor(100.0), 1.0);
  EXPECT_DOUBLE_EQ(l.factor(0.0), 1.0);               // an unpaced plant too
  EXPECT_DOUBLE_EQ(l.factor(0.5), 0.5);               // a slow one is not made faster
  EXPECT_FALSE(l.step(10.02, 101.01, false, false));
  l.commanded();                                      // the controller answers
  EXPECT_TRUE(l.step(10.03, 101.02, false, true));
  EXPECT_DOUBLE_EQ(l.factor(100.0), 100.0);
  EXPECT_EQ(l.waits(), 1u);
  EXPECT_EQ(l.answered(), 1u);
  EXPECT_NEAR(l.plantSeconds(), 0.02, 1e-9);
  EXPECT_NEAR(l.wallSeconds(), 0.02, 1e-9);
  // no answer: full pace again after the limit
  EXPECT_TRUE(l.step(20.0, 200.0, true, false));
  EXPECT_FALSE(l.step(20.05, 200.05, false, false));
  EXPECT_TRUE(l.step(20.11, 200.11, false, false));
  EXPECT_FALSE(l.active());
  EXPECT_EQ(l.waits(), 2u);
  EXPECT_EQ(l.answered(), 1u);
  // off
  Lockstep off(0.0);
  EXPECT_FALSE(off.step(1.0, 1.0, true, false));
  EXPECT_DOUBLE_EQ(off.factor(100.0), 100.0);
}

// arm/idle: the controller commands nothing more until its next task; the real-time pace is cut short
TEST(Lockstep, IdleCutsTheRealTimePaceToTheIdleLimit)
{
  Lockstep l(0.1);
  EXPECT_TRUE(l.step(10.0, 100.0, true, false));      // at rest: real time, until 10.1
  l.idle(10.005, 0.02);                               // until 10.025 now
  EXPECT_EQ(l.idles(), 1u);
  EXPECT_FALSE(l.step(10.02, 100.02, false, false));
  EXPECT_DOUBLE_EQ(l.factor(100.0), 1.0);             // a task sent at once still meets real time
  EXPECT_TRUE(l.step(10.03, 100.03, false, false));   // none came: full pace after 25 ms, not 100
  EXPECT_DOUBLE_EQ(l.factor(100.0), 100.0);
  EXPECT_EQ(l.answered(), 0u);
  // an idle while moving, or later than the cut, changes nothing
  EXPECT_FALSE(l.step(11.0, 200.0, false, true));
  l.idle(11.0, 0.02);
  EXPECT_TRUE(l.step(11.5, 250.0, true, false));      // rest: the whole limit, the idle was before it
  EXPECT_FALSE(l.step(11.55, 250.05, false, false));
  l.idle(11.59, 0.02);                                // less than the cut left: unchanged
  EXPECT_EQ(l.idles(), 1u);
  EXPECT_FALSE(l.step(11.599, 250.099, false, false));
  EXPECT_TRUE(l.step(11.61, 250.11, false, false));
}

TEST(Lockstep, AwaitingUntilTheCommandOrTheLimit)
{
  Lockstep l(0.1);
  EXPECT_FALSE(l.awaiting(10.0));
  l.step(10.0, 100.0, true, false);
  EXPECT_TRUE(l.awaiting(10.05));
  EXPECT_FALSE(l.awaiting(10.1));
  l.commanded();
  EXPECT_FALSE(l.awaiting(10.05));
}
