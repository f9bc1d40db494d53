// The world model, no master: association, Move thresholds, confirmed Adds and Deletes, occlusion, Fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <iostream>
#include <cstdlib>

#include "tlrps_control/world_model.h"

using namespace tlrps_control;

namespace
{
std::vector<Change> frames(WorldModel& wm, const std::vector<Detection>& d, int n, const std::vector<Occluder>& o = {})
{
  std::vector<Change> all;
  for (int i = 0; i < n; ++i)
  {
    auto c = wm.update(d, o);
    all.insert(all.end(), c.begin(), c.end());
  }
  return all;
}
}  // namespace

TEST(WorldModel, AnObjectIsAddedAfterConsistentFramesWithAPersistentId)
{
  WorldModel wm;
  const Detection cyl{ "cylinder", 0.10, 0.20, 0.0, 0.9 };
  EXPECT_TRUE(wm.update({ cyl }, {}).empty());
  EXPECT_TRUE(wm.update({ cyl }, {}).empty());
  const auto c = wm.update({ cyl }, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::ADD);
  EXPECT_EQ(c[0].object, "cylinder-1");
  EXPECT_EQ(c[0].type, "cylinder");
  EXPECT_TRUE(frames(wm, { cyl }, 5).empty());  // seen again: nothing new
}

TEST(WorldModel, AMovedObjectIsAMoveNotADeleteAndAnAdd)
{
  WorldModel wm;
  frames(wm, { { "box", 0.10, 0.20, 10.0, 0.9 } }, 3);
  // noise below the threshold: no change
  EXPECT_TRUE(wm.update({ { "box", 0.102, 0.201, 12.0, 0.9 } }, {}).empty());
  const auto c = wm.update({ { "box", 0.12, 0.21, 40.0, 0.9 } }, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::MOVE);
  EXPECT_EQ(c[0].object, "box-1");
  EXPECT_DOUBLE_EQ(c[0].x, 0.12);
  // a jump beyond the gate, the old place empty: the same one moved far (AnObjectMovedFarKeepsItsId)
  const auto jump = frames(wm, { { "box", 0.30, -0.20, 0.0, 0.9 } }, WorldModelParams().delete_frames);
  ASSERT_EQ(jump.size(), 1u);
  EXPECT_EQ(jump[0].kind, Change::MOVE);
  EXPECT_EQ(jump[0].object, "box-1");
  // a second box where the first was, the first still seen: a new one
  const auto two = frames(wm, { { "box", 0.30, -0.20, 0.0, 0.9 }, { "box", 0.10, 0.20, 0.0, 0.9 } }, 3);
  ASSERT_EQ(two.size(), 1u);
  EXPECT_EQ(two[0].kind, Change::ADD);
  EXPECT_EQ(two[0].object, "box-2");
}

