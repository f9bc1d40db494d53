// TLRPS core benchmark (no ROS): planning time and success over 200 random pick and place queries in
// the default workcell, arm-versus-world collision checks per second, IK solves per second, and
// world-model association time per frame with 100 objects. Prints a table and writes JSON.
#include "tlrps_control/executor.h"
#include "tlrps_control/geometry.h"
#include "tlrps_control/pick_place.h"
#include "tlrps_control/planner.h"
#include "tlrps_control/world_model.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <vector>

using namespace tlrps_control;

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: tlrps_bench DESCRIPTION_DIR [OUT.json]\n");
    return 2;
  }
  const auto arm = ArmModel::fromFile(std::string(argv[1]) + "/urdf/alpha1.urdf");
  const Kinematics ik(arm, Eigen::Isometry3d::Identity());
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> r(0.12, 0.34), a(-1.4, 1.4), z(0.02, 0.12), o(0.0, 180.0);
  std::vector<std::array<double, 4>> targets(100000);
  for (auto& t : targets)
  {
    const double rr = r(rng), aa = a(rng);
    t = { rr * std::cos(aa), rr * std::sin(aa), z(rng), o(rng) };
  }
  int ok = 0;
  auto t0 = std::chrono::steady_clock::now();
  for (const auto& t : targets)
    ok += ik.topDown(t[0], t[1], t[2], t[3]).ok ? 1 : 0;
  const double ik_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // 100 objects, each frame every one jitters and a tenth of them move
  WorldModel wm;
  const char* types[] = { "cylinder", "box", "triangle" };
  std::vector<Detection> dets;
  for (int i = 0; i < 100; ++i)
    dets.push_back(Detection{ types[i % 3], -0.15 + 0.05 * (i % 10), -0.3 + 0.06 * (i / 10), 0.0, 0.9 });
  for (int k = 0; k < 3; ++k)
    wm.update(dets, {});
  std::normal_distribution<double> noise(0.0, 0.001);
  std::vector<double> us;
  for (int frame = 0; frame < 2000; ++frame)
  {
    std::vector<Detection> f = dets;
    for (std::size_t i = 0; i < f.size(); ++i)
    {
      f[i].x += noise(rng) + ((i + frame) % 10 == 0 ? 0.01 : 0.0);
      f[i].y += noise(rng);
    }
    const auto s = std::chrono::steady_clock::now();
    wm.update(f, {});
    us.push_back(1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - s).count());
  }
  std::sort(us.begin(), us.end());
  const double ik_rate = targets.size() / ik_s;

  // the default scenario's objects, seen by the world model; queries between approach poses (8 cm
  // over a compartment or a spot of the staging or scrap area), the way pick and place moves
  namespace wd = workcell_description;
  const wd::Scenario sc = wd::loadScenario(std::string(argv[1]) + "/config/scenarios/default.yaml");
  WorldModel seen;
  std::vector<Detection> scene_dets;
  for (const auto& o : sc.initial_objects)
    scene_dets.push_back(Detection{ o.type, o.x, o.y, o.theta, 1.0 });
  for (int k = 0; k < 3; ++k)
    seen.update(scene_dets, {});
  // checked as the executor checks (its clearance, and no point of the arm moving more than its
  // check step between two states checked)
  const ExecutorParams executor;
  CollisionWorld world(arm, sc.component_types, sc.workcell, -executor.safety_margin, executor.check_step);
  world.sync(seen);
  Planner planner(world, arm, PlannerParams(), &ik);
  std::vector<std::pair<double, double>> places;
  for (const auto& c : sc.workcell.compartments)
    places.emplace_back(c.x, c.y);
  for (const char* name : { "scrap", "staging" })   // (not the optional store: the same queries as before it)
  {
    const auto& area = sc.workcell.areas.at(name);
    for (double fx : { -0.3, 0.0, 0.3 })
      places.emplace_back(area.x + fx * area.size_x, area.y);
  }
  std::uniform_int_distribution<std::size_t> pick(0, places.size() - 1);
  std::vector<double> plan_ms;
  int planned = 0, direct = 0, queries = 0;
  while (queries < 200)
  {
    const auto a = places[pick(rng)], b = places[pick(rng)];
    if (a == b)
      continue;
    const IkResult s0 = ik.topDown(a.first, a.second, 0.08, o(rng), 0.015);
    const IkResult s1 = ik.topDown(b.first, b.second, 0.08, o(rng), 0.015);
    if (!s0.ok || !s1.ok)
      continue;
    ++queries;
    const Plan p = planner.plan(s0.state, s1.state);
    plan_ms.push_back(1e3 * p.planning_time);
    planned += p.ok ? 1 : 0;
    direct += p.direct ? 1 : 0;
  }
  std::sort(plan_ms.begin(), plan_ms.end());

  // hard queries: from the hand down inside one compartment (fingers 32 mm apart, at 25 mm) to inside
  // another, in an empty bin: the straight joint-space path goes through the walls. TLRPS's planner
  // (up, over and down, then OMPL), and OMPL alone on the same queries
  CollisionWorld empty_world(arm, sc.component_types, sc.workcell, -executor.safety_margin, executor.check_step);
  empty_world.sync(WorldModel());
  Planner hard_planner(empty_world, arm, PlannerParams(), &ik);
  PlannerParams ompl_params;
  ompl_params.transit_heights.clear();
  Planner ompl_planner(empty_world, arm, ompl_params);
  std::uniform_int_distribution<std::size_t> cpt(0, sc.workcell.compartments.size() - 1);
  std::vector<double> hard_ms, ompl_ms;
  int hard_ok = 0, hard_direct = 0, hard_transit = 0, hard_queries = 0, ompl_ok = 0;
  while (hard_queries < 200)
  {
    const auto& a = sc.workcell.compartments[cpt(rng)];
    const auto& b = sc.workcell.compartments[cpt(rng)];
    if (a.id == b.id)
      continue;
    const IkResult s0 = ik.topDown(a.x, a.y, 0.025, 90.0 * (rng() % 2), 0.016);
    const IkResult s1 = ik.topDown(b.x, b.y, 0.025, 90.0 * (rng() % 2), 0.016);
    if (!s0.ok || !s1.ok || !empty_world.valid(s0.state) || !empty_world.valid(s1.state))
      continue;
    ++hard_queries;
    const Plan p = hard_planner.plan(s0.state, s1.state);
    hard_ms.push_back(1e3 * p.planning_time);
    hard_ok += p.ok ? 1 : 0;
    hard_direct += p.direct ? 1 : 0;
    hard_transit += p.transit ? 1 : 0;
    const Plan q = ompl_planner.plan(s0.state, s1.state);
    ompl_ms.push_back(1e3 * q.planning_time);
    ompl_ok += q.ok ? 1 : 0;
  }
  std::sort(hard_ms.begin(), hard_ms.end());
  std::sort(ompl_ms.begin(), ompl_ms.end());

  // pick and place choice (what TLRPS does before any motion): the grasp of one of the scenario's
  // objects and the release at an empty compartment that accepts it, or a spot in the staging or
  // scrap area, 200 random queries
  PickPlace pp(arm, ik, sc.component_types, sc.workcell, world);
  std::vector<std::pair<std::string, std::string>> objects;  // id, type
  for (const auto& kv : seen.objects())
    objects.emplace_back(kv.first, kv.second.type);
  std::uniform_int_distribution<std::size_t> which(0, objects.size() - 1);
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  std::vector<double> pp_ms;
  int pp_ok = 0;
  for (int q = 0; q < 200; ++q)
  {
    const auto& obj = objects[which(rng)];
    double x, y;
    std::string target;
    const wd::Compartment* empty = nullptr;
    for (const auto& c : sc.workcell.compartments)
    {
      bool occupied = false;
      for (const auto& kv : seen.objects())
        occupied = occupied || sc.workcell.compartmentAt(kv.second.x, kv.second.y) == &c;
      if (!occupied && c.acceptsType(obj.second))
        empty = &c;
    }
    const bool in = empty && q % 2 == 0 && !sc.workcell.compartmentAt(seen.find(obj.first)->x, seen.find(obj.first)->y);
    if (in)
    {
      x = empty->x;
      y = empty->y;
      target = empty->id;
    }
    else
    {
      // a free spot: no object within 4 cm
      const auto& area = sc.workcell.areas.at(q % 4 < 2 ? "staging" : "scrap");
      bool free_spot = false;
      while (!free_spot)
      {
        x = area.x + u(rng) * area.size_x;
        y = area.y + u(rng) * area.size_y;
        free_spot = true;
        for (const auto& kv : seen.objects())
          free_spot = free_spot && std::hypot(kv.second.x - x, kv.second.y - y) > 0.04;
      }
    }
    const auto s = std::chrono::steady_clock::now();
    const HandPose g = pp.pick(obj.first, obj.second);
    bool ok_q = g.ok;
    if (g.ok)
    {
      const Eigen::Isometry3d in_hand = world.scene().linkPoses(g.at).at(pp.handLink()).inverse() * g.object;
      ok_q = pp.place(obj.first, obj.second, in_hand, g.held_width, x, y, target, g.opening_deg).ok;
    }
    pp_ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - s).count());
    pp_ok += ok_q ? 1 : 0;
  }
  std::sort(pp_ms.begin(), pp_ms.end());

  // collision checks: random configurations within the limits
  std::vector<ArmState> configs(20000);
  for (auto& c : configs)
    for (std::size_t j = 0; j < 5; ++j)
    {
      std::uniform_real_distribution<double> q(arm.axes()[j].lower, arm.axes()[j].upper);
      c.q[j] = q(rng);
    }
  const auto c0 = std::chrono::steady_clock::now();
  int free_configs = 0;
  for (const auto& c : configs)
    free_configs += world.valid(c) ? 1 : 0;
  const double checks_rate = configs.size() / std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  std::printf("%-34s %14s\n", "measure", "value");
  std::printf("%-34s %14.2f\n", "planning p50 ms (200 queries)", plan_ms[plan_ms.size() / 2]);
  std::printf("%-34s %14.2f\n", "planning p95 ms", plan_ms[plan_ms.size() * 95 / 100]);
  std::printf("%-34s %13.1f%%\n", "planning success", 100.0 * planned / queries);
  std::printf("%-34s %13.1f%%\n", "  of which the direct path", 100.0 * direct / queries);
  std::printf("%-34s %14.2f\n", "hard planning p50 ms (200 queries)", hard_ms[hard_ms.size() / 2]);
  std::printf("%-34s %14.2f\n", "hard planning p95 ms", hard_ms[hard_ms.size() * 95 / 100]);
  std::printf("%-34s %13.1f%%\n", "hard planning success", 100.0 * hard_ok / hard_queries);
  std::printf("%-34s %13.1f%%\n", "  of which the direct path", 100.0 * hard_direct / hard_queries);
  std::printf("%-34s %13.1f%%\n", "  of which up, over and down", 100.0 * hard_transit / hard_queries);
  std::printf("%-34s %14.2f\n", "hard, OMPL alone: p50 ms", ompl_ms[ompl_ms.size() / 2]);
  std::printf("%-34s %14.2f\n", "hard, OMPL alone: p95 ms", ompl_ms[ompl_ms.size() * 95 / 100]);
  std::printf("%-34s %13.1f%%\n", "hard, OMPL alone: success", 100.0 * ompl_ok / hard_queries);
  std::printf("%-34s %14.2f\n", "grasp+release choice p50 ms", pp_ms[pp_ms.size() / 2]);
  std::printf("%-34s %14.2f\n", "grasp+release choice p95 ms", pp_ms[pp_ms.size() * 95 / 100]);
  std::printf("%-34s %13.1f%%\n", "grasp+release found", 100.0 * pp_ok / pp_ms.size());
  std::printf("%-34s %14.0f\n", "collision checks per second", checks_rate);
  std::printf("%-34s %14.0f\n", "IK solves per second", ik_rate);
  std::printf("%-34s %13.1f%%\n", "IK targets solved (reach band)", 100.0 * ok / targets.size());
  std::printf("%-34s %14.1f\n", "world model, 100 objects: p50 us", us[us.size() / 2]);
  std::printf("%-34s %14.1f\n", "world model, 100 objects: p99 us", us[us.size() * 99 / 100]);
  std::printf("goals: planning p50 < 10 ms, p95 < 50 ms, success >= 99 %%; collision checks >= 50,000/s\n");
  if (argc > 2)
  {
    std::ofstream out(argv[2]);
    out << "{\"planning_p50_ms\": " << plan_ms[plan_ms.size() / 2] << ", \"planning_p95_ms\": "
        << plan_ms[plan_ms.size() * 95 / 100] << ", \"planning_success\": " << double(planned) / queries
        << ", \"direct_fraction\": " << double(direct) / queries << ", \"hard_planning_p50_ms\": "
        << hard_ms[hard_ms.size() / 2] << ", \"hard_planning_p95_ms\": " << hard_ms[hard_ms.size() * 95 / 100]
        << ", \"hard_planning_success\": " << double(hard_ok) / hard_queries
        << ", \"hard_direct_fraction\": " << double(hard_direct) / hard_queries
        << ", \"hard_transit_fraction\": " << double(hard_transit) / hard_queries
        << ", \"hard_ompl_alone_p50_ms\": " << ompl_ms[ompl_ms.size() / 2]
        << ", \"hard_ompl_alone_p95_ms\": " << ompl_ms[ompl_ms.size() * 95 / 100]
        << ", \"hard_ompl_alone_success\": " << double(ompl_ok) / hard_queries
        << ", \"pick_place_choice_p50_ms\": " << pp_ms[pp_ms.size() / 2]
        << ", \"pick_place_choice_p95_ms\": " << pp_ms[pp_ms.size() * 95 / 100]
        << ", \"pick_place_found\": " << double(pp_ok) / pp_ms.size() << ", \"collision_checks_per_s\": " << checks_rate
        << ", \"ik_solves_per_s\": " << ik_rate << ", \"ik_solved_fraction\": " << double(ok) / targets.size()
        << ", \"world_model_100_objects_p50_us\": " << us[us.size() / 2]
        << ", \"world_model_100_objects_p99_us\": " << us[us.size() * 99 / 100] << "}\n";
    std::printf("written %s\n", argv[2]);
  }
  return 0;
}
