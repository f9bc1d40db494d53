// TLRPS's core without ROS (Tlrps): the update protocol with CSR (homing first, the first update full
// and only after the arm is home and the scene was seen, incremental updates only when something
// changed, a full one again on request), and the refusal of malformed input, against the real plant.
#include <algorithm>
#include <gtest/gtest.h>

#include <workcell_geometry/testing.h>
#include <workcell_sim/plant.h>

#include "tlrps_control/tlrps.h"

#include <cmath>
#include <deque>
#include <limits>
#include <set>

using namespace tlrps_control;

namespace
{
struct Harness
{
  workcell_geometry::test::Description d;
  workcell_sim::Plant plant{ d.arm, d.types, d.wc };
  std::vector<std::string> errors, infos;
  std::unique_ptr<Tlrps> tlrps;
  std::vector<UpdateOut> updates;
  std::vector<TaskReport> reports;
  std::uint32_t trajectories = 0, gripper_commands = 0, frame = 0;
  double t = 0.0;
  double picture_latency = 0.0;  // s from a picture's instant until TLRPS has it (camera and classifier)
  double offset_y = 0.0;         // added to every detection's y (a camera's error)
  std::deque<workcell_lcm::Workspace> pictures;  // taken, not yet arrived

  explicit Harness(TlrpsParams p = TlrpsParams())
  {
    respawn(p);
  }

  /** @brief A new Tlrps in place of the old (the node killed and started again), logging here. */
  void respawn(TlrpsParams p = TlrpsParams())
  {
    TlrpsLog log;
    log.info = [this](const std::string& s) { infos.push_back(s); };
    log.error = [this](const std::string& s) { errors.push_back(s); };
    tlrps = std::make_unique<Tlrps>(d.arm, d.types, d.wc, p, log);
  }

  workcell_lcm::Workspace picture()
  {
    workcell_lcm::Workspace ws;
    ws.frame = ++frame;
    ws.utime = static_cast<std::int64_t>(t * 1e6);
    for (const auto& kv : plant.objects())
      if (!kv.second.held)
        ws.detections.push_back(
            workcell_lcm::Detection{ kv.second.type, kv.second.position.x(), kv.second.position.y() + offset_y, kv.second.theta, 1.0 });
    return ws;
  }

  void feedback()
  {
    std::vector<std::string> names;
    std::vector<double> q;
    const auto s = plant.arm();
    for (std::size_t j = 0; j < d.arm.axes().size(); ++j)
    {
      names.push_back(d.arm.axes()[j].name);
      q.push_back(s.q[j]);
    }
    names.push_back(d.arm.finger().name);
    q.push_back(s.finger);
    std::string why;
    ASSERT_TRUE(tlrps->joints(names, q, &why, t)) << why;
    tlrps->status(plant.moving() || plant.fingersMoving(), plant.forceSwitch(), plant.stoppedBy().object, trajectories,
                  gripper_commands);
  }

  /** @brief The plant, the camera at 10 Hz (camera: false, none) and the loop at 100 Hz for `seconds`. */
  void run(double seconds, bool camera = true)
  {
    const double end = t + seconds;
    for (int k = 1; t < end; ++k)
    {
      plant.step(0.005);
      t += 0.005;
      if (camera && k % 20 == 0)
        pictures.push_back(picture());
      while (!pictures.empty() && pictures.front().utime * 1e-6 <= t - picture_latency + 1e-9)
      {
        tlrps->frame(pictures.front());
        pictures.pop_front();
      }
      if (k % 2 == 0)
      {
        feedback();
        std::vector<ArmCommand> out;
        TaskReport r;
        UpdateOut u;
        if (tlrps->tick(t, true, &out, &r, &u))
          reports.push_back(r);
        if (u.seq > 0)
          updates.push_back(u);
        for (const auto& c : out)
          if (c.kind == ArmCommand::GRIPPER)
          {
            ++gripper_commands;
            plant.setGripper(c.opening);
          }
          else
          {
            ++trajectories;
            if (c.kind == ArmCommand::STOP)
              plant.stop();
            else
              plant.followTrajectory(c.points);
          }
      }
    }
  }

  int count(Change::Kind kind, const UpdateOut& u) const
  {
    int n = 0;
    for (const auto& c : u.changes)
      n += c.kind == kind ? 1 : 0;
    return n;
  }
};
}  // namespace