// A person moves an object far (beyond the gate): it goes missing where it was and appears elsewhere
// a few frames later. That is a Move of the same id, not a Delete and a new object (a failed part moved
// out of the scrap area would otherwise be a fresh spare to CSR: the soak, seed 1)
TEST(WorldModel, AnObjectMovedFarKeepsItsId)
{
  WorldModelParams p;
  WorldModel wm(p);
  frames(wm, { { "box", 0.10, -0.245, 0.0, 0.9 }, { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, 3);
  const auto c = frames(wm, { { "box", 0.15, 0.10, 30.0, 0.9 }, { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, p.delete_frames + 2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::MOVE);
  EXPECT_EQ(c[0].object, "box-1");
  EXPECT_NEAR(c[0].x, 0.15, 1e-9);
  EXPECT_EQ(wm.objects().size(), 2u);
  // but one taken away while another of its type arrives long after is a Delete and a new one
  auto d = frames(wm, { { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, p.delete_frames);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].kind, Change::DELETE);
  d = frames(wm, { { "box", 0.05, 0.2, 0.0, 0.9 }, { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, p.add_frames);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].kind, Change::ADD);
  EXPECT_EQ(d[0].object, "box-2");
}

TEST(WorldModel, AnObjectMissingFromWhereTheyAreTakenAwayWasTakenNotMoved)
{
  // the same as above, but the box lay in the scrap area, which whoever brings spares empties: a box
  // then seen elsewhere is a new one (busy: a spare delivered as the failed box was collected became
  // that failed box to CSR, which put it into the scrap area), and the failed one is deleted
  WorldModelParams p;
  WorldModel wm(p);
  wm.setTakenAway([](double, double y) { return y < -0.17; });
  frames(wm, { { "box", 0.10, -0.245, 0.0, 0.9 }, { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, 3);
  const auto c = frames(wm, { { "box", 0.15, 0.20, 30.0, 0.9 }, { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, p.delete_frames + 2);
  std::vector<std::string> kinds;
  for (const auto& x : c)
    kinds.push_back(std::to_string(x.kind) + " " + x.object);
  ASSERT_EQ(c.size(), 2u) << ::testing::PrintToString(kinds);
  EXPECT_EQ(c[0].kind, Change::ADD);
  EXPECT_EQ(c[0].object, "box-2");
  EXPECT_EQ(c[1].kind, Change::DELETE);
  EXPECT_EQ(c[1].object, "box-1");
  // elsewhere a missing object is still one moved
  frames(wm, { { "box", 0.15, 0.20, 30.0, 0.9 }, { "cylinder", 0.2, 0.2, 0.0, 0.9 } }, 3);
  const auto m = frames(wm, { { "box", 0.15, 0.20, 30.0, 0.9 }, { "cylinder", 0.05, 0.25, 0.0, 0.9 } }, p.add_frames + 1);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].kind, Change::MOVE);
  EXPECT_EQ(m[0].object, "cylinder-1");
}

TEST(WorldModel, WithAGateOfHalfThePitchAPartUnseenForAFrameDoesNotJumpToAMisreadNeighbour)
{
  // large.yaml's breadboard, 19 mm pitch: a chip and a pin side by side; for a frame the chip is not
  // seen and the pin is read as a chip
  for (const double gate : { 0.03, 0.0095 })
  {
    WorldModelParams p;
    p.gate = gate;
    WorldModel wm(p);
    const Detection chip{ "box", 0.200, 0.0, 0.0, 0.9 }, pin{ "cylinder", 0.219, 0.0, 0.0, 0.9 };
    frames(wm, { chip, pin }, 3);
    ASSERT_EQ(wm.objects().size(), 2u);
    const auto c = wm.update({ { "box", 0.219, 0.0, 0.0, 0.9 } }, {});
    const bool jumped = std::any_of(c.begin(), c.end(), [](const Change& x) { return x.kind == Change::MOVE; });
    EXPECT_EQ(jumped, gate > 0.019) << "gate " << gate;   // the old gate moved the chip onto the pin
    EXPECT_TRUE(frames(wm, { chip, pin }, 3).size() == (jumped ? 1u : 0u)) << "and back, or nothing at all";
  }
}

TEST(WorldModel, TwoObjectsOfATypeKeepTheirIds)
{
  WorldModel wm;
  frames(wm, { { "cylinder", 0.10, 0.20, 0, 1 }, { "cylinder", 0.14, 0.20, 0, 1 } }, 3);
  ASSERT_EQ(wm.objects().size(), 2u);
  const auto c = wm.update({ { "cylinder", 0.148, 0.20, 0, 1 }, { "cylinder", 0.101, 0.20, 0, 1 } }, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].object, "cylinder-2");   // the one at 0.14 moved to 0.148; cylinder-1 stayed
}

TEST(WorldModel, ATurnBySymmetryIsNoMove)
{
  WorldModelParams p;
  p.symmetry = { { "box", 180.0 }, { "triangle", 120.0 }, { "cylinder", 0.0 } };
  WorldModel m(p);
  for (int k = 0; k < 3; ++k)
    m.update({ Detection{ "box", 0.1, 0.2, 0.2 }, Detection{ "triangle", 0.1, -0.2, 1.0 }, Detection{ "cylinder", 0.2, 0.2, 0.0 } }, {});
  ASSERT_EQ(m.objects().size(), 3u);
  // noise around 0 degrees wraps to nearly 180 (box) and 120 (triangle); a cylinder's angle means nothing
  EXPECT_TRUE(m.update({ Detection{ "box", 0.1, 0.2, 179.7 }, Detection{ "triangle", 0.1, -0.2, 119.5 },
                         Detection{ "cylinder", 0.2, 0.2, 77.0 } },
                       {})
                  .empty());
  // a real turn still is a move
  const auto c = m.update({ Detection{ "box", 0.1, 0.2, 90.0 }, Detection{ "triangle", 0.1, -0.2, 60.0 },
                            Detection{ "cylinder", 0.2, 0.2, 0.0 } },
                          {});
  EXPECT_EQ(c.size(), 2u);
}

TEST(WorldModel, AnObjectAtRestIsWhereItsDetectionsAverageWithoutAChange)
{
  WorldModelParams p;
  p.symmetry = { { "triangle", 120.0 } };
  WorldModel wm(p);
  // added from frames 1.5 mm off in y (noise), then seen around where it is: y 0.2000 +- 0.5 mm,
  // and its angle around 0 degrees, which a 120-degree outline reads as 119.5 or 0.5
  frames(wm, { { "triangle", 0.18, 0.2015, 0.5, 1.0 } }, 3);
  ASSERT_EQ(wm.objects().size(), 1u);
  const auto revision = wm.revision();
  std::vector<Change> all;
  for (int k = 0; k < 60; ++k)
  {
    const double s = k % 2 ? 1.0 : -1.0;
    auto c = wm.update({ { "triangle", 0.18, 0.2 + s * 0.0005, s > 0 ? 0.5 : 119.5, 1.0 } }, {});
    all.insert(all.end(), c.begin(), c.end());
  }
  EXPECT_TRUE(all.empty()) << "nothing to report: it did not move";
  EXPECT_EQ(wm.revision(), revision);
  const WorldObject& o = wm.objects().begin()->second;
  EXPECT_NEAR(o.y, 0.2, 0.0002);
  EXPECT_NEAR(o.x, 0.18, 1e-9);
  EXPECT_LT(std::min(o.theta, 120.0 - o.theta), 1.0) << o.theta << ": the mean across the wrap, not 60";
  // a real move is still a Move, to the detection
  const auto c = wm.update({ { "triangle", 0.18, 0.21, 0.5, 1.0 } }, {});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::MOVE);
  EXPECT_DOUBLE_EQ(wm.objects().begin()->second.y, 0.21);
}

TEST(WorldModel, AnObjectUnderTheArmOrWithRefiningOffKeepsItsPose)
{
  for (bool arm : { true, false })
  {
    WorldModelParams p;
    p.refine_frames = arm ? 30 : 0;
    WorldModel wm(p);
    frames(wm, { { "box", 0.10, 0.2015, 0.0, 1.0 } }, 3);
    const std::vector<Occluder> over{ Occluder{ 0.10, 0.20, 0.03 } };
    frames(wm, { { "box", 0.10, 0.2, 0.0, 1.0 } }, 20, arm ? over : std::vector<Occluder>{});
    EXPECT_DOUBLE_EQ(wm.objects().begin()->second.y, 0.2015) << (arm ? "seen off its centre under the arm" : "off");
  }
}

TEST(WorldModel, UnseenObjectsAreDeletedButNotWhenHiddenUnderTheArmOrHeld)
{
  WorldModel wm;
  frames(wm, { { "triangle", 0.20, 0.10, 0, 1 }, { "box", 0.25, -0.1, 0, 1 } }, 3);
  // the triangle is under the arm for many frames, the box is simply gone
  const Occluder arm{ 0.20, 0.10, 0.05 };
  const auto c = frames(wm, { { "triangle", 0.5, 0.5, 0, 0.2 } }, WorldModelParams().delete_frames, { arm });  // a low-confidence blob elsewhere
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::DELETE);
  EXPECT_EQ(c[0].object, "box-1");
  EXPECT_NE(wm.find("triangle-1"), nullptr);
  wm.setHeld("triangle-1");
  EXPECT_TRUE(frames(wm, {}, 10).empty());
  wm.placed("triangle-1", 0.05, 0.20, 0.0);
  EXPECT_TRUE(wm.update({ { "triangle", 0.05, 0.20, 0.0, 1 } }, {}).empty());
}

TEST(WorldModel, AnObjectPartlyUnderTheArmIsNotDeleted)
{
  // its centre is clear of the arm, its outline is not: the camera often finds no such object at all
  WorldModelParams p;
  p.radius["triangle"] = 0.02;
  WorldModel wm(p), plain;
  const Occluder arm{ 0.24, 0.10, 0.025 };  // 4 cm from the centre: 1.5 cm beyond the arm's edge
  for (WorldModel* w : { &wm, &plain })
    frames(*w, { { "triangle", 0.20, 0.10, 0, 1 } }, 3);
  EXPECT_TRUE(frames(wm, {}, 2 * p.delete_frames, { arm }).empty());
  const auto c = frames(plain, {}, p.delete_frames, { arm });
  ASSERT_EQ(c.size(), 1u) << "without the outline, only the centre counts";
  EXPECT_EQ(c[0].kind, Change::DELETE);
}

TEST(WorldModel, AnObjectJustTakenIntoTheHandIsNoNewObjectWhereItWas)
{
  WorldModel m;
  frames(m, { Detection{ "cylinder", 0.1, 0.2, 0.0 } }, 3);
  ASSERT_EQ(m.objects().size(), 1u);
  m.setHeld("cylinder-1");
  // the camera still shows it on the table for a few frames after the gripper closed
  EXPECT_TRUE(frames(m, { Detection{ "cylinder", 0.1005, 0.2, 0.0 } }, 6).empty());
  EXPECT_EQ(m.objects().size(), 1u);
  // another cylinder elsewhere is still new
  EXPECT_EQ(frames(m, { Detection{ "cylinder", 0.2, -0.2, 0.0 } }, 3).size(), 1u);
}

TEST(WorldModel, NothingIsAddedWhereTheArmIsUntilItMovesAway)
{
  WorldModel m;
  const std::vector<Occluder> arm{ Occluder{ 0.2, 0.1, 0.03 } };
  EXPECT_TRUE(frames(m, { Detection{ "box", 0.21, 0.1, 0.0 } }, 6, arm).empty()) << "under the arm";
  EXPECT_EQ(frames(m, { Detection{ "box", 0.21, 0.1, 0.0 } }, 3).size(), 1u) << "the arm has gone";
}

TEST(WorldModel, AnUnknownBlobWhereAnObjectIsKeepsItAlive)
{
  WorldModel m;
  frames(m, { Detection{ "triangle", 0.1, 0.1, 0.0 } }, 3);
  // partly hidden, the classifier cannot name it: no Delete, however long
  EXPECT_TRUE(frames(m, { Detection{ "unknown", 0.102, 0.1, 0.0, 0.0 } }, 20).empty());
  ASSERT_NE(m.find("triangle-1"), nullptr);
  // nothing there at all: deleted
  const auto gone = frames(m, {}, 8);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0].kind, Change::DELETE);
}

// a box a person put on a spare cylinder, off its axis: from above one blob the classifier cannot name
TEST(WorldModel, AnObjectSeenOnlyAsAnUnnamedBlobForBlobFramesIsObscuredUntilSeenAgain)
{
  WorldModel m;
  const int n = WorldModelParams().blob_frames;
  ASSERT_GT(n, 1);
  frames(m, { Detection{ "cylinder", 0.05, 0.245, 0.0 } }, 3);
  ASSERT_NE(m.find("cylinder-1"), nullptr);
  EXPECT_FALSE(m.obscured("cylinder-1"));
  const Detection blob{ "unknown", 0.056, 0.25, 0.0, 1.0 };
  // a frame or two (a misread): not yet; the arm hiding it: neither counted nor reset
  frames(m, { blob }, n - 1);
  EXPECT_FALSE(m.obscured("cylinder-1"));
  frames(m, { blob }, 3, { Occluder{ 0.05, 0.245, 0.05 } });
  EXPECT_FALSE(m.obscured("cylinder-1"));
  frames(m, { blob }, 1);
  EXPECT_TRUE(m.obscured("cylinder-1")) << "n frames of the blob in view";
  ASSERT_NE(m.find("cylinder-1"), nullptr) << "kept: something is there";
  // the part on it taken away: the cylinder is seen by name again, at once not obscured
  frames(m, { Detection{ "cylinder", 0.05, 0.245, 0.0 } }, 1);
  EXPECT_FALSE(m.obscured("cylinder-1"));
  // a blob one frame, the cylinder the next: the count starts again
  for (int k = 0; k < 2 * n; ++k)
    m.update({ k % 2 ? Detection{ "cylinder", 0.05, 0.245, 0.0 } : blob }, {});
  EXPECT_FALSE(m.obscured("cylinder-1"));
  EXPECT_FALSE(m.obscured("no-such-object"));
  // off: never
  WorldModelParams off;
  off.blob_frames = 0;
  WorldModel o(off);
  frames(o, { Detection{ "cylinder", 0.05, 0.245, 0.0 } }, 3);
  frames(o, { blob }, 3 * n);
  EXPECT_FALSE(o.obscured("cylinder-1"));
}

TEST(WorldModel, AnObjectMisreadAsAnotherTypeIsNoNewObject)
{
  WorldModel m;
  frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 } }, 3);
  // for a while the classifier reads the cylinder as a box: nothing new, and the cylinder stays
  EXPECT_TRUE(frames(m, { Detection{ "box", 0.101, 0.1, 0.0 } }, 12).empty());
  EXPECT_EQ(m.objects().size(), 1u);
  EXPECT_NE(m.find("cylinder-1"), nullptr);
}

