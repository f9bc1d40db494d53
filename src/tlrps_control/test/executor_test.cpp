// The executor's decisions on a scripted world, no master: the real plant is the arm, a perfect
// overhead "camera" (the plant's objects, minus what the arm hides) feeds the real world model, and
// the test scripts what happens to the world while a command runs.
#include <map>
#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <iostream>
#include <functional>
#include <limits>
#include <random>

#include "tlrps_control/executor.h"
#include <workcell_geometry/testing.h>
#include <workcell_sim/plant.h>

using namespace tlrps_control;
using workcell_sim::Plant;
using workcell_sim::PlantObject;
using workcell_sim::PlantParams;

namespace
{
/** @brief A plant that lets the test put objects anywhere, even into the working hand. */
PlantParams anywhere()
{
  PlantParams p;
  p.hand_clearance = -1.0;
  return p;
}

struct Cell
{
  workcell_geometry::test::Description d{ "" };
  Plant plant{ d.arm, d.types, d.wc, anywhere() };
  WorldModel model;
  std::unique_ptr<Executor> exec;
  double t = 0.0;
  bool camera = true;       // false: the world model gets no frames (the camera is blind)
  double camera_noise = 0.0;  // m, standard deviation of the detections' x and y
  std::mt19937 rng{ 5 };
  std::uint32_t trajectories = 0, gripper_commands = 0;
  std::vector<TaskReport> reports;
  std::vector<Change> changes;
  int stops = 0;
  int drop_trajectories = 0;  // the next n trajectories are lost on the way (the arm never hears of them)
  double trajectory_delay = 0.0;  // s of plant time each trajectory takes to reach the arm (a busy machine)
  double wall_per_second = -1.0;  // wall-clock s per s of plant time (0.01: 100 x real time); < 0: unknown
  std::deque<std::pair<double, ArmCommand>> in_flight;  // trajectories on their way, by when they arrive
  std::vector<ArmCommand> delivered;                    // every trajectory the arm received, in order
  double status_lag = 0.0;  // s of plant time by which the arm's count of trajectories reaches TLRPS late
  int tick_every = 2;       // plant steps of 5 ms between two ticks of the executor (far faster than real
                            // time a tick of a few wall ms is a second of plant time or more)
  std::deque<std::pair<double, std::uint32_t>> counts;  // the count as it was, by time

  explicit Cell(const ExecutorParams& params = ExecutorParams(), const std::string& scenario = "") : d(scenario)
  {
    exec = std::make_unique<Executor>(d.arm, d.types, d.wc, model, params);
    plant.setArm(exec->home());
  }

  ArmFeedback feedback() const
  {
    ArmFeedback fb;
    fb.valid = true;
    fb.state = plant.arm();
    fb.moving = plant.moving() || plant.fingersMoving();
    fb.force_switch = plant.forceSwitch();
    fb.stopped_by = plant.stoppedBy().object;
    fb.stopped_link = plant.stoppedBy().link;
    fb.trajectories = trajectories;
    for (const auto& k : counts)
      if (k.first <= t - status_lag + 1e-9)
        fb.trajectories = k.second;
    fb.gripper_commands = gripper_commands;
    fb.wall = wall_per_second >= 0.0 ? t * wall_per_second : -1.0;
    return fb;
  }

  void deliver(const ArmCommand& c)
  {
    ++trajectories;
    delivered.push_back(c);
    if (c.kind == ArmCommand::STOP)
    {
      ++stops;
      plant.stop();
    }
    else
      plant.followTrajectory(c.points);
  }

  void apply(const std::vector<ArmCommand>& out)
  {
    for (const auto& c : out)
    {
      if (c.kind == ArmCommand::GRIPPER)
      {
        ++gripper_commands;
        plant.setGripper(c.opening);
        continue;
      }
      if (c.kind == ArmCommand::TRAJECTORY && drop_trajectories > 0)
      {
        --drop_trajectories;
        continue;
      }
      if (trajectory_delay > 0.0)
        in_flight.emplace_back(t + trajectory_delay, c);
      else
        deliver(c);
    }
  }

  void frame()
  {
    std::vector<Detection> dets;
    for (const auto& kv : plant.objects())
      if (!kv.second.held)
      {
        std::normal_distribution<double> n(0.0, camera_noise > 0.0 ? camera_noise : 1e-12);
        dets.push_back(Detection{ kv.second.type, kv.second.position.x() + n(rng), kv.second.position.y() + n(rng),
                                  kv.second.theta, 1.0 });
      }
    model.update(dets, exec->occluders(plant.arm()));
  }

  /** @brief Run the plant, the camera at 10 Hz and the executor at 100 Hz for `seconds`, or until
   *  `until` is true; `script` is called every step. Returns when a report came (true) or time ran out. */
  bool run(double seconds, const std::function<void()>& script = nullptr)
  {
    const std::size_t before = reports.size();
    const double end = t + seconds;
    int k = 0;
    while (t < end)
    {
      plant.step(0.005);
      t += 0.005;
      ++k;
      while (!in_flight.empty() && in_flight.front().first <= t + 1e-9)
      {
        deliver(in_flight.front().second);
        in_flight.pop_front();
      }
      if (status_lag > 0.0)
      {
        counts.emplace_back(t, trajectories);
        while (counts.size() > 1 && counts[1].first <= t - status_lag)
          counts.pop_front();
      }
      if (script)
        script();
      if (camera && k % 20 == 0)
        frame();
      if (k % tick_every == 0)
      {
        std::vector<ArmCommand> out;
        TaskReport r;
        if (exec->tick(feedback(), t, &out, &r, &changes))
          reports.push_back(r);
        apply(out);
      }
      if (reports.size() > before)
        return true;
    }
    return false;
  }

  /** @brief Submit; a report that comes at once is returned, else the command runs until reported. */
  TaskReport command(int verb, const std::string& object, const std::string& compartment, double x = 0.0,
                     double y = 0.0, double seconds = 60.0, const std::function<void()>& script = nullptr)
  {
    TaskCommand c;
    c.id = static_cast<std::uint32_t>(reports.size() + 1);
    c.source = "csr";
    c.verb = verb;
    c.object = object;
    c.compartment = compartment;
    c.x = x;
    c.y = y;
    TaskReport r;
    if (exec->submit(c, feedback(), t, &r))
    {
      reports.push_back(r);
      return r;
    }
    if (!run(seconds, script))
    {
      r.outcome = TaskReport::REJECTED;
      r.detail = "the test timed out";
      return r;
    }
    return reports.back();
  }

  /** @brief The world model's id of the plant object `plant_id` once the camera has seen it for a second. */
  std::string seen(const std::string& plant_id)
  {
    run(1.0);
    return modelId(plant_id);
  }

  /** @brief The world model's id of the plant object `plant_id`: the nearest object of its type. */
  std::string modelId(const std::string& plant_id) const
  {
    const PlantObject& p = plant.objects().at(plant_id);
    std::string best;
    double bd = 0.02;
    for (const auto& kv : model.objects())
    {
      const double dd = std::hypot(kv.second.x - p.position.x(), kv.second.y - p.position.y());
      if (kv.second.type == p.type && dd < bd)
      {
        bd = dd;
        best = kv.first;
      }
    }
    return best;
  }

  double toolZ() const
  {
    return plant.linkPoses(plant.arm()).at("tool_link").translation().z();
  }
  double fromHome() const
  {
    double e = 0.0;
    for (std::size_t j = 0; j < 5; ++j)
      e = std::max(e, std::abs(plant.arm().q[j] - exec->home().q[j]));
    return e;
  }
};
}  // namespace