namespace
{
/** @brief A put-at of `object` to (x, y), as CSR sends it. */
TaskCommand putAt(std::uint32_t id, const std::string& object, double x, double y)
{
  TaskCommand c;
  c.id = id;
  c.source = "csr";
  c.verb = TaskCommand::PUT_AT;
  c.object = object;
  c.x = x;
  c.y = y;
  return c;
}

/** @brief The restart tests' command: box-1 to the scrap area. */
TaskCommand boxToScrap()
{
  return putAt(7, "box-1", 0.10, -0.245);
}

/** @brief The restart tests' end: the command sent again (id 8) puts the held box where it was to go. */
void sendAgainAndPutDown(Harness& h, TaskCommand c, std::size_t reports)
{
  TaskReport r;
  c.id = 8;
  if (!h.tlrps->command(c, true, h.t, &r))
    for (int k = 0; k < 1200 && h.reports.size() == reports + 1; ++k)
      h.run(0.05);
  ASSERT_EQ(h.reports.size(), reports + 2);
  EXPECT_EQ(h.reports.back().outcome, TaskReport::DONE) << h.reports.back().detail;
  const auto& box = h.plant.objects().at("box-1");
  EXPECT_NEAR(box.position.x(), c.x, 0.01);
  EXPECT_NEAR(box.position.y(), c.y, 0.01);
}
}  // namespace

TEST(Tlrps, TheWorldModelGateIsAtMostHalfTheCompartmentPitch)
{
  workcell_geometry::test::Description d;
  const WorldModelParams bin = worldModelParams(WorldModelParams(), d.types, d.wc);
  EXPECT_DOUBLE_EQ(bin.gate, 0.03);   // the default bin's 6 cm pitch: the default gate
  EXPECT_EQ(bin.symmetry.size(), d.types.size());
  workcell_description::Workcell board = d.wc;
  board.pitch_x = board.pitch_y = 0.019;   // large.yaml's breadboard
  EXPECT_DOUBLE_EQ(worldModelParams(WorldModelParams(), d.types, board).gate, 0.0095);
}

TEST(Tlrps, TheFirstUpdateIsFullAndComesOnlyOnceTheArmIsHomeAndTheSceneWasSeen)
{
  Harness h;
  h.plant.addObject("box", 0.0, -0.20, 0.0);
  h.plant.addObject("cylinder", 0.10, -0.22, 0.0);
  ArmState away = h.plant.arm();
  away.q[0] = 0.6;
  h.plant.setArm(away);  // not at home: TLRPS homes it first
  h.run(0.3);
  EXPECT_FALSE(h.tlrps->homed());
  EXPECT_TRUE(h.updates.empty()) << "no update while the arm is on its way home";
  h.run(20.0);
  ASSERT_TRUE(h.tlrps->homed());
  ASSERT_FALSE(h.updates.empty());
  const UpdateOut& first = h.updates.front();
  EXPECT_TRUE(first.full);
  EXPECT_EQ(first.seq, 1u);
  ASSERT_FALSE(first.changes.empty());
  EXPECT_EQ(first.changes.front().object, "workcell");
  EXPECT_EQ(h.count(Change::ADD, first), 3) << "the workcell and the two objects";
  EXPECT_GT(first.stamp_utime, 0) << "stamped with the frame it describes";
  EXPECT_TRUE(h.reports.empty()) << "homing is the executor's own: nobody is told";
}

TEST(Tlrps, PicturesTakenBeforeTheArmWasHomeDoNotCountTowardTheFirstUpdate)
{
  // far faster than real time, pictures arrive seconds of plant time late: those that come first after
  // the arm is home were taken while it was still over the bin, where the arm's poses hide what is
  // under them. Counted, the first full update lacked the hidden objects, and CSR, told the
  // compartments were empty, sent a spare into one that was full.
  Harness h;
  h.picture_latency = 3.0;
  ArmState away = h.plant.arm();
  away.q[0] = 0.6;
  const Eigen::Vector3d under = h.d.arm.forward(away).at("tool_link").translation();
  h.plant.addObject("box", 0.0, -0.20, 0.0);
  h.plant.addObject("cylinder", under.x(), under.y(), 0.0);  // below the arm until it goes home
  h.plant.setArm(away);
  h.run(30.0);
  ASSERT_TRUE(h.tlrps->homed());
  ASSERT_FALSE(h.updates.empty());
  const UpdateOut& first = h.updates.front();
  EXPECT_TRUE(first.full);
  EXPECT_EQ(h.count(Change::ADD, first), 3) << "the workcell and both objects, the one the arm hid included";
  for (const auto& u : h.updates)
    if (&u != &first)
      EXPECT_EQ(h.count(Change::ADD, u), 0) << "no object comes after the first update: update " << u.seq;
}