// A part put on top of another: the camera sees only the top one, right where the other is. Once that
// has lasted stack_frames it is a new object resting on the other (under), which is kept, hidden; when
// the top one is taken off the other is seen again under its own id. If nothing was under it after all
// (a swap, not a stack), the old one goes once the top one is taken away and it is not seen.
TEST(WorldModel, APartPutOnAnotherIsANewObjectRestingOnIt)
{
  WorldModelParams p;
  WorldModel m(p);
  frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 } }, 3);
  auto c = frames(m, { Detection{ "box", 0.104, 0.1, 30.0 } }, p.stack_frames + p.add_frames);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::ADD);
  EXPECT_EQ(c[0].object, "box-1");
  ASSERT_NE(m.find("box-1"), nullptr);
  EXPECT_EQ(m.find("box-1")->under, "cylinder-1");
  EXPECT_TRUE(m.carries("cylinder-1"));
  EXPECT_TRUE(frames(m, { Detection{ "box", 0.104, 0.1, 30.0 } }, 30).empty()) << "the cylinder kept, hidden";
  // the arm takes the box off: the cylinder is there again, the same id
  m.setHeld("box-1");
  EXPECT_TRUE(m.find("box-1")->under.empty());
  EXPECT_TRUE(frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 } }, 10).empty());
  EXPECT_NE(m.find("cylinder-1"), nullptr);
  m.placed("box-1", 0.2, 0.2, 0.0);
  EXPECT_TRUE(frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 }, Detection{ "box", 0.2, 0.2, 0.0 } }, 5).empty());

  // a swap: the triangle put where the cylinder was, taken for a stack; moved away, the cylinder is not there
  frames(m, { Detection{ "triangle", 0.1, 0.1, 0.0 }, Detection{ "box", 0.2, 0.2, 0.0 } }, p.stack_frames + p.add_frames);
  ASSERT_NE(m.find("triangle-1"), nullptr);
  EXPECT_EQ(m.find("triangle-1")->under, "cylinder-1");
  c = frames(m, { Detection{ "triangle", 0.125, 0.1, 0.0 }, Detection{ "box", 0.2, 0.2, 0.0 } }, p.delete_frames);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, Change::MOVE);
  EXPECT_EQ(c[1].kind, Change::DELETE);
  EXPECT_EQ(c[1].object, "cylinder-1");
  EXPECT_TRUE(m.find("triangle-1")->under.empty());
}

