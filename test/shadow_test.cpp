// The arm's shadow as the real camera sees it: TLRPS's ROS-free core (world model, executor, the
// update protocol) on the simulated plant, with the overhead camera's renderer and the trained
// classifier in the loop, and the delays of the live system (the camera draws the arm as tf had it,
// a little before the picture's stamp; the picture reaches TLRPS later still). The arm puts spares in
// beside installed components and takes components out past their neighbours, as CSR has it do. No
// object leaves the table, so TLRPS must neither delete nor add one: every id it gave in its first
// full update lasts to the end, where it is (issue #10, item 6).
#include <gtest/gtest.h>

#include <iostream>

#include <cmath>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include <tlrps_control/tlrps.h>
#include <vision_classifier/camera_model.h>
#include <vision_classifier/classifier.h>
#include <vision_classifier/render.h>
#include <workcell_description/config.h>
#include <workcell_sim/plant.h>

using namespace tlrps_control;

namespace
{
const std::string DESC = DESCRIPTION_DIR;

/** @brief How late the pictures are, in simulated seconds. */
struct Delays
{
  double arm_lag = 0.0;  // the arm is drawn as it was this long before the picture's stamp
  double latency = 0.0;  // the picture reaches TLRPS this long after its stamp
};

struct Loop
{
  workcell_description::Scenario sc = workcell_description::loadScenario(DESC + "/config/scenarios/default.yaml");
  ArmModel arm = ArmModel::fromFile(DESC + "/urdf/alpha1.urdf");
  workcell_sim::Plant plant{ arm, sc.component_types, sc.workcell };
  vision_classifier::CameraModel cam = vision_classifier::CameraModel::fromFile(DESC + "/config/camera.yaml");
  vision_classifier::Renderer renderer{ cam, sc.workcell };
  vision_classifier::Classifier classifier{ vision_classifier::ShapeModel::load(MODEL_FILE) };
  std::unique_ptr<Tlrps> tlrps;
  Delays delays;
  std::mt19937 rng{ 3 };
  double t = 0.0;
  std::deque<std::pair<double, ArmState>> arm_history;              // (t, state)
  std::deque<std::pair<double, workcell_lcm::Workspace>> in_flight;  // (delivered at, picture)
  std::uint32_t trajectories = 0, gripper_commands = 0, frame_no = 0;
  std::vector<TaskReport> reports;
  std::vector<UpdateOut> updates;
  std::vector<std::string> log;

  explicit Loop(const Delays& d, double unseen_life = -1.0) : delays(d)
  {
    for (const auto& o : sc.initial_objects)
    {
      double x = o.x, y = o.y, theta = o.theta;
      if (!o.compartment.empty())
      {
        const auto* c = sc.workcell.compartment(o.compartment);
        x = c->x;
        y = c->y;
        theta = 0.0;
      }
      plant.addObject(o.type, x, y, theta);
    }
    TlrpsParams p;
    const auto view = workcell_description::loadCameraViewpoint(DESC + "/config/camera.yaml");
    p.executor.camera = { view.x, view.y, view.z };
    if (unseen_life >= 0.0)
      p.executor.unseen_life = unseen_life;
    TlrpsLog l;
    l.info = [this](const std::string& s) { log.push_back(std::to_string(t) + " " + s); };
    l.error = l.info;
    tlrps = std::make_unique<Tlrps>(arm, sc.component_types, sc.workcell, p, l);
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
      ++trajectories;
      if (c.kind == ArmCommand::STOP)
        plant.stop();
      else
        plant.followTrajectory(c.points);
    }
  }