TEST(Executor, PutInCarriesAComponentFromTheTableIntoItsCompartment)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string id = c.seen(p);
  ASSERT_FALSE(id.empty());
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  EXPECT_EQ(c.plant.objects().at(p).compartment, "compartment-1-1");
  EXPECT_FALSE(c.plant.objects().at(p).held);
  const auto* cpt = c.d.wc.compartment("compartment-1-1");
  EXPECT_NEAR(c.plant.objects().at(p).position.x(), cpt->x, 0.004);
  EXPECT_NEAR(c.plant.objects().at(p).position.y(), cpt->y, 0.004);
  // the world model moved it without waiting for the camera, and said so
  ASSERT_FALSE(c.changes.empty());
  EXPECT_EQ(c.changes.back().kind, Change::MOVE);
  EXPECT_EQ(c.changes.back().object, id);
  EXPECT_EQ(c.exec->held(), "");
  EXPECT_FALSE(c.exec->busy());
  // its cycle time against the bound of the motions chosen: the plant cannot beat the bound (the same
  // velocity limits), and the command took it within the executor's own overheads
  const auto& cycle = c.exec->lastCycle();
  EXPECT_EQ(cycle.command_id, r.command_id);
  EXPECT_GT(cycle.bound, 1.0) << "a put-in moves the arm for seconds";
  EXPECT_GE(cycle.seconds, cycle.bound * 0.98) << "no command beats the velocity limits";
  EXPECT_LT(cycle.seconds, cycle.bound * 4.0) << "seconds " << cycle.seconds << ", bound " << cycle.bound;
}

TEST(Executor, APieceTheArmNeverHeardOfIsSentAgain)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  c.drop_trajectories = 1;  // the first piece is lost, as when a connection is still coming up
  const TaskReport r = c.command(TaskCommand::PUT_IN, c.modelId(p), "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  EXPECT_EQ(c.drop_trajectories, 0);
  EXPECT_EQ(c.plant.objects().at(p).compartment, "compartment-1-1");
}

TEST(Executor, ATrajectoryLateInPlantTimeButNotInWallTimeIsNotSentAgain)
{
  // at 100 x real time, a machine busy for 40 ms holds a trajectory back 4 s of plant time: the arm gets
  // each one late, and its status says so later still; sent again, the first copy's count looked like
  // the second's, the arm went back up the line it had just come down while the gripper closed
  std::vector<std::size_t> sent;
  for (const double delay : { 0.0, 4.0 })
  {
    Cell c;
    c.wall_per_second = 0.01;
    const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
    const std::string id = c.seen(p);
    c.delivered.clear();
    c.trajectory_delay = delay;
    c.status_lag = delay;
    const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1", 0.0, 0.0, 200.0);
    EXPECT_EQ(r.outcome, TaskReport::DONE) << "delay " << delay << ": " << r.detail;
    EXPECT_EQ(c.plant.objects().at(p).compartment, "compartment-1-1") << delay;
    EXPECT_EQ(c.stops, 0) << delay;
    sent.push_back(c.delivered.size());
  }
  EXPECT_EQ(sent[1], sent[0]) << "each step's trajectory went once, late or not";

  // in real time, the arm follows each trajectory at once but says so 1.5 s later, past the second
  // of wall-clock time after which an unanswered trajectory goes again: the arm moving is its answer
  Cell c;
  c.wall_per_second = 1.0;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string id = c.seen(p);
  c.delivered.clear();
  c.status_lag = 1.5;
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1", 0.0, 0.0, 200.0);
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  EXPECT_EQ(c.delivered.size(), sent[0]) << "the late status did not make a trajectory go again";
}

TEST(Executor, APieceLostInWallTimeIsSentAgainAndAnArmThatNeverAnswersIsGivenUp)
{
  // at 10 x real time, the second of wall-clock time after which a trajectory goes again is 10 s of
  // plant time: longer than the timeout of the motion in plant time, which waits for it
  Cell c;
  c.wall_per_second = 0.1;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string id = c.seen(p);
  c.drop_trajectories = 1;
  TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1", 0.0, 0.0, 200.0);
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  EXPECT_EQ(c.drop_trajectories, 0);
  EXPECT_EQ(c.plant.objects().at(p).compartment, "compartment-1-1");

  c.run(1.0);
  c.drop_trajectories = 1000;  // the arm hears nothing any more
  const double t0 = c.t;
  r = c.command(TaskCommand::PUT_AT, id, "", 0.10, -0.22, 200.0);
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_NE(r.detail.find("did not acknowledge the trajectory, sent 4 times"), std::string::npos) << r.detail;
  EXPECT_NEAR((c.t - t0) * c.wall_per_second, 4.0, 0.1) << "4 s of wall-clock time: 1 s apart, 3 times again";
  EXPECT_EQ(c.drop_trajectories, 1000 - 4) << "4 copies";
  EXPECT_EQ(c.stops, 1) << "then the stop";
}

TEST(Executor, UpAcrossAndDownGoAsOneTrajectoryAndSoDoUpAndHome)
{
  // a put-in: to above the part, down, grasp, [up, across, down], release, [up, home]. Blended, the
  // arm neither stops nor waits for a round trip of messages between the bracketed motions
  std::vector<std::size_t> sent;
  std::vector<double> took;
  for (const bool blend : { false, true })
  {
    ExecutorParams p;
    p.blend = blend;
    p.home_idle = 0.0;  // home within the command, before its report
    Cell c(p);
    const std::string part = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
    const std::string id = c.seen(part);
    c.delivered.clear();
    const double t0 = c.t;
    const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1");
    EXPECT_EQ(r.outcome, TaskReport::DONE) << "blend " << blend << ": " << r.detail;
    EXPECT_EQ(c.plant.objects().at(part).compartment, "compartment-1-1") << blend;
    EXPECT_LT(c.fromHome(), 0.01) << "home at the end";
    sent.push_back(c.delivered.size());
    took.push_back(c.t - t0);
  }
  EXPECT_EQ(sent[1] + 3, sent[0]) << "3 trajectories fewer: across and down joined the lift, home the last lift";
  EXPECT_LE(took[1], took[0] + 1e-9);
}

TEST(Executor, BackToBackCommandsSkipTheTripHomeAndAWaitingArmWaitsAtHome)
{
  // home_idle: the report comes once the part is released and the hand up; the arm goes home only
  // when no command has come for home_idle s. Against home within each command (home_idle 0)
  std::vector<double> took;
  for (const double idle : { 0.0, 1.0 })
  {
    ExecutorParams p;
    p.home_idle = idle;
    Cell c(p);
    const std::string part = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
    const std::string id = c.seen(part);
    const std::string other = c.seen(c.plant.addObject("box", 0.05, 0.245, 0.0));
    const double t0 = c.t;
    TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1");
    ASSERT_EQ(r.outcome, TaskReport::DONE) << idle << ": " << r.detail;
    EXPECT_FALSE(c.exec->busy()) << idle;
    if (idle > 0.0)
      EXPECT_GT(c.fromHome(), 0.05) << "not home: no trip before the report";
    else
      EXPECT_LT(c.fromHome(), 0.01);
    // the next command at once, for a part the waiting arm does not hide: from where the arm is
    r = c.command(TaskCommand::PUT_AT, other, "", 0.15, 0.20);
    ASSERT_EQ(r.outcome, TaskReport::DONE) << idle << ": " << r.detail;
    took.push_back(c.t - t0);
    EXPECT_EQ(c.plant.objects().at(part).compartment, "compartment-1-1") << idle;
    // then nothing: home within home_idle s and the trip, and idle there
    c.run(idle + 4.0);
    EXPECT_LT(c.fromHome(), 0.01) << idle << ": the arm waits at home";
    EXPECT_FALSE(c.exec->busy()) << idle;
    EXPECT_EQ(c.reports.size(), 2u) << idle << ": homing reports nothing";
  }
  EXPECT_LT(took[1], took[0] - 1.0) << "the two commands without the trip home between them and after the first";
}