// Both seen at once, right on each other: two parts, not one misread (truth_vision sees the lower one
// too). A box a person moved from elsewhere onto a cylinder is that box, moved, and it rests on the
// cylinder; the cylinder stays. (Default, seed 2, 300 x: the box was never added, and four put-ins of
// the cylinder ran into it.)
TEST(WorldModel, APartSeenOnAnotherThatIsSeenToo)
{
  WorldModelParams p;
  WorldModel m(p);
  frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 }, Detection{ "box", 0.25, 0.0, 0.0 } }, 3);
  ASSERT_NE(m.find("box-1"), nullptr);
  const auto c = frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 }, Detection{ "box", 0.109, 0.096, 45.0 } },
                        p.add_frames + 2);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, Change::MOVE);
  EXPECT_EQ(c[0].object, "box-1");
  EXPECT_NEAR(m.find("box-1")->x, 0.109, 1e-9);
  EXPECT_EQ(m.find("box-1")->under, "cylinder-1");
  ASSERT_NE(m.find("cylinder-1"), nullptr);
  EXPECT_EQ(m.objects().size(), 2u);
  // a new part put so: added, resting on it
  WorldModel n(p);
  frames(n, { Detection{ "cylinder", 0.1, 0.1, 0.0 } }, 3);
  const auto a = frames(n, { Detection{ "cylinder", 0.1, 0.1, 0.0 }, Detection{ "triangle", 0.108, 0.1, 0.0 } },
                        p.add_frames + 2);
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].kind, Change::ADD);
  EXPECT_EQ(n.find(a[0].object)->under, "cylinder-1");
}