  /** @brief What camera_sim and classifier_node do with one picture taken now. */
  workcell_lcm::Workspace picture()
  {
    std::vector<vision_classifier::RenderObject> objects;
    for (const auto& kv : plant.objects())
    {
      const auto& ty = sc.component_types.at(kv.second.type);
      objects.push_back(vision_classifier::objectOf(ty, kv.second.position.x(), kv.second.position.y(),
                                                    kv.second.theta, kv.second.position.z() - ty.height() / 2.0));
    }
    // the arm as it was arm_lag ago
    ArmState drawn = plant.arm();
    for (const auto& h : arm_history)
      if (h.first <= t - delays.arm_lag)
        drawn = h.second;
    const LinkPoses poses = plant.linkPoses(drawn);
    std::vector<vision_classifier::RenderSolid> solids;
    for (const auto& s : arm.shapes())
    {
      const Eigen::Vector3d size =
          s.type == LinkShape::BOX ? s.size : Eigen::Vector3d(2 * s.size.x(), 2 * s.size.x(), s.size.y());
      solids.push_back(vision_classifier::RenderSolid{ poses.at(s.link) * s.origin, size });
    }
    const cv::Mat img = renderer.render(objects, solids, vision_classifier::RenderParams(), rng);
    workcell_lcm::Workspace ws;
    ws.utime = static_cast<std::int64_t>(std::llround(t * 1e6));
    ws.frame = ++frame_no;
    for (const auto& d : classifier.detect(img, cam, sc.component_types))
      ws.detections.push_back(workcell_lcm::Detection{ d.type, d.x, d.y, d.theta, d.confidence });
    return ws;
  }

  /** @brief Run everything for `seconds` or until a report comes (true). */
  bool run(double seconds)
  {
    const std::size_t before = reports.size();
    const double end = t + seconds;
    int k = 0;
    std::vector<std::string> names;
    for (const auto& a : arm.axes())
      names.push_back(a.name);
    names.push_back(arm.finger().name);
    while (t < end && reports.size() == before)
    {
      plant.step(0.005);
      t += 0.005;
      ++k;
      if (k % 2 == 0)
      {
        std::vector<double> q = plant.arm().q;
        q.push_back(plant.arm().finger);
        std::string why;
        EXPECT_TRUE(tlrps->joints(names, q, &why, t)) << why;
        arm_history.emplace_back(t, plant.arm());
        while (arm_history.size() > 1 && arm_history[1].first < t - 5.0)
          arm_history.pop_front();
        tlrps->status(plant.moving() || plant.fingersMoving(), plant.forceSwitch(), plant.stoppedBy().object,
                      trajectories, gripper_commands);
        std::vector<ArmCommand> out;
        TaskReport r;
        UpdateOut u;
        if (tlrps->tick(t, true, &out, &r, &u))
          reports.push_back(r);
        if (u.seq > 0)
          updates.push_back(u);
        apply(out);
      }
      if (k % 20 == 0)  // the camera at 10 Hz
        in_flight.emplace_back(t + delays.latency, picture());
      while (!in_flight.empty() && in_flight.front().first <= t)
      {
        tlrps->frame(in_flight.front().second);
        in_flight.pop_front();
      }
    }
    return reports.size() > before;
  }

  /** @brief TLRPS's id of the plant object `plant_id` (the nearest of its type within 2 cm), "" if none. */
  std::string idOf(const std::string& plant_id) const
  {
    const auto& o = plant.objects().at(plant_id);
    std::string best;
    double bd = 0.02;
    for (const auto& kv : tlrps->model().objects())
    {
      const double d = std::hypot(kv.second.x - o.position.x(), kv.second.y - o.position.y());
      if (kv.second.type == o.type && d < bd)
      {
        best = kv.first;
        bd = d;
      }
    }
    return best;
  }

  /** @brief A free spot of the scrap area: at least 6 cm from everything on the table. */
  std::pair<double, double> freeScrapSpot() const
  {
    const auto& a = sc.workcell.areas.at("scrap");
    for (double y = a.y + a.size_y / 2 - 0.025; y >= a.y - a.size_y / 2 + 0.025; y -= 0.05)
      for (double x = a.x - a.size_x / 2 + 0.025; x <= a.x + a.size_x / 2 - 0.025; x += 0.05)
      {
        bool free = true;
        for (const auto& kv : plant.objects())
          free = free && std::hypot(kv.second.position.x() - x, kv.second.position.y() - y) >= 0.06;
        if (free)
          return { x, y };
      }
    ADD_FAILURE() << "no free spot in the scrap area";
    return { a.x, a.y };
  }