TEST(Executor, ACommandForWhatTheWaitingArmHidesGoesHomeFirst)
{
  // home_idle: the arm waits over the compartment it filled, hiding it from the camera; a command that
  // takes the part from there (or puts one there) goes home first, as without home_idle, so that the
  // camera shows what a person did meanwhile, and then from home
  ExecutorParams p;
  p.home_idle = 5.0;
  Cell c(p);
  const std::string part = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string id = c.seen(part);
  const std::string far = c.seen(c.plant.addObject("box", 0.05, 0.245, 0.0));
  ASSERT_EQ(c.command(TaskCommand::PUT_IN, id, "compartment-1-1").outcome, TaskReport::DONE);
  ASSERT_GT(c.fromHome(), 0.05) << "home_idle: the arm waits where it was";
  TaskCommand back;
  back.verb = TaskCommand::PUT_AT;
  back.object = id;
  back.x = 0.15;
  back.y = 0.20;
  EXPECT_TRUE(c.exec->hidesTarget(back, c.plant.arm())) << "the part it just put in lies under the arm";
  TaskCommand elsewhere = back;
  elsewhere.object = far;
  elsewhere.x = 0.10;
  elsewhere.y = 0.20;
  EXPECT_FALSE(c.exec->hidesTarget(elsewhere, c.plant.arm())) << "nor does it hide the staging area";
  TaskCommand into = elsewhere;
  into.verb = TaskCommand::PUT_IN;
  into.compartment = "compartment-1-1";
  EXPECT_TRUE(c.exec->hidesTarget(into, c.plant.arm())) << "a put-in into the compartment under it";
  TaskCommand down;
  down.verb = TaskCommand::PUT_DOWN;
  down.x = c.plant.objects().at(part).position.x();
  down.y = c.plant.objects().at(part).position.y();
  EXPECT_TRUE(c.exec->hidesTarget(down, c.plant.arm())) << "a put-down under it";
  down.x = 0.10;
  down.y = 0.20;
  EXPECT_FALSE(c.exec->hidesTarget(down, c.plant.arm())) << "a put-down on the staging area";
  double nearest = 1.0;
  const TaskReport r = c.command(TaskCommand::PUT_AT, id, "", 0.15, 0.20, 60.0,
                                 [&] { nearest = std::min(nearest, c.fromHome()); });
  ASSERT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  EXPECT_LT(nearest, 0.01) << "by way of home";
  EXPECT_LT(std::hypot(c.plant.objects().at(part).position.x() - 0.15, c.plant.objects().at(part).position.y() - 0.20),
            0.005);
  EXPECT_GT(c.fromHome(), 0.05) << "and it waits where that command left it";
}

TEST(Executor, ACommandThatComesOnTheWayHomeStartsOnceTheArmIsThere)
{
  ExecutorParams p;
  p.home_idle = 1.0;
  Cell c(p);
  const std::string part = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string id = c.seen(part);
  ASSERT_EQ(c.command(TaskCommand::PUT_IN, id, "compartment-1-1").outcome, TaskReport::DONE);
  // on its way home (home_idle after the report): busy, but with no command
  for (int i = 0; i < 300 && !c.exec->busy(); ++i)
    c.run(0.01);  // (the executor ticks every other plant step of 5 ms)
  ASSERT_TRUE(c.exec->busy());
  EXPECT_EQ(c.exec->inFlight(), nullptr);
  TaskCommand cmd;
  cmd.id = 7;
  cmd.source = "csr";
  cmd.verb = TaskCommand::PUT_AT;
  cmd.object = id;
  cmd.x = 0.15;
  cmd.y = 0.20;
  TaskReport r;
  EXPECT_FALSE(c.exec->submit(cmd, c.feedback(), c.t, &r)) << "taken, not refused: " << r.detail;
  ASSERT_NE(c.exec->inFlight(), nullptr);
  EXPECT_EQ(c.exec->inFlight()->id, 7u);
  // a second one while the first waits: busy
  TaskCommand second = cmd;
  second.id = 8;
  EXPECT_TRUE(c.exec->submit(second, c.feedback(), c.t, &r));
  EXPECT_EQ(r.outcome, TaskReport::REJECTED);
  EXPECT_EQ(r.rejection, TaskReport::BUSY);
  EXPECT_NE(r.detail.find("command 7 waits"), std::string::npos) << r.detail;
  // a bad command is still refused for what is wrong with it
  TaskCommand bad = cmd;
  bad.id = 9;
  bad.object = "no-such-part";
  EXPECT_TRUE(c.exec->submit(bad, c.feedback(), c.t, &r));
  EXPECT_EQ(r.rejection, TaskReport::BUSY) << "busy comes first: " << r.detail;
  ASSERT_TRUE(c.run(60.0));
  EXPECT_EQ(c.reports.back().command_id, 7u);
  EXPECT_EQ(c.reports.back().outcome, TaskReport::DONE) << c.reports.back().detail;
  EXPECT_LT(std::hypot(c.plant.objects().at(part).position.x() - 0.15, c.plant.objects().at(part).position.y() - 0.20),
            0.005);
}

TEST(Executor, FarFasterThanRealTimeTheRecheckFollowsTheArmAlongItsPath)
{
  // a tick every 1.5 s of plant time, more than the lookahead: a part the camera comes to see on the
  // way makes the executor check the rest of the path again, from where the arm is along it. It had
  // searched for the arm's piece within the lookahead only, lost it, and checked a chord from the arm
  // to a piece behind it, through the bin's wall (busy, 140 x: COLLISIONs "finger would hit bin")
  for (const double when : { 1.5, 3.0, 4.5, 6.0, 7.5, 9.0 })
  {
    Cell c;
    const std::string part = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
    const std::string id = c.seen(part);
    c.tick_every = 300;
    const double t0 = c.t;
    bool added = false;
    const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1", 0.0, 0.0, 120.0, [&]() {
      if (!added && c.t - t0 >= when)
      {
        added = true;
        c.plant.addObject("box", 0.05, -0.22, 0.0);
      }
    });
    EXPECT_EQ(r.outcome, TaskReport::DONE) << "a part seen " << when << " s in: " << r.detail;
    EXPECT_EQ(c.stops, 0) << when;
    EXPECT_EQ(c.plant.objects().at(part).compartment, "compartment-1-1") << when;
  }
}

