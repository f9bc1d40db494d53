// Plant benchmark (no ROS): the cost of one plant step with N objects, with the arm still and moving,
// and the real-time factor that gives at the plant's step. Prints a table and writes JSON.
#include "workcell_sim/plant.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

using namespace workcell_sim;
namespace wd = workcell_description;

namespace
{
struct Row
{
  int objects;
  bool moving;
  double us_per_step;
  double real_time_factor;
};

Row measure(const ArmModel& arm, const wd::ComponentTypes& types, const wd::Workcell& wc, int n, bool moving,
            double dt)
{
  Plant p(arm, types, wc);
  // n objects on a grid on the far side of the table, out of the arm's way
  const char* names[] = { "cylinder", "box", "triangle" };
  int placed = 0;
  for (int i = 0; placed < n && i < 400; ++i)
  {
    const double x = -0.15 + 0.05 * (i % 13), y = -0.38 + 0.05 * (i / 13);
    if (wc.inBin(x, y, 0.03) || std::hypot(x, y) < 0.12)
      continue;
    p.addObject(names[placed % 3], x, y, 10.0 * placed);
    ++placed;
  }
  const int steps = 4000;
  ArmState a = p.arm(), b = p.arm();
  a.q = { -0.6, 0.9, -1.2, -1.0, 0.0 };
  b.q = { 0.6, 0.9, -1.2, -1.0, 0.5 };
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < steps; ++k)
  {
    if (moving && !p.moving())
      p.followTrajectory({ TrajectoryPoint{ (k / 500) % 2 ? a.q : b.q, 0.0 } });
    p.step(dt);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return Row{ placed, moving, 1e6 * s / steps, dt * steps / s };
}
}  // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: plant_bench DESCRIPTION_DIR [OUT.json]\n");
    return 2;
  }
  const std::string dir = argv[1];
  const auto arm = ArmModel::fromFile(dir + "/urdf/alpha1.urdf");
  const auto types = wd::loadComponentTypes(dir + "/config/component_types.yaml");
  const auto wc = wd::loadWorkcell(dir + "/config/workcell.yaml", types);
  const double dt = 0.005;
  std::vector<Row> rows;
  for (int n : { 10, 100 })
    for (bool moving : { false, true })
      rows.push_back(measure(arm, types, wc, n, moving, dt));
  std::printf("%-8s %-7s %12s %16s\n", "objects", "arm", "us per step", "real-time factor");
  for (const auto& r : rows)
    std::printf("%-8d %-7s %12.1f %16.0f\n", r.objects, r.moving ? "moving" : "still", r.us_per_step,
                r.real_time_factor);
  std::printf("step %.3f s; goal: at least 100 x real time for the plant alone\n", dt);
  if (argc > 2)
  {
    std::ofstream out(argv[2]);
    out << "{\"plant\": [";
    for (std::size_t i = 0; i < rows.size(); ++i)
      out << (i ? ", " : "") << "{\"objects\": " << rows[i].objects << ", \"moving\": " << (rows[i].moving ? "true" : "false")
          << ", \"us_per_step\": " << rows[i].us_per_step << ", \"real_time_factor\": " << rows[i].real_time_factor << "}";
    out << "], \"step_s\": " << dt << "}\n";
    std::printf("written %s\n", argv[2]);
  }
  return 0;
}