// Nor is a stack taken from a misread where the arm hides the object (its shadow makes misreads)
TEST(WorldModel, NoStackIsTakenFromWhatTheArmHides)
{
  WorldModelParams p;
  WorldModel m(p);
  frames(m, { Detection{ "cylinder", 0.1, 0.1, 0.0 } }, 3);
  const std::vector<Occluder> arm{ Occluder{ 0.1, 0.1, 0.03 } };
  EXPECT_TRUE(frames(m, { Detection{ "box", 0.104, 0.1, 0.0 } }, 3 * p.stack_frames, arm).empty());
  EXPECT_EQ(m.objects().size(), 1u);
}

TEST(WorldModel, UnknownAndBadDetectionsAreIgnored)
{
  WorldModel wm;
  const auto c = frames(wm, { { "unknown", 0.1, 0.1, 0, 1 }, { "box", NAN, 0.1, 0, 1 }, { "box", 0.2, 0.2, 0, 0.1 } }, 5);
  EXPECT_TRUE(c.empty());
  EXPECT_TRUE(wm.objects().empty());
}

TEST(WorldModel, HealthGoingDownIsAFailAndTheFullUpdateListsEverything)
{
  WorldModel wm;
  EXPECT_TRUE(wm.health({ { "compartment-1-1", true }, { "compartment-1-2", false } }).empty());
  const auto f = wm.health({ { "compartment-1-1", false }, { "compartment-1-2", false } });
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].kind, Change::FAIL);
  EXPECT_EQ(f[0].object, "compartment-1-1");
  EXPECT_TRUE(wm.health({ { "compartment-1-1", false } }).empty());
  frames(wm, { { "box", 0.1, 0.2, 0, 1 } }, 3);
  const auto full = wm.full(0.24, 0.0, 0.0);
  ASSERT_EQ(full.size(), 2u);
  EXPECT_EQ(full[0].object, "workcell");
  EXPECT_EQ(full[1].object, "box-1");
  EXPECT_EQ(full[1].kind, Change::ADD);
  // with the workcell's geometry: the box lies in compartment-1-1, which is not operating
  const auto with_fail = wm.full(0.24, 0.0, 0.0, [](double x, double) { return x < 0.2 ? "compartment-1-1" : ""; });
  ASSERT_EQ(with_fail.size(), 3u);
  EXPECT_EQ(with_fail[2].kind, Change::FAIL);
  EXPECT_EQ(with_fail[2].object, "compartment-1-1");
}