TEST(Executor, EveryShapeGoesInAndComesOutAgain)
{
  Cell c;
  struct Case
  {
    std::string type, compartment;
    double x, y, theta, to_x, to_y;
  };
  const std::vector<Case> cases{ { "box", "compartment-3-1", 0.06, 0.20, 37.0, 0.04, -0.22 },
                                 { "triangle", "compartment-2-1", 0.14, 0.22, 71.0, 0.14, -0.20 },
                                 { "cylinder", "compartment-2-3", 0.10, 0.24, 0.0, 0.09, -0.25 } };
  for (const auto& k : cases)
  {
    const std::string p = c.plant.addObject(k.type, k.x, k.y, k.theta);
    c.run(1.0);
    const std::string id = c.modelId(p);
    ASSERT_FALSE(id.empty()) << k.type;
    TaskReport r = c.command(TaskCommand::PUT_IN, id, k.compartment);
    EXPECT_EQ(r.outcome, TaskReport::DONE) << k.type << ": " << r.detail;
    EXPECT_EQ(c.plant.objects().at(p).compartment, k.compartment) << k.type;
    c.run(1.0);
    r = c.command(TaskCommand::PUT_AT, id, "", k.to_x, k.to_y);
    EXPECT_EQ(r.outcome, TaskReport::DONE) << k.type << ": " << r.detail;
    EXPECT_EQ(c.plant.objects().at(p).compartment, "") << k.type;
    EXPECT_NEAR(c.plant.objects().at(p).position.x(), k.to_x, 0.004) << k.type;
    EXPECT_NEAR(c.plant.objects().at(p).position.y(), k.to_y, 0.004) << k.type;
  }
}

TEST(Executor, ComponentsInstalledAtTheStartComeOutOfEveryCompartment)
{
  Cell c;
  c.camera_noise = 0.0005;  // as truth_vision's default
  std::vector<std::pair<std::string, std::string>> installed;
  for (const auto& cpt : c.d.wc.compartments)
    installed.emplace_back(c.plant.addObject(cpt.accepts.front(), cpt.x, cpt.y, 0.0), cpt.id);
  c.run(1.0);
  int k = 0;
  for (const auto& in : installed)
  {
    const double x = 0.02 + 0.06 * (k % 3), y = -0.18 - 0.06 * (k / 3);
    ++k;
    const std::string id = c.modelId(in.first);
    ASSERT_FALSE(id.empty()) << in.first;
    const TaskReport r = c.command(TaskCommand::PUT_AT, id, "", x, y);
    EXPECT_EQ(r.outcome, TaskReport::DONE) << in.second << ": " << r.detail;
    EXPECT_EQ(c.plant.objects().at(in.first).compartment, "") << in.second;
    c.run(0.5);
  }
}

TEST(Executor, BadCommandsAreRejectedAndNothingMoves)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string q = c.plant.addObject("box", 0.30, -0.30, 0.0);
  c.plant.removeObject(q);
  const std::string in = c.plant.addObject("cylinder", c.d.wc.compartment("compartment-1-2")->x,
                                           c.d.wc.compartment("compartment-1-2")->y, 0.0);
  c.run(1.0);
  const std::string id = c.modelId(p);
  const ArmState before = c.plant.arm();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Bad
  {
    int verb;
    std::string object, compartment;
    double x, y;
    std::string says;
  };
  const std::vector<Bad> bad{
    { TaskCommand::PUT_IN, "cylinder-99", "compartment-1-1", 0, 0, "unknown object" },
    { TaskCommand::PUT_IN, id, "compartment-9-9", 0, 0, "unknown compartment" },
    { TaskCommand::PUT_IN, id, "compartment-1-3", 0, 0, "does not accept" },
    { TaskCommand::PUT_IN, id, "compartment-1-2", 0, 0, "occupied by" },
    { TaskCommand::PUT_AT, id, "", nan, 0.1, "not finite" },
    { TaskCommand::PUT_AT, id, "", 0.9, 0.1, "off the table" },
    { TaskCommand::PUT_AT, id, "", 0.24, 0.0, "over the bin" },
    { TaskCommand::PUT_DOWN, "", "", 0.1, 0.2, "nothing held" },
    { 7, id, "", 0.1, 0.2, "unknown verb" },
  };
  for (const auto& b : bad)
  {
    const TaskReport r = c.command(b.verb, b.object, b.compartment, b.x, b.y);
    EXPECT_EQ(r.outcome, TaskReport::REJECTED) << b.says;
    EXPECT_NE(r.detail.find(b.says), std::string::npos) << r.detail;
  }
  // not in control
  TaskCommand user;
  user.source = "user";
  user.object = id;
  user.compartment = "compartment-1-1";
  TaskReport r;
  ASSERT_TRUE(c.exec->submit(user, c.feedback(), c.t, &r));
  EXPECT_EQ(r.outcome, TaskReport::REJECTED);
  EXPECT_NE(r.detail.find("under csr control"), std::string::npos) << r.detail;
  // busy: a second command while the first runs
  TaskCommand first;
  first.id = 50;
  first.source = "csr";
  first.object = id;
  first.compartment = "compartment-1-1";
  ASSERT_FALSE(c.exec->submit(first, c.feedback(), c.t, &r));
  TaskCommand second = first;
  second.id = 51;
  second.object = c.modelId(in);
  second.verb = TaskCommand::PUT_AT;
  second.x = 0.1;
  second.y = -0.2;
  ASSERT_TRUE(c.exec->submit(second, c.feedback(), c.t, &r));
  EXPECT_EQ(r.outcome, TaskReport::REJECTED);
  EXPECT_EQ(r.command_id, 51u);
  EXPECT_NE(r.detail.find("busy with command 50"), std::string::npos) << r.detail;
  std::string why;
  EXPECT_FALSE(c.exec->setMode("user", &why)) << "the mode does not change under a running command";
  // nothing moved for the refused ones
  for (std::size_t j = 0; j < 5; ++j)
    EXPECT_DOUBLE_EQ(c.plant.arm().q[j], before.q[j]);
  ASSERT_TRUE(c.run(60.0));
  EXPECT_EQ(c.reports.back().command_id, 50u);
  EXPECT_EQ(c.reports.back().outcome, TaskReport::DONE) << c.reports.back().detail;
  EXPECT_EQ(c.plant.objects().size(), 2u) << "nothing lost";
  EXPECT_FALSE(c.exec->setMode("robot", &why));
  EXPECT_TRUE(c.exec->setMode("user", &why));
}