TEST(Tlrps, NoUpdateWithoutAChangeAndAFullOneOnRequest)
{
  TlrpsParams p;
  p.home_at_start = false;
  Harness h(p);
  h.plant.addObject("box", 0.0, -0.20, 0.0);
  h.run(2.0);
  ASSERT_EQ(h.updates.size(), 1u) << "the full update, then nothing: nothing changed";
  h.plant.addObject("cylinder", 0.10, -0.22, 0.0);
  h.run(2.0);
  ASSERT_EQ(h.updates.size(), 2u);
  EXPECT_FALSE(h.updates[1].full);
  ASSERT_EQ(h.updates[1].changes.size(), 1u);
  EXPECT_EQ(h.updates[1].changes[0].kind, Change::ADD);
  EXPECT_EQ(h.updates[1].changes[0].type, "cylinder");
  h.tlrps->requestFull();
  h.run(0.1);
  ASSERT_EQ(h.updates.size(), 3u);
  EXPECT_TRUE(h.updates[2].full);
  EXPECT_EQ(h.count(Change::ADD, h.updates[2]), 3);
  EXPECT_EQ(h.updates[2].seq, 3u) << "one sequence for full and incremental updates";
}

namespace
{
/** @brief The plant's health flags into TLRPS, as arm_sim's /workcell/health does. */
void sendHealth(Harness& h)
{
  std::vector<std::string> ids;
  std::vector<bool> ok;
  for (const auto& kv : h.plant.health())
  {
    ids.push_back(kv.first);
    ok.push_back(kv.second);
  }
  std::string why;
  ASSERT_TRUE(h.tlrps->health(ids, ok, &why)) << why;
}

int fails(const Harness& h, std::size_t from)
{
  int n = 0;
  for (std::size_t i = from; i < h.updates.size(); ++i)
    for (const auto& c : h.updates[i].changes)
      n += c.kind == Change::FAIL && !h.updates[i].full ? 1 : 0;
  return n;
}
}  // namespace

TEST(Tlrps, AComponentThatBreaksWhereItIsIsAFailOnceTheCameraSeesItStillThere)
{
  TlrpsParams p;
  p.home_at_start = false;
  Harness h(p);
  const auto* cpt = h.d.wc.compartment("compartment-1-1");
  ASSERT_NE(cpt, nullptr);
  const std::string id = h.plant.addObject(cpt->accepts.front(), cpt->x, cpt->y, 0.0);
  h.run(2.0);
  sendHealth(h);
  const std::size_t before = h.updates.size();
  h.plant.breakObject(id);
  sendHealth(h);
  h.run(0.1, false);
  EXPECT_EQ(fails(h, before), 0) << "no Fail before the camera has seen the component still there";
  h.run(1.0);
  ASSERT_EQ(fails(h, before), 1);
  EXPECT_EQ(h.updates.back().changes.back().object, "compartment-1-1");
  // a new subscriber learns of it from the full update
  h.tlrps->requestFull();
  h.run(0.1, false);
  ASSERT_TRUE(h.updates.back().full);
  EXPECT_EQ(h.count(Change::FAIL, h.updates.back()), 1);
}

TEST(Tlrps, AWorkingComponentTakenAwayIsADeleteAndNoFail)
{
  TlrpsParams p;
  p.home_at_start = false;
  Harness h(p);
  const auto* cpt = h.d.wc.compartment("compartment-1-1");
  const std::string id = h.plant.addObject(cpt->accepts.front(), cpt->x, cpt->y, 0.0);
  h.run(2.0);
  sendHealth(h);
  const std::size_t before = h.updates.size();
  h.plant.removeObject(id);  // a person takes it away: the compartment stops operating
  sendHealth(h);
  h.run(3.0);
  EXPECT_EQ(fails(h, before), 0);
  int deletes = 0;
  for (std::size_t i = before; i < h.updates.size(); ++i)
    deletes += h.count(Change::DELETE, h.updates[i]);
  EXPECT_EQ(deletes, 1);
  h.tlrps->requestFull();
  h.run(0.1, false);
  EXPECT_EQ(h.count(Change::FAIL, h.updates.back()), 0) << "nor in the full update";
}