TEST(WorldModel, APartJustPutInIsNoFailInAFullUpdateBeforeItsCompartmentOperates)
{
  // TLRPS's periodic full update can come between the arm letting go of a spare in an empty compartment
  // and the breadboard's flag saying it operates: that is no Fail (CSR would repair the new part)
  WorldModel wm;
  const auto at = [](double x, double) { return x < 0.2 ? std::string("compartment-1-1") : std::string(); };
  frames(wm, { { "box", 0.3, 0.2, 0, 1 } }, 3);  // a spare on the table
  wm.health({ { "compartment-1-1", true } }, at);
  wm.health({ { "compartment-1-1", false } }, at);  // its part was taken out
  wm.setHeld("box-1");
  wm.placed("box-1", 0.1, 0.2, 0.0);
  auto full = wm.full(0.24, 0.0, 0.0, at);
  for (const auto& c : full)
    EXPECT_NE(c.kind, Change::FAIL) << c.object;
  // it operates, then breaks where it is: a Fail once seen there, and in the full update after
  wm.health({ { "compartment-1-1", true } }, at);
  wm.health({ { "compartment-1-1", false } }, at);
  int fails = 0;
  for (int k = 0; k < 4; ++k)
    for (const auto& c : wm.update({ Detection{ "box", 0.1, 0.2, 0, 1 } }, {}))
      fails += c.kind == Change::FAIL;
  EXPECT_EQ(fails, 1);
  full = wm.full(0.24, 0.0, 0.0, at);
  EXPECT_EQ(full.back().kind, Change::FAIL);
  EXPECT_EQ(full.back().object, "compartment-1-1");
}