TEST(Executor, TargetsOutOfReachAreReportedBeforeAnyMotion)
{
  Cell c;
  const std::string far = c.plant.addObject("cylinder", 0.45, 0.05, 0.0);
  const std::string near = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  const ArmState before = c.plant.arm();
  TaskReport r = c.command(TaskCommand::PUT_IN, c.modelId(far), "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::UNREACHABLE_OBJECT) << r.detail;
  r = c.command(TaskCommand::PUT_AT, c.modelId(near), "", 0.45, 0.30);
  EXPECT_EQ(r.outcome, TaskReport::UNREACHABLE_LOCATION) << r.detail;
  EXPECT_NEAR(r.x, 0.45, 1e-9);
  EXPECT_NEAR(r.y, 0.30, 1e-9);
  for (std::size_t j = 0; j < 5; ++j)
    EXPECT_DOUBLE_EQ(c.plant.arm().q[j], before.q[j]);
  EXPECT_EQ(c.trajectories, 0u);
}

// as the arm starts to carry what it holds across (the tool above 8 cm, the path going 5 cm or more
// sideways), two boxes stacked under the middle of its path, taller than the carried object's bottom;
// true when it put them there
bool stackUnderTheTransit(Cell& c, std::vector<std::string>* stack)
{
  if (!stack->empty() || c.exec->held().empty() || c.toolZ() < 0.08 || c.exec->path().size() < 2)
    return false;
  const Eigen::Vector3d a = c.plant.linkPoses(c.exec->path().front()).at("tool_link").translation();
  const Eigen::Vector3d b = c.plant.linkPoses(c.exec->path().back()).at("tool_link").translation();
  if ((b - a).head<2>().norm() < 0.05)
    return false;  // not the transit yet
  ArmState mid = c.exec->path().front();
  for (std::size_t j = 0; j < 5; ++j)
    mid.q[j] = 0.5 * (c.exec->path().front().q[j] + c.exec->path().back().q[j]);
  const Eigen::Vector3d m = c.plant.linkPoses(mid).at("tool_link").translation();
  stack->push_back(c.plant.addObject("box", m.x(), m.y(), 0.0));
  stack->push_back(c.plant.addObject("box", m.x(), m.y(), 0.0));
  return true;
}

TEST(Executor, AnObjectPutIntoThePathIsCaughtAheadAndTheArmReturnsWhatItHeldAndGoesHome)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  const std::string id = c.modelId(p);
  std::vector<std::string> stack;
  bool touched = false;
  // as the arm starts to carry the cylinder across, two boxes stacked under the middle of its path are
  // taller than the carried cylinder's bottom; the camera sees them at once
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1", 0, 0, 60.0, [&] {
    touched = touched || !c.plant.stoppedBy().empty();
    if (stackUnderTheTransit(c, &stack))
      for (int k = 0; k < 3; ++k)
        c.frame();
  });
  ASSERT_EQ(stack.size(), 2u) << "the script never ran";
  EXPECT_GT(c.plant.objects().at(stack[1]).position.z(), 0.05) << "stacked";
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_EQ(r.object, id);
  const WorldObject* in_path = c.model.find(r.object_in_path);
  ASSERT_NE(in_path, nullptr) << r.object_in_path << ": " << r.detail;
  EXPECT_EQ(in_path->type, "box");
  EXPECT_LT(std::hypot(in_path->x - c.plant.objects().at(stack[0]).position.x(),
                       in_path->y - c.plant.objects().at(stack[0]).position.y()),
            0.005)
      << "one of the stacked boxes";
  EXPECT_FALSE(touched) << "caught in the simulation before the arm got there";
  EXPECT_LT(c.fromHome(), 0.01) << "the arm ends in the home pose: " << r.detail;
  EXPECT_EQ(c.exec->held(), "");
  EXPECT_FALSE(c.plant.objects().at(p).held);
  EXPECT_NEAR(c.plant.objects().at(p).position.x(), 0.10, 0.004) << "put back where it was picked up";
  EXPECT_NEAR(c.plant.objects().at(p).position.y(), 0.20, 0.004);
  EXPECT_GT(c.exec->rechecks(), 0);
}

TEST(Executor, HoldingAfterACollisionAsThePaperDoesThenPutDown)
{
  ExecutorParams params;
  params.recovery = "hold";
  Cell c(params);
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string other = c.plant.addObject("box", 0.05, -0.22, 0.0);
  c.run(1.0);
  const std::string id = c.modelId(p);
  const auto* cpt = c.d.wc.compartment("compartment-1-1");
  std::string intruder;
  TaskReport r = c.command(TaskCommand::PUT_IN, id, cpt->id, 0, 0, 60.0, [&] {
    const Eigen::Vector3d tool = c.plant.linkPoses(c.plant.arm()).at("tool_link").translation();
    if (intruder.empty() && !c.exec->held().empty() && c.toolZ() > 0.08 && std::hypot(tool.x() - cpt->x, tool.y() - cpt->y) > 0.06)
    {
      intruder = c.plant.addObject("box", cpt->x, cpt->y, 0.0);
      for (int k = 0; k < 3; ++k)
        c.frame();
    }
  });
  ASSERT_FALSE(intruder.empty());
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_EQ(c.exec->held(), id) << "kept in the hand";
  EXPECT_TRUE(c.plant.objects().at(p).held);
  EXPECT_LT(c.fromHome(), 0.01);
  // while it holds one object it moves no other
  r = c.command(TaskCommand::PUT_AT, c.modelId(other), "", 0.10, -0.25);
  EXPECT_EQ(r.outcome, TaskReport::REJECTED);
  EXPECT_NE(r.detail.find("holds"), std::string::npos) << r.detail;
  // put-down puts it on the table where asked
  r = c.command(TaskCommand::PUT_DOWN, "", "", 0.05, 0.25);
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  EXPECT_EQ(c.exec->held(), "");
  EXPECT_FALSE(c.plant.objects().at(p).held);
  EXPECT_NEAR(c.plant.objects().at(p).position.x(), 0.05, 0.004);
  EXPECT_NEAR(c.plant.objects().at(p).position.y(), 0.25, 0.004);
  EXPECT_LT(c.plant.objects().at(p).position.z(), 0.025);
}

TEST(Executor, WhenItsPlaceIsTakenTheHeldObjectIsPutDownNearby)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  const auto* cpt = c.d.wc.compartment("compartment-1-1");
  std::vector<std::string> intruders;
  // on the way across, boxes take both the compartment it goes to and the spot it came from (where the
  // camera sees them: not under the arm)
  const TaskReport r = c.command(TaskCommand::PUT_IN, c.modelId(p), cpt->id, 0, 0, 90.0, [&] {
    const Eigen::Vector3d tool = c.plant.linkPoses(c.plant.arm()).at("tool_link").translation();
    if (intruders.empty() && !c.exec->held().empty() && c.toolZ() > 0.08 &&
        std::hypot(tool.x() - 0.10, tool.y() - 0.20) > 0.06 && std::hypot(tool.x() - cpt->x, tool.y() - cpt->y) > 0.06)
    {
      intruders.push_back(c.plant.addObject("box", cpt->x, cpt->y, 0.0));
      intruders.push_back(c.plant.addObject("box", 0.10, 0.20, 0.0));
      for (int k = 0; k < 3; ++k)
        c.frame();
    }
  });
  ASSERT_EQ(intruders.size(), 2u);
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_EQ(r.object_in_path, c.modelId(intruders[0])) << r.detail;
  EXPECT_NE(r.detail.find("put down at"), std::string::npos) << r.detail;
  EXPECT_EQ(c.exec->held(), "");
  const PlantObject& o = c.plant.objects().at(p);
  EXPECT_FALSE(o.held);
  EXPECT_LT(o.position.z(), 0.025) << "on the table";
  EXPECT_GT(std::hypot(o.position.x() - 0.10, o.position.y() - 0.20), 0.04);
  EXPECT_LT(c.fromHome(), 0.01) << r.detail;
  EXPECT_EQ(c.plant.objects().size(), 3u) << "nothing lost";
}

TEST(Executor, AStopAcrossTheWayMarksNoUnseenObstacleRoundTheTool)
{
  // the same stack under the transit, but the camera blind: the carried cylinder runs into it on the
  // way across. Some link met it somewhere along the arm, not the finger tips under the tool: no
  // unseen obstacle is marked round the tool (one near home blocked every command for 600 s: busy,
  // predictive, seed 12), and the arm still gets home with nothing in the hand
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  const std::string id = c.modelId(p);
  std::vector<std::string> stack;
  c.camera = false;
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1", 0, 0, 60.0,
                                 [&] { stackUnderTheTransit(c, &stack); });
  ASSERT_EQ(stack.size(), 2u) << "the script never ran";
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_NE(r.detail.find("stopped at contact"), std::string::npos) << r.detail;
  EXPECT_EQ(r.detail.find("unseen-"), std::string::npos) << r.detail;
  EXPECT_EQ(c.exec->world().unseenCount(), 0u) << r.detail;
  EXPECT_EQ(c.exec->held(), "");
}