TEST(Tlrps, APictureIsReadWithTheArmWhereItWasWhenItWasTaken)
{
  // pictures arrive late (the camera's and the classifier's latency, many arm poses at a high
  // real-time factor): one that lacks an object the arm hid then deletes nothing, though the arm has
  // moved on; one taken with the arm away that lacks it does
  TlrpsParams p;
  p.home_at_start = false;
  Harness h(p);
  const std::string id = h.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  h.run(1.0);
  ASSERT_EQ(h.tlrps->frames() > 0, true);
  h.t += 0.5;
  h.plant.setArm(h.d.at(0.10, 0.20, 0.06));  // the hand over it
  h.feedback();
  const double hidden_at = h.t;
  h.t += 1.0;
  h.plant.setArm(h.d.at(0.10, -0.20, 0.10));  // and then far from it
  h.feedback();
  workcell_lcm::Workspace late = h.picture();
  late.utime = static_cast<std::int64_t>(hidden_at * 1e6);
  late.detections.erase(std::remove_if(late.detections.begin(), late.detections.end(),
                                       [](const workcell_lcm::Detection& d) { return d.type == "cylinder"; }),
                        late.detections.end());
  for (int k = 0; k < 2 * p.world_model.delete_frames; ++k)
    h.tlrps->frame(late);
  std::vector<ArmCommand> out;
  TaskReport r;
  UpdateOut u;
  h.tlrps->tick(h.t, true, &out, &r, &u);
  EXPECT_EQ(h.count(Change::DELETE, u), 0) << "hidden when the picture was taken";
  h.t += 3.0;  // seconds on, the arm still far
  h.feedback();
  workcell_lcm::Workspace now = late;
  now.utime = static_cast<std::int64_t>(h.t * 1e6);
  for (int k = 0; k < p.world_model.delete_frames; ++k)
    h.tlrps->frame(now);
  UpdateOut u2;
  h.tlrps->tick(h.t + 0.01, true, &out, &r, &u2);
  EXPECT_EQ(h.count(Change::DELETE, u2), 1) << "in plain view, and not seen";
  (void)id;
}

TEST(Tlrps, AComponentTheArmLiftsOutIsNoFail)
{
  Harness h;  // homes at start, as the node does
  const auto* cpt = h.d.wc.compartment("compartment-1-1");
  h.plant.addObject(cpt->accepts.front(), cpt->x, cpt->y, 0.0);
  h.run(20.0);
  ASSERT_TRUE(h.tlrps->homed());
  sendHealth(h);
  const std::size_t before = h.updates.size();
  ASSERT_EQ(h.tlrps->model().objects().size(), 1u);
  TaskCommand c = putAt(1, h.tlrps->model().objects().begin()->first, 0.05, 0.20);
  TaskReport r;
  ASSERT_FALSE(h.tlrps->command(c, true, h.t, &r)) << r.detail;
  for (int k = 0; k < 600 && h.reports.empty(); ++k)
  {
    h.run(0.1);
    sendHealth(h);  // the flag drops as the arm lifts the component out
  }
  ASSERT_EQ(h.reports.size(), 1u);
  EXPECT_EQ(h.reports[0].outcome, TaskReport::DONE) << h.reports[0].detail;
  h.run(2.0);
  EXPECT_EQ(fails(h, before), 0);
}