TEST(WorldModel, PicturesTakenBeforeACompartmentStoppedDoNotMakeItsFail)
{
  // at 100 x a person took a working box out of its compartment at 602 s; the flag dropped at once, and
  // the next three pictures to arrive, taken before, still showed it there: a Fail, a repair sent for
  // a box that was gone (FAILED_GRASP). Only pictures taken after the flag dropped count.
  const auto at = [](double x, double) { return x < 0.2 ? std::string("compartment-1-1") : std::string(); };
  for (const bool late : { true, false })
  {
    WorldModel wm;
    for (int k = 0; k < 3; ++k)
      wm.update({ Detection{ "box", 0.1, 0.2, 0, 1 } }, {}, nullptr, 600.0 + 0.1 * k);
    wm.health({ { "compartment-1-1", true } }, at, 600.5);
    wm.health({ { "compartment-1-1", false } }, at, 602.0);
    int fails = 0;
    // pictures taken at 599.0 to 601.9 (late) or at 602.0 to 604.9 (in time), all showing the box there
    for (int k = 0; k < 30; ++k)
      for (const auto& c : wm.update({ Detection{ "box", 0.1, 0.2, 0, 1 } }, {}, nullptr, (late ? 599.0 : 602.0) + 0.1 * k))
        fails += c.kind == Change::FAIL;
    EXPECT_EQ(fails, late ? 0 : 1) << (late ? "taken before the flag dropped" : "taken after it");
  }
}