  TaskReport command(std::uint8_t verb, const std::string& plant_id, const std::string& compartment, double x = 0.0,
                     double y = 0.0)
  {
    TaskCommand c;
    c.id = static_cast<std::uint32_t>(reports.size() + 1);
    c.source = "csr";
    c.verb = verb;
    c.object = idOf(plant_id);
    c.compartment = compartment;
    c.x = x;
    c.y = y;
    EXPECT_FALSE(c.object.empty()) << "TLRPS knows no object where " << plant_id << " is";
    TaskReport r;
    if (tlrps->command(c, true, t, &r))
      reports.push_back(r);
    else
      EXPECT_TRUE(run(120.0)) << "no report within 120 s for " << plant_id;
    return reports.empty() ? TaskReport() : reports.back();
  }
};

std::string describe(const std::vector<UpdateOut>& updates)
{
  std::ostringstream s;
  for (const auto& u : updates)
  {
    if (u.full)  // TLRPS's periodic full update: everything it knows, as Adds
      continue;
    for (const auto& c : u.changes)
      if (c.kind == Change::ADD || c.kind == Change::DELETE)
        s << (c.kind == Change::ADD ? " Add " : " Delete ") << c.object << " (update " << u.seq << ")";
  }
  return s.str();
}

class Shadow : public ::testing::TestWithParam<Delays>
{
};

TEST_P(Shadow, EveryIdLastsThroughPutInsAndTakeOutsBesideInstalledComponents)
{
  Loop loop(GetParam());
  // home, the first full update, and the pictures taken with the arm home, however late
  while (loop.updates.empty() && loop.t < 60.0)
    loop.run(1.0);
  ASSERT_FALSE(loop.updates.empty()) << "no full update in 60 s";
  ASSERT_TRUE(loop.updates[0].full);
  loop.run(GetParam().latency + GetParam().arm_lag + 3.0);
  std::set<std::string> ids;
  for (const auto& kv : loop.tlrps->model().objects())
    ids.insert(kv.first);
  ASSERT_EQ(ids.size(), loop.plant.objects().size());
  const std::size_t first = loop.updates.size();

  // the neighbours of seeds 2 and 10 of the churn measurement: a triangle put in beside a triangle,
  // a box taken out from beside a box and a spare put in its place, a cylinder to an empty corner
  struct Step
  {
    std::uint8_t verb;
    std::string object, compartment;
  };
  const std::vector<Step> steps{ { TaskCommand::PUT_IN, "triangle-3", "compartment-2-2" },
                                 { TaskCommand::PUT_AT, "box-2", "" },
                                 { TaskCommand::PUT_IN, "box-4", "compartment-1-3" },
                                 { TaskCommand::PUT_IN, "cylinder-3", "compartment-3-2" },
                                 { TaskCommand::PUT_AT, "box-1", "" },
                                 { TaskCommand::PUT_IN, "box-2", "compartment-1-2" } };
  int done = 0;
  for (const auto& s : steps)
  {
    const auto spot = loop.freeScrapSpot();
    const TaskReport r = loop.command(s.verb, s.object, s.compartment, spot.first, spot.second);
    done += r.outcome == TaskReport::DONE;
    loop.log.push_back(std::to_string(loop.t) + " report: " + r.detail);
    EXPECT_EQ(r.outcome, TaskReport::DONE) << s.object << ": " << r.detail;
  }
  loop.run(10.0);  // the last pictures arrive

  std::vector<UpdateOut> later(loop.updates.begin() + static_cast<long>(first), loop.updates.end());
  std::string log;
  for (const auto& l : loop.log)
    if (l.find("world model") != std::string::npos)
      log += "\n  " + l;
  EXPECT_EQ(describe(later), "") << "arm lag " << GetParam().arm_lag << " s, latency " << GetParam().latency
                                 << " s; TLRPS said:" << log;
  if (GetParam().latency > 0.0)  // the case this test is about did arise
    EXPECT_GT(loop.tlrps->staleFrames(), 0u) << "no picture was taken before the hand took or let go and seen after";
  // every object is still known by the id it had, where the plant has it
  for (const auto& kv : loop.plant.objects())
  {
    const std::string id = loop.idOf(kv.first);
    EXPECT_TRUE(ids.count(id)) << kv.first << " is known as '" << id << "'";
  }
  EXPECT_EQ(loop.tlrps->model().objects().size(), loop.plant.objects().size());
  EXPECT_EQ(done, static_cast<int>(steps.size()));
  if (::testing::Test::HasFailure())
    for (const auto& l : loop.log)
      std::cout << "  " << l << std::endl;
}