// a cylinder at (0.10, 0.20) that the world model has, then the camera blind: p its plant id, id the
// world model's
bool seenThenBlind(Cell& c, std::string* p, std::string* id)
{
  *p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  *id = c.seen(*p);
  c.camera = false;
  return !id->empty();
}

TEST(Executor, AFingerMeetingAPartTheWorldModelLacksOnTheWayMarksItsSpot)
{
  // default, seed 2, 130 x: a person put a box on a spare cylinder, and the camera saw the two as one
  // blob it could not name. On the way across to the cylinder a finger met the box's top, not going
  // straight down (no mark round the tool), and three more put-ins of the cylinder ran into it. Here
  // the camera is blind, and two boxes stacked appear ahead of the hand as it goes across, low, to
  // the cylinder: the spot ahead of the finger that met them is an obstacle the camera does not see,
  // and the next put-in of the cylinder is refused before any motion
  Cell c;
  std::string p, id;
  ASSERT_TRUE(seenThenBlind(c, &p, &id));
  std::vector<std::string> stack;
  Eigen::Vector3d before(0.0, 0.0, 1.0);
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-2-2", 0, 0, 60.0, [&] {
    const Eigen::Vector3d tool = c.plant.linkPoses(c.plant.arm()).at("tool_link").translation();
    const Eigen::Vector3d v = tool - before;
    before = tool;
    const Eigen::Vector2d to = Eigen::Vector2d(0.10, 0.20) - tool.head<2>();
    // across, low, on the way to the cylinder, not yet over it
    if (!stack.empty() || !c.plant.held().empty() || c.toolZ() > 0.1 || to.norm() < 0.05 ||
        v.head<2>().norm() < 1e-5 || std::abs(v.z()) > v.head<2>().norm() ||
        std::hypot(c.plant.objects().at(p).position.x() - 0.10, c.plant.objects().at(p).position.y() - 0.20) > 0.002)
      return;
    const Eigen::Vector2d at = tool.head<2>() + v.head<2>().normalized() * 0.035;
    try
    {
      const std::string a = c.plant.addObject("box", at.x(), at.y(), 0.0);
      stack = { a, c.plant.addObject("box", at.x(), at.y(), 0.0) };
    }
    catch (const std::exception&)
    {
      // where the arm is (a finger there): a step later
    }
  });
  ASSERT_EQ(stack.size(), 2u) << "the script never ran: " << r.detail;
  EXPECT_GT(c.plant.objects().at(stack[1]).position.z(), 0.05) << "stacked";
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_NE(r.detail.find("met by finger"), std::string::npos) << r.detail;
  EXPECT_NE(r.detail.find("unseen-"), std::string::npos) << r.detail;
  EXPECT_EQ(c.exec->world().unseenCount(), 1u) << r.detail;
  EXPECT_LT(c.fromHome(), 0.01) << r.detail;
  const std::uint32_t sent = c.trajectories;
  const TaskReport again = c.command(TaskCommand::PUT_IN, id, "compartment-2-2");
  EXPECT_EQ(again.outcome, TaskReport::UNREACHABLE_OBJECT) << again.detail;
  EXPECT_EQ(c.trajectories, sent) << "refused before any motion: " << again.detail;
  EXPECT_EQ(c.plant.objects().size(), 3u) << "nothing lost";
}

TEST(Executor, AnObjectTheCameraSeesOnlyAsAnUnnamedBlobIsNotReachedFor)
{
  // a box a person put on a spare cylinder is, from above, one blob the classifier cannot name
  // (WorldModel::obscured): the put-in of the cylinder is refused before any motion, and once the
  // cylinder is seen by name again it goes in
  Cell c;
  std::string p, id;
  ASSERT_TRUE(seenThenBlind(c, &p, &id));
  for (int k = 0; k < c.model.params().blob_frames; ++k)
    c.model.update({ Detection{ "unknown", 0.106, 0.205, 0.0, 1.0 } }, c.exec->occluders(c.plant.arm()));
  ASSERT_TRUE(c.model.obscured(id));
  const std::uint32_t sent = c.trajectories;
  TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::UNREACHABLE_OBJECT) << r.detail;
  EXPECT_NE(r.detail.find("blob"), std::string::npos) << r.detail;
  EXPECT_EQ(c.trajectories, sent) << "no motion";
  c.camera = true;
  c.run(1.0);
  EXPECT_FALSE(c.model.obscured(id));
  r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
}

TEST(Executor, AContactTheWorldModelDidNotKnowIsACollisionToo)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  const std::string id = c.modelId(p);
  const auto* cpt = c.d.wc.compartment("compartment-1-1");
  std::string intruder;
  // the camera goes blind, and a box appears in the compartment the arm is lowering into
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, cpt->id, 0, 0, 60.0, [&] {
    if (intruder.empty() && !c.exec->held().empty() && c.toolZ() < 0.075)
    {
      c.camera = false;
      intruder = c.plant.addObject("box", cpt->x, cpt->y, 0.0);
    }
  });
  ASSERT_FALSE(intruder.empty());
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  EXPECT_NE(r.detail.find("stopped at contact"), std::string::npos) << r.detail;
  EXPECT_EQ(c.exec->held(), "");
  EXPECT_LT(c.fromHome(), 0.01) << r.detail;
}

TEST(Executor, TheCommandsObjectLeavingTheWorldModelDuringTheGraspIsNoCrash)
{
  // far faster than real time the world model once deleted the object being fetched (pictures that
  // missed it) while the arm went down to it; the fingers still closed on the real one, and attaching
  // an object the collision world no longer had threw (tlrps_node died with map::at)
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  const std::string id = c.seen(p);
  ASSERT_FALSE(id.empty());
  bool gone = false;
  TaskReport r;
  ASSERT_NO_THROW(r = c.command(TaskCommand::PUT_AT, id, "", 0.12, -0.22, 90.0, [&] {
    if (gone || c.toolZ() > 0.08)
      return;
    // the arm is on its way down: frames without the cylinder, nothing hidden, delete it
    c.camera = false;
    std::vector<Detection> none;
    for (int k = 0; k < 20 && c.model.find(id); ++k)
      c.model.update(none, {});
    gone = c.model.find(id) == nullptr;
  }));
  ASSERT_TRUE(gone) << "the script deleted it from the world model";
  EXPECT_NE(r.detail, "the test timed out") << "a report came: " << r.detail;
  EXPECT_FALSE(c.exec->busy());
}

TEST(Executor, AGraspOnAnObjectThatWasMovedIsAFailedGrasp)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  c.run(1.0);
  const std::string id = c.modelId(p);
  c.camera = false;  // the camera does not see it go
  c.plant.moveObject(p, 0.05, 0.25, 0.0);
  const TaskReport r = c.command(TaskCommand::PUT_IN, id, "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::FAILED_GRASP) << r.detail;
  EXPECT_EQ(r.object, id);
  EXPECT_EQ(c.exec->held(), "");
  EXPECT_FALSE(c.plant.forceSwitch());
  EXPECT_LT(c.fromHome(), 0.01) << "out of the camera's view: " << r.detail;
}