TEST(Tlrps, MalformedInputIsRefusedWithTheReasonAndChangesNothing)
{
  TlrpsParams p;
  p.home_at_start = false;
  Harness h(p);
  h.plant.addObject("box", 0.0, -0.20, 0.0);
  h.run(2.0);
  const auto objects = h.tlrps->model().objects().size();

  workcell_lcm::Workspace bad = h.picture();
  bad.detections.push_back(workcell_lcm::Detection{ "box", std::numeric_limits<double>::quiet_NaN(), 0.1, 0.0, 1.0 });
  bad.detections.push_back(workcell_lcm::Detection{ "hexagon", 0.05, -0.1, 0.0, 1.0 });
  for (int k = 0; k < 10; ++k)
    h.tlrps->frame(bad);
  EXPECT_EQ(h.tlrps->model().objects().size(), objects);
  ASSERT_GE(h.errors.size(), 2u);
  EXPECT_NE(h.errors[0].find("non-finite"), std::string::npos) << h.errors[0];
  EXPECT_NE(h.errors[1].find("unknown component type 'hexagon'"), std::string::npos) << h.errors[1];

  std::string why;
  EXPECT_FALSE(h.tlrps->health({ "compartment-1-1", "compartment-1-2" }, { true }, &why));
  EXPECT_NE(why.find("2 compartments and 1 flags"), std::string::npos) << why;
  EXPECT_TRUE(h.tlrps->health({ "compartment-9-9" }, { false }, &why));
  EXPECT_NE(h.errors.back().find("unknown compartment 'compartment-9-9'"), std::string::npos) << h.errors.back();
  EXPECT_FALSE(h.tlrps->joints({ "a", "b" }, { 0.0 }, &why));
  EXPECT_NE(why.find("2 names and 1 positions"), std::string::npos) << why;

  TaskReport r;
  TaskCommand c;
  c.id = 7;
  c.source = "csr";
  c.object = "box-99";
  c.compartment = "compartment-1-1";
  ASSERT_TRUE(h.tlrps->command(c, true, h.t, &r));
  EXPECT_EQ(r.outcome, TaskReport::REJECTED);
  EXPECT_EQ(r.command_id, 7u);
  EXPECT_NE(r.detail.find("unknown object"), std::string::npos) << r.detail;
  EXPECT_FALSE(h.tlrps->executor().busy());
}

TEST(Tlrps, ACommandBeforeTheArmIsHomeIsRefused)
{
  Harness h;  // homes at start; no tick has run yet
  h.plant.addObject("box", 0.0, -0.20, 0.0);
  h.tlrps->frame(h.picture());
  h.feedback();
  TaskReport r;
  TaskCommand c;
  c.id = 3;
  c.source = "csr";
  c.verb = TaskCommand::PUT_AT;
  c.object = "box-1";
  c.x = 0.1;
  c.y = 0.1;
  // the world model has not added it yet either way: what matters is that nothing moves
  ASSERT_TRUE(h.tlrps->command(c, true, 0.0, &r));
  EXPECT_EQ(r.outcome, TaskReport::REJECTED);
  EXPECT_FALSE(h.tlrps->executor().busy());
}


TEST(Tlrps, ARestartedTlrpsCarriesOnFromItsStateWithTheSameIdsAndWhatTheHandHolds)
{
  Harness h;
  h.plant.addObject("box", 0.15, 0.195, 0.0);
  h.plant.addObject("cylinder", 0.05, 0.195, 0.0);
  h.run(20.0);
  ASSERT_FALSE(h.updates.empty());
  std::set<std::string> before;
  for (const auto& kv : h.tlrps->model().objects())
    before.insert(kv.first);
  ASSERT_EQ(before, (std::set<std::string>{ "box-1", "cylinder-1" }));
  TaskCommand c = boxToScrap();
  TaskReport r;
  ASSERT_FALSE(h.tlrps->command(c, true, h.t, &r)) << r.detail;
  for (int k = 0; k < 600 && h.plant.held().empty(); ++k)
    h.run(0.05);
  ASSERT_FALSE(h.plant.held().empty()) << "the box never came into the hand";
  h.run(0.5);  // on its way
  const std::string text = h.tlrps->state(h.t, "run 1");

  // the node dies (kill -9); another starts on the same arm, which stopped where it was
  h.plant.stop();
  h.respawn();
  std::string why;
  EXPECT_FALSE(h.tlrps->restore(text, h.t, 1e9, "run 2", &why));
  EXPECT_NE(why.find("another workcell"), std::string::npos) << why;
  EXPECT_FALSE(h.tlrps->restore(text, h.t - 10.0, 1e9, "run 1", &why)) << "written after now: another run";
  EXPECT_FALSE(h.tlrps->restore(text + "garbage 1 2\n", h.t, 1e9, "run 1", &why));
  EXPECT_NE(why.find("malformed"), std::string::npos) << why;
  EXPECT_TRUE(h.tlrps->model().objects().empty()) << "nothing kept of a state refused";
  ASSERT_TRUE(h.tlrps->restore(text, h.t + 1.0, 1e9, "run 1", &why)) << why;
  h.t += 1.0;
  const std::size_t reports = h.reports.size(), updates = h.updates.size();
  h.run(30.0);
  // the interrupted command: one report, to be sent again; the hand still holds the box
  ASSERT_EQ(h.reports.size(), reports + 1);
  const TaskReport& again = h.reports.back();
  EXPECT_EQ(again.command_id, 7u);
  EXPECT_EQ(again.source, "csr");
  EXPECT_EQ(again.outcome, TaskReport::REJECTED);
  EXPECT_EQ(again.rejection, TaskReport::NOT_READY);
  EXPECT_EQ(again.held, "box-1") << again.detail;
  // the first update of the new TLRPS is full, under the same ids
  ASSERT_GT(h.updates.size(), updates);
  EXPECT_TRUE(h.updates[updates].full);
  std::set<std::string> after;
  for (const auto& ch : h.updates[updates].changes)
    if (ch.kind == Change::ADD && ch.object != "workcell")
      after.insert(ch.object);
  EXPECT_EQ(after, before);
  // the command sent again puts the held box where it was to go
  sendAgainAndPutDown(h, c, reports);
  // a new object continues the numbering: no id is used twice in the run (put there once the arm,
  // idle, has gone home: ~home_idle)
  h.run(5.0);
  h.plant.addObject("box", 0.05, -0.245, 0.0);
  h.run(3.0);
  EXPECT_TRUE(h.tlrps->model().find("box-2") != nullptr);
}