// no delay; the delays this machine's live runs show at 20 times real time (tf about half a
// simulated second behind, pictures up to about 2.5 s late); and longer ones
INSTANTIATE_TEST_SUITE_P(Delays, Shadow,
                         ::testing::Values(Delays{ 0.0, 0.0 }, Delays{ 0.5, 1.0 }, Delays{ 1.0, 2.5 },
                                           Delays{ 1.5, 3.0 }));

// A person puts a box on the spare cylinder (seed 2 of the default scenario at 100 x: box-4 at 600 s,
// 10 mm off the cylinder's axis, turned 45 degrees). The camera, from above, sees one blob it cannot
// name: the world model keeps the cylinder (something is there) and knows nothing of the box. Until
// session 22 the cylinder's put-in ran into the box once (a COLLISION, and an unseen obstacle marked
// there), or, when a finger met the box on the way across, again and again. Now the cylinder, seen
// only as that blob in blob_frames pictures, is obscured: its put-in is refused before any motion
// (UNREACHABLE_OBJECT) and the arm never touches the box. Once the box is taken away and the
// cylinder is seen by name again, it goes in.
TEST(Stack, APartPutOnASpareIsNotReachedFor)
{
  Loop loop(Delays{ 0.5, 1.0 });
  while (loop.updates.empty() && loop.t < 60.0)
    loop.run(1.0);
  ASSERT_FALSE(loop.updates.empty()) << "no full update in 60 s";
  loop.run(3.0);
  const std::string cyl = "cylinder-3";   // the spare at (0.05, 0.195)
  const std::string cyl_id = loop.idOf(cyl);
  ASSERT_FALSE(cyl_id.empty());
  const auto& c = loop.plant.objects().at(cyl);
  loop.plant.moveObject("box-4", c.position.x() + 0.009, c.position.y() - 0.004, 45.0);
  ASSERT_GT(loop.plant.objects().at("box-4").position.z(), 0.05) << "the box rests on the cylinder";
  loop.run(10.0);
  ASSERT_EQ(loop.idOf(cyl), cyl_id) << "the cylinder is kept (a blob is there)";

  const auto trajectories = loop.trajectories;
  TaskReport r = loop.command(TaskCommand::PUT_IN, cyl, "compartment-3-2");
  EXPECT_EQ(r.outcome, TaskReport::UNREACHABLE_OBJECT) << r.detail;
  EXPECT_NE(r.detail.find("blob"), std::string::npos) << r.detail;
  EXPECT_EQ(loop.trajectories, trajectories) << "no motion";
  EXPECT_EQ(loop.tlrps->executor().world().unseenCount(), 0u) << "nothing run into, nothing marked";

  // the person takes the box away; the cylinder, seen again, goes in
  loop.plant.removeObject("box-4");
  loop.run(3.0);
  r = loop.command(TaskCommand::PUT_IN, cyl, "compartment-3-2");
  EXPECT_EQ(r.outcome, TaskReport::DONE) << r.detail;
  if (::testing::Test::HasFailure())
    for (const auto& l : loop.log)
      std::cout << "  " << l << std::endl;
}

}  // namespace

int main(int argc, char** argv)
{
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