// a cylinder the world model has at (0.10, 0.20), moved 11 mm along x once the camera is blind: the
// world model keeps it where it was; p its plant id, id the world model's
bool seenThenMovedUnderABlindCamera(Cell& c, std::string* p, std::string* id)
{
  *p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  *id = c.seen(*p);
  c.camera = false;
  c.plant.moveObject(*p, 0.10 + 0.011, 0.20, 0.0);
  return !id->empty();
}

TEST(Executor, FingersComingDownOnTheObjectToGraspMarkNothingAndTryAnotherDirection)
{
  // the world model has the cylinder a little off where it is (here: moved under a blind camera):
  // a finger going down to grasp it lands on its rim. That was taken for an unseen obstacle on it, and
  // every grasp of it was then UNREACHABLE_OBJECT for 600 s; now it is a FAILED_GRASP, and the next
  // grasp of it goes across another direction
  Cell c;
  std::string p, id;
  ASSERT_TRUE(seenThenMovedUnderABlindCamera(c, &p, &id));
  const TaskReport r = c.command(TaskCommand::PUT_AT, id, "", 0.12, -0.22);
  EXPECT_EQ(r.outcome, TaskReport::FAILED_GRASP) << r.detail;
  EXPECT_NE(r.detail.find("came down on " + id + " itself"), std::string::npos) << r.detail;
  EXPECT_EQ(r.detail.find("unseen"), std::string::npos) << r.detail;
  EXPECT_EQ(c.exec->held(), "");
  // the same world model, the same object: across another direction (at right angles) the fingers
  // clear its rim and go down round it; with the model still 11 mm off they may close on it off its
  // middle (the force switch then does not close), but they do not come down on it again, and no
  // grasp of it is refused
  const TaskReport again = c.command(TaskCommand::PUT_AT, id, "", 0.12, -0.22);
  EXPECT_TRUE(again.outcome == TaskReport::DONE || again.outcome == TaskReport::FAILED_GRASP) << again.detail;
  EXPECT_EQ(again.detail.find("came down"), std::string::npos) << again.detail;
  EXPECT_EQ(again.detail.find("unseen"), std::string::npos) << again.detail;
  if (again.outcome != TaskReport::DONE)
  {
    // the camera sees again: the world model has the cylinder where it is, and the grasp is taken
    c.camera = true;
    c.run(1.0);
    const TaskReport seen = c.command(TaskCommand::PUT_AT, id, "", 0.12, -0.22);
    EXPECT_EQ(seen.outcome, TaskReport::DONE) << seen.detail;
  }
  EXPECT_NEAR(c.plant.objects().at(p).position.x(), 0.12, 0.01);
}

TEST(Executor, DirectionsThatCameDownOnAnObjectAreTriedAgainAfterUnseenLife)
{
  // what the fingers stopped on may have been something on the object, since taken away: like an
  // unseen obstacle's mark, the directions kept from it lapse after unseen_life s
  ExecutorParams params;
  params.unseen_life = 5.0;
  Cell c(params);
  std::string p, id;
  ASSERT_TRUE(seenThenMovedUnderABlindCamera(c, &p, &id));
  const TaskReport first = c.command(TaskCommand::PUT_AT, id, "", 0.12, -0.22);
  ASSERT_EQ(first.outcome, TaskReport::FAILED_GRASP) << first.detail;
  const std::size_t across = first.detail.find(" across ");
  ASSERT_NE(across, std::string::npos) << first.detail;
  const std::string direction = first.detail.substr(across, first.detail.find(" deg", across) - across);
  c.run(6.0);
  const TaskReport again = c.command(TaskCommand::PUT_AT, id, "", 0.12, -0.22);
  EXPECT_EQ(again.outcome, TaskReport::FAILED_GRASP) << again.detail;
  EXPECT_NE(again.detail.find("came down on " + id + " itself"), std::string::npos) << again.detail;
  EXPECT_NE(again.detail.find(direction + " deg"), std::string::npos) << direction << ": " << again.detail;
}

TEST(Executor, AGraspBlockedByNeighboursNamesOne)
{
  Cell c;
  const std::string p = c.plant.addObject("cylinder", 0.10, 0.20, 0.0);
  // six cylinders 2 mm from it all round leave the fingers no way down
  std::vector<std::string> around;
  for (int k = 0; k < 6; ++k)
    around.push_back(
        c.plant.addObject("cylinder", 0.10 + 0.032 * std::cos(k * M_PI / 3), 0.20 + 0.032 * std::sin(k * M_PI / 3), 0.0));
  c.run(1.0);
  const TaskReport r = c.command(TaskCommand::PUT_IN, c.modelId(p), "compartment-1-1");
  EXPECT_EQ(r.outcome, TaskReport::COLLISION) << r.detail;
  bool named = false;
  for (const auto& a : around)
    named = named || r.object_in_path == c.modelId(a);
  EXPECT_TRUE(named) << r.object_in_path << ": " << r.detail;
  EXPECT_EQ(c.trajectories, 0u) << "found before any motion";
}

TEST(Executor, OnTheLargeBreadboardSparesGoInAndFailedPartsComeOut)
{
  // large.yaml: 100 compartments at a 19 mm pitch, 5 mm sockets, slim parts 32 to 34 mm tall; the
  // fingers close high up a part, and never go down beside it into its compartment
  Cell c(ExecutorParams(), "large");
  c.camera_noise = 0.0005;  // as truth_vision's default
  const auto s = workcell_description::loadScenario(workcell_geometry::test::DIR + "/config/scenarios/large.yaml");
  std::map<std::string, std::string> in;  // compartment -> plant id
  std::vector<std::string> spares;
  for (const auto& o : s.initial_objects)
  {
    const auto* cpt = c.d.wc.compartment(o.compartment);
    const std::string p = cpt ? c.plant.addObject(o.type, cpt->x, cpt->y, 0.0) : c.plant.addObject(o.type, o.x, o.y, o.theta);
    if (cpt)
      in[o.compartment] = p;
    else
      spares.push_back(p);
  }
  c.run(1.0);
  int done = 0, tried = 0;
  // every empty compartment gets a spare of a type it accepts
  for (const auto& cpt : c.d.wc.compartments)
  {
    if (in.count(cpt.id))
      continue;
    auto sp = std::find_if(spares.begin(), spares.end(), [&](const std::string& p) {
      return cpt.acceptsType(c.plant.objects().at(p).type);
    });
    if (sp == spares.end())
      continue;
    ++tried;
    const TaskReport r = c.command(TaskCommand::PUT_IN, c.modelId(*sp), cpt.id);
    EXPECT_EQ(r.outcome, TaskReport::DONE) << cpt.id << ": " << r.detail;
    if (r.outcome == TaskReport::DONE)
    {
      ++done;
      EXPECT_EQ(c.plant.objects().at(*sp).compartment, cpt.id);
    }
    spares.erase(sp);
    c.run(0.5);
  }
  EXPECT_EQ(done, tried);
  EXPECT_GE(tried, 8);
  // and installed parts come out again, to the scrap area
  int k = 0;
  for (const char* id : { "compartment-1-1", "compartment-5-5", "compartment-10-10", "compartment-4-7" })
  {
    if (!in.count(id))
      continue;
    const auto& scrap = c.d.wc.areas.at("scrap");
    const TaskReport r = c.command(TaskCommand::PUT_AT, c.modelId(in[id]), "", scrap.x - 0.03 + 0.03 * (k % 2),
                                   scrap.y - 0.02 + 0.03 * (k / 2));
    ++k;
    EXPECT_EQ(r.outcome, TaskReport::DONE) << id << ": " << r.detail;
    c.run(0.5);
  }
  EXPECT_EQ(k, 4);
}