// Property test: random scenes and random detection streams with the camera's faults (noise, missed
// detections, misreads as another type or as an unknown blob, one-frame ghosts, the arm's shadow
// hiding objects for many frames), 300 seeded cases of 200 frames. What must hold in every case:
// every object keeps the one id it was given (no Delete, no second Add), nothing is invented where
// no object is, nothing is lost, and an object that really leaves is deleted soon and stays deleted.
TEST(WorldModel, PropertyIdsStayNothingInventedNothingLostUnderCameraFaults)
{
  const std::vector<std::string> types{ "cylinder", "box", "triangle" };
  for (int seed = 1; seed <= 300; ++seed)
  {
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::uniform_real_distribution<double> ux(-0.05, 0.35), uy(-0.25, 0.25), u01(0.0, 1.0);
    std::normal_distribution<double> noise(0.0, 0.001);
    struct Real
    {
      std::string type;
      double x, y;
      bool gone = false;
    };
    std::vector<Real> real;
    const int n = 3 + static_cast<int>(u01(rng) * 8);
    while (static_cast<int>(real.size()) < n)
    {
      Real r{ types[rng() % types.size()], ux(rng), uy(rng) };
      bool apart = true;
      for (const auto& o : real)
        apart = apart && std::hypot(o.x - r.x, o.y - r.y) >= 0.05;
      if (apart)
        real.push_back(r);
    }
    WorldModelParams p;
    for (const auto& t : types)
      p.radius[t] = 0.02;
    WorldModel wm(p);
    const int leaves = u01(rng) < 0.5 ? static_cast<int>(rng() % real.size()) : -1;  // one really leaves at frame 100
    std::vector<Occluder> shadow;
    int shadow_until = -1, adds = 0, deletes = 0, deleted_at = -1;
    std::string why;
    for (int f = 0; f < 200; ++f)
    {
      if (f == 100 && leaves >= 0)
        real[leaves].gone = true;
      // the arm parks over a random spot for 10 to 40 frames, now and then
      if (f > shadow_until && u01(rng) < 0.05)
      {
        shadow = { Occluder{ ux(rng), uy(rng), 0.03 + 0.03 * u01(rng) } };
        shadow_until = f + 10 + static_cast<int>(u01(rng) * 30);
      }
      if (f > shadow_until)
        shadow.clear();
      std::vector<Detection> dets;
      for (const auto& r : real)
      {
        bool under = false;  // the camera misses an object any of whose outline the arm hides
        for (const auto& o : shadow)
          under = under || std::hypot(r.x - o.x, r.y - o.y) <= o.radius + 0.02;
        if (r.gone || under || u01(rng) < 0.1)
          continue;  // gone, under the arm (all of it or part: not found), or missed
        const double m = u01(rng);
        std::string type = r.type;
        if (m < 0.03)
          type = "unknown";
        else if (m < 0.05)
          type = types[(std::find(types.begin(), types.end(), r.type) - types.begin() + 1) % types.size()];
        dets.push_back(Detection{ type, r.x + noise(rng), r.y + noise(rng), 0.0, type == "unknown" ? 0.0f : 1.0f });
      }
      if (u01(rng) < 0.02)  // a ghost for one frame
        dets.push_back(Detection{ types[rng() % types.size()], ux(rng), uy(rng), 0.0, 1.0 });
      for (const auto& c : wm.update(dets, shadow))
      {
        if (c.kind == Change::ADD)
        {
          ++adds;
          bool there = false;
          for (const auto& r : real)
            there = there || (!r.gone && r.type == c.type && std::hypot(r.x - c.x, r.y - c.y) < 0.01);
          if (!there)
            why += " invented " + c.object + " at frame " + std::to_string(f) + ";";
        }
        else if (c.kind == Change::DELETE)
        {
          ++deletes;
          deleted_at = f;
        }
        if (std::getenv("PROPERTY_TRACE") && std::atoi(std::getenv("PROPERTY_TRACE")) == seed)  // one case's changes
          std::cout << "frame " << f << ": " << c.kind << " " << c.object << " (" << c.x << ", " << c.y << ") shadow "
                    << (shadow.empty() ? std::string("-") : std::to_string(shadow[0].x) + "," + std::to_string(shadow[0].y) + " r " + std::to_string(shadow[0].radius)) << std::endl;
      }
    }
    const int kept = n - (leaves >= 0 ? 1 : 0);
    int found = 0;
    for (const auto& r : real)
      for (const auto& kv : wm.objects())
        found += !r.gone && kv.second.type == r.type && std::hypot(kv.second.x - r.x, kv.second.y - r.y) < 0.01;
    EXPECT_EQ(why, "") << "seed " << seed;
    EXPECT_EQ(adds, n) << "seed " << seed << ": one Add per object, no second one";
    EXPECT_EQ(found, kept) << "seed " << seed << ": every object still there is known where it is";
    EXPECT_EQ(static_cast<int>(wm.objects().size()), kept) << "seed " << seed;
    EXPECT_EQ(deletes, leaves >= 0 ? 1 : 0) << "seed " << seed << ": only the one that left is deleted";
    if (leaves >= 0)  // soon: after delete_frames frames not seen, or once the arm has moved off it
      EXPECT_LE(deleted_at, 100 + p.delete_frames + 45) << "seed " << seed;
  }
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