TEST(Tlrps, ARestartedTlrpsTakesOverWhatTheFingersClosedOnBeforeItsPredecessorKnew)
{
  // killed between the plant's grasp and the gripper's answer: the state file has the command under
  // way and no hand. (restart.test under load: the world model, not seeing the part on the table,
  // deleted the part in the hand.)
  Harness h;
  h.plant.addObject("box", 0.15, 0.195, 0.0);
  h.plant.addObject("cylinder", 0.05, 0.195, 0.0);
  h.run(20.0);
  TaskCommand c = boxToScrap();
  TaskReport r;
  ASSERT_FALSE(h.tlrps->command(c, true, h.t, &r)) << r.detail;
  std::string text = h.tlrps->state(h.t, "run 1");
  for (int k = 0; k < 6000 && h.plant.held().empty(); ++k)
  {
    text = h.tlrps->state(h.t, "run 1");  // the last written before the fingers closed
    h.run(0.01);
  }
  ASSERT_EQ(h.plant.held(), "box-1") << "the box never came into the hand";
  ASSERT_EQ(text.find("\nhand "), std::string::npos) << text;
  ASSERT_NE(text.find("\ncommand 7 "), std::string::npos) << text;

  h.plant.stop();
  h.respawn();
  std::string why;
  ASSERT_TRUE(h.tlrps->restore(text, h.t + 1.0, 1e9, "run 1", &why)) << why;
  h.t += 1.0;
  // pictures before the arm has answered (the node's first tick comes after them): not read yet
  for (int k = 0; k < 12; ++k)
  {
    h.t += 0.1;
    h.tlrps->frame(h.picture());
  }
  ASSERT_TRUE(h.tlrps->model().find("box-1") != nullptr) << "the box in the hand deleted before the arm answered";
  const std::size_t reports = h.reports.size(), updates = h.updates.size();
  h.run(30.0);
  ASSERT_EQ(h.reports.size(), reports + 1);
  const TaskReport& again = h.reports.back();
  EXPECT_EQ(again.outcome, TaskReport::REJECTED);
  EXPECT_EQ(again.rejection, TaskReport::NOT_READY);
  EXPECT_EQ(again.held, "box-1") << again.detail;
  EXPECT_NE(again.detail.find("the hand holds box-1"), std::string::npos) << again.detail;
  EXPECT_EQ(h.tlrps->executor().held(), "box-1");
  ASSERT_GT(h.updates.size(), updates);
  for (std::size_t k = updates; k < h.updates.size(); ++k)
    for (const auto& ch : h.updates[k].changes)
      EXPECT_FALSE(ch.kind == Change::DELETE && ch.object == "box-1") << "the box in the hand deleted";
  // the command sent again puts the held box where it was to go
  sendAgainAndPutDown(h, c, reports);
  // an object far from the tool point is not taken for one between the fingers
  EXPECT_FALSE(h.tlrps->executor().adoptGrasp("cylinder-1", h.plant.arm(), &why));
  EXPECT_NE(why.find("not between the fingers"), std::string::npos) << why;
}