// Property test: random scenes (each compartment filled with a component it accepts or left empty,
// one to three spares on spots of the staging area) and random commands (put-ins from the table,
// put-ats to free spots, bad commands), 24 seeds of 8 commands. Whatever each command's outcome:
// exactly one report; no object lost or invented in the plant; the hand empty after it (recovery
// return); a refused command moves nothing; a DONE did what it said; and, once the camera has looked
// again, the world model has every plant object, under the id it had, and nothing else.
TEST(ExecutorProperties, RandomCommandsOnRandomScenes)
{
  const std::vector<std::pair<double, double>> spots{ { 0.05, 0.20 },   { 0.10, 0.20 },   { 0.15, 0.20 },
                                                      { 0.05, 0.245 },  { 0.10, 0.245 },  { 0.15, 0.245 },
                                                      { 0.05, -0.20 },  { 0.10, -0.20 },  { 0.15, -0.20 },
                                                      { 0.05, -0.245 }, { 0.10, -0.245 }, { 0.15, -0.245 } };
  std::map<std::string, int> outcomes;
  for (unsigned seed = 1; seed <= 24; ++seed)
  {
    std::mt19937 rng(seed);
    auto chance = [&](double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; };
    auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng); };
    Cell c;
    c.camera_noise = 0.0005;  // as truth_vision's default
    for (const auto& cpt : c.d.wc.compartments)
      if (chance(0.6))
        c.plant.addObject(cpt.accepts[pick(cpt.accepts.size())], cpt.x, cpt.y, 0.0);
    std::vector<std::string> types;
    for (const auto& kv : c.d.types)
      types.push_back(kv.first);
    const std::size_t spares = 1 + pick(3);
    for (std::size_t k = 0; k < spares; ++k)
      c.plant.addObject(types[pick(types.size())], spots[k].first, spots[k].second, 30.0 * pick(3));
    c.run(1.5);
    const std::size_t n = c.plant.objects().size();
    std::map<std::string, std::string> ids;  // plant id -> the world model's
    for (const auto& kv : c.plant.objects())
    {
      ids[kv.first] = c.modelId(kv.first);
      ASSERT_FALSE(ids[kv.first].empty()) << "seed " << seed << ": " << kv.first << " not seen";
    }
    for (int i = 0; i < 8; ++i)
    {
      const std::string at = "seed " + std::to_string(seed) + ", command " + std::to_string(i + 1);
      std::vector<std::string> loose, installed, empty;
      for (const auto& kv : c.plant.objects())
        (kv.second.compartment.empty() ? loose : installed).push_back(kv.first);
      for (const auto& cpt : c.d.wc.compartments)
      {
        bool full = false;
        for (const auto& kv : c.plant.objects())
          full = full || std::hypot(kv.second.position.x() - cpt.x, kv.second.position.y() - cpt.y) < 0.025;
        if (!full)
          empty.push_back(cpt.id);
      }
      std::vector<std::pair<double, double>> free;
      for (const auto& sp : spots)
      {
        bool taken = false;
        for (const auto& kv : c.plant.objects())
          taken = taken || std::hypot(kv.second.position.x() - sp.first, kv.second.position.y() - sp.second) < 0.045;
        if (!taken)
          free.push_back(sp);
      }
      // what to ask
      int verb = TaskCommand::PUT_AT;
      std::string object, compartment;
      double x = 0.0, y = 0.0;
      bool bad = false;
      const double roll = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
      std::string target;
      if (roll < 0.15)
      {
        bad = true;  // an object nobody has, or a place out of reach
        if (chance(0.5))
          object = "box-99";
        else
        {
          object = ids[c.plant.objects().begin()->first];
          x = 0.60;
        }
      }
      else if (roll < 0.6 && !loose.empty() && !empty.empty())
      {
        target = loose[pick(loose.size())];
        verb = TaskCommand::PUT_IN;
        std::vector<std::string> fits;
        for (const auto& e : empty)
          if (c.d.wc.compartment(e)->acceptsType(c.plant.objects().at(target).type))
            fits.push_back(e);
        if (fits.empty())
        {
          bad = true;  // a compartment that does not accept it
          compartment = empty[pick(empty.size())];
        }
        else
          compartment = fits[pick(fits.size())];
        object = ids[target];
      }
      else if (!free.empty())
      {
        target = (installed.empty() || chance(0.3)) ? loose.empty() ? installed[pick(installed.size())]
                                                                    : loose[pick(loose.size())]
                                                    : installed[pick(installed.size())];
        const auto sp = free[pick(free.size())];
        x = sp.first;
        y = sp.second;
        object = ids[target];
      }
      else
        continue;
      std::map<std::string, Eigen::Vector3d> before;
      for (const auto& kv : c.plant.objects())
        before[kv.first] = kv.second.position;
      const std::size_t reports = c.reports.size();
      const TaskReport r = c.command(verb, object, compartment, x, y, 120.0);
      ++outcomes[r.outcome == TaskReport::DONE ? "DONE" : r.outcome == TaskReport::REJECTED ? "REJECTED" : "other"];
      EXPECT_NE(r.detail, "the test timed out") << at << ": no report";
      EXPECT_EQ(c.reports.size(), reports + 1) << at << ": one report";
      EXPECT_EQ(c.plant.objects().size(), n) << at << ": an object lost or invented";
      EXPECT_TRUE(c.plant.held().empty()) << at << ": " << c.plant.held() << " left in the hand; " << r.detail;
      EXPECT_EQ(c.exec->inFlight(), nullptr) << at << ": a command still under way after its report";
      if (bad)
        EXPECT_NE(r.outcome, TaskReport::DONE) << at << ": a bad command done: " << r.detail;
      if (r.outcome == TaskReport::REJECTED || r.outcome == TaskReport::UNREACHABLE_LOCATION)
        for (const auto& kv : c.plant.objects())
          EXPECT_LT((kv.second.position - before.at(kv.first)).norm(), 0.001)
              << at << ": " << kv.first << " moved by a refused command (" << r.detail << ")";
      if (r.outcome == TaskReport::DONE && verb == TaskCommand::PUT_IN)
        EXPECT_EQ(c.plant.objects().at(target).compartment, compartment) << at;
      if (r.outcome == TaskReport::DONE && verb == TaskCommand::PUT_AT)
        EXPECT_LT(std::hypot(c.plant.objects().at(target).position.x() - x,
                             c.plant.objects().at(target).position.y() - y),
                  0.005)
            << at;
      c.run(1.0);
      EXPECT_EQ(c.model.objects().size(), n) << at << ": the world model has " << c.model.objects().size()
                                             << " objects for the plant's " << n;
      for (const auto& kv : ids)
        EXPECT_EQ(c.modelId(kv.first), kv.second) << at << ": " << kv.first << " no longer known as " << kv.second;
    }
  }
  // the commands did things: most of them were carried out
  EXPECT_GT(outcomes["DONE"], 100) << "DONE " << outcomes["DONE"] << ", REJECTED " << outcomes["REJECTED"]
                                   << ", other " << outcomes["other"];
  std::cout << "property test: DONE " << outcomes["DONE"] << ", REJECTED " << outcomes["REJECTED"] << ", other "
            << outcomes["other"] << "\n";
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