// DISABLED: a known failure, not fixed (README, the mission figure, session 12): the world model 1 to
// 1.5 mm off in y makes TLRPS choose a grasp along 120 degrees, and the plant stops the left finger
// against the bin one step into the closing (FAILED_GRASP). Run it with --gtest_also_run_disabled_tests.
// wearout, seed 2 (session 12): 15 to 19 FAILED_GRASP a run on the initial triangle of compartment-2-1.
// The triangle (34 mm a side) leaves 3 mm a side for clearances in its 52 mm compartment. Bullet in
// metres read a finger corner 2 mm into a wall as clear of it, TLRPS took that grasp, and the arm
// stopped against the wall as the fingers closed (session 13: Bullet in decimetres). Now: with the
// world model up to a millimetre off the triangle is taken (the narrowest opening is among those
// tried); 1.5 mm off there is no room for the fingers by the world model, and TLRPS says so before
// any motion, never a failed grasp.
TEST(Tlrps, ATriangleInItsTightCompartmentIsTakenOrRefusedBeforeAnyMotionNeverAFailedGrasp)
{
  for (double dy : { -0.0015, -0.001, 0.0, 0.001, 0.0015 })
  {
    Harness h;
    h.offset_y = dy;
    const auto* cpt = h.d.wc.compartment("compartment-2-1");
    h.plant.addObject("triangle", cpt->x, cpt->y, 0.0);
    h.run(20.0);
    ASSERT_EQ(h.tlrps->model().objects().size(), 1u);
    TaskCommand c = putAt(1, h.tlrps->model().objects().begin()->first, 0.051, -0.245);
    TaskReport r;
    const auto trajectories = h.trajectories;
    if (h.tlrps->command(c, true, h.t, &r))
    {
      EXPECT_GT(std::abs(dy), 0.0012) << "refused with the model " << dy << " m off: " << r.detail;
      EXPECT_EQ(r.outcome, TaskReport::UNREACHABLE_OBJECT) << r.detail;
      EXPECT_NE(r.detail.find("would touch bin"), std::string::npos) << r.detail;
      EXPECT_EQ(h.trajectories, trajectories) << "no motion";
      continue;
    }
    for (int k = 0; k < 600 && h.reports.empty(); ++k)
      h.run(0.1);
    ASSERT_EQ(h.reports.size(), 1u) << dy;
    EXPECT_EQ(h.reports[0].outcome, TaskReport::DONE) << "the model " << dy << " m off in y: " << h.reports[0].detail;
  }
}

// busy, predictive, seed 2 (session 20): the initial triangle of compartment-2-1 added 1 to 1.5 mm off by
// truth_vision's noise; its grasp across 90 degrees came down on it, and every other "would touch bin"
// for the rest of the run (24 UNREACHABLE_OBJECT), the model keeping the pose it was added with. Now
// its pose is the mean of its detections: added 1.5 mm off, later seen where it is, it is taken.
TEST(Tlrps, ATriangleAddedOffByANoisyFirstLookIsTakenOnceItIsSeenWhereItIs)
{
  Harness h;
  h.offset_y = 0.0015;
  const auto* cpt = h.d.wc.compartment("compartment-2-1");
  h.plant.addObject("triangle", cpt->x, cpt->y, 0.0);
  h.run(20.0);
  ASSERT_EQ(h.tlrps->model().objects().size(), 1u);
  EXPECT_NEAR(h.tlrps->model().objects().begin()->second.y, cpt->y + 0.0015, 0.0001) << "added where it was seen";
  h.offset_y = 0.0;  // then seen where it is: 100 pictures, the mean of the latest 30
  h.run(10.0);
  EXPECT_NEAR(h.tlrps->model().objects().begin()->second.y, cpt->y, 0.0002);
  TaskCommand c = putAt(1, h.tlrps->model().objects().begin()->first, 0.051, -0.245);
  TaskReport r;
  ASSERT_FALSE(h.tlrps->command(c, true, h.t, &r)) << r.detail;
  for (int k = 0; k < 600 && h.reports.empty(); ++k)
    h.run(0.1);
  ASSERT_EQ(h.reports.size(), 1u);
  EXPECT_EQ(h.reports[0].outcome, TaskReport::DONE) << h.reports[0].detail;
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
