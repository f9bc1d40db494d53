// vision_bench (no ROS): time per 640 x 480 frame with 30 objects, and on a held-out set rendered with
// a seed the training never saw: classification accuracy, position error p95, orientation error p95.
// Prints a table and writes JSON.   vision_bench DESCRIPTION_DIR MODEL.yaml [OUT.json]
#include "vision_classifier/dataset.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

using namespace vision_classifier;

int main(int argc, char** argv)
{
  if (argc < 3)
  {
    std::fprintf(stderr, "usage: vision_bench DESCRIPTION_DIR MODEL.yaml [OUT.json]\n");
    return 2;
  }
  const std::string desc = argv[1];
  const CameraModel cam = CameraModel::fromFile(desc + "/config/camera.yaml");
  const auto types = workcell_description::loadComponentTypes(desc + "/config/component_types.yaml");
  const auto wc = workcell_description::loadWorkcell(desc + "/config/workcell.yaml", types);
  const Renderer renderer(cam, wc);
  const Classifier classifier(ShapeModel::load(argv[2]));

  // frame time: 30 objects a picture
  std::mt19937 rng(424242);
  std::vector<double> ms;
  int objects_in_frames = 0;
  for (int k = 0; k < 100; ++k)
  {
    const Scene s = randomScene(renderer, types, 30, rng);
    objects_in_frames += static_cast<int>(s.objects.size());
    for (int rep = 0; rep < 3; ++rep)
    {
      const auto t0 = std::chrono::steady_clock::now();
      const auto dets = classifier.detect(s.image, cam, types);
      ms.push_back(1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  }
  std::sort(ms.begin(), ms.end());

  // held out: train_classifier's held-out seed (its training seed 1 + 1000000), full pictures
  std::mt19937 hrng(1000001u + 7u);
  int total = 0, right = 0, unknown = 0, missed = 0;
  std::vector<double> pos, ang;
  for (int k = 0; k < 300; ++k)
  {
    const Scene s = randomScene(renderer, types, 8, hrng);
    const auto dets = classifier.detect(s.image, cam, types);
    for (std::size_t i = 0; i < s.objects.size(); ++i)
    {
      const auto& o = s.objects[i];
      ++total;
      const ShapeDetection* best = nullptr;
      for (const auto& d : dets)
        if (std::hypot(d.x - o.x, d.y - o.y) < 0.01 && (!best || std::hypot(d.x - o.x, d.y - o.y) < std::hypot(best->x - o.x, best->y - o.y)))
          best = &d;
      if (!best)
      {
        ++missed;
        continue;
      }
      if (best->type == "unknown")
        ++unknown;
      if (best->type != s.types[i])
        continue;
      ++right;
      pos.push_back(std::hypot(best->x - o.x, best->y - o.y));
      const double period = symmetryPeriod(types.at(s.types[i]).shape);
      if (period > 0.0)
      {
        double d = std::fmod(std::abs(best->theta - o.theta), period);
        ang.push_back(std::min(d, period - d));
      }
    }
  }
  std::sort(pos.begin(), pos.end());
  std::sort(ang.begin(), ang.end());
  const double acc = 100.0 * right / total;
  const double pos95 = 1e3 * pos[pos.size() * 95 / 100], ang95 = ang[ang.size() * 95 / 100];
  std::printf("%-44s %12s\n", "measure", "value");
  std::printf("%-44s %12.2f\n", "frame, 640 x 480, 30 objects: p50 ms", ms[ms.size() / 2]);
  std::printf("%-44s %12.2f\n", "frame, 640 x 480, 30 objects: p95 ms", ms[ms.size() * 95 / 100]);
  std::printf("%-44s %12d\n", "held-out objects", total);
  std::printf("%-44s %11.2f%%\n", "held-out accuracy", acc);
  std::printf("%-44s %12d\n", "  of the wrong: unknown / not found", unknown + missed);
  std::printf("%-44s %12.2f\n", "position error p95 mm", pos95);
  std::printf("%-44s %12.2f\n", "orientation error p95 deg (box, triangle)", ang95);
  std::printf("goals: frame < 5 ms; accuracy >= 99.5 %%; position p95 < 2 mm; orientation p95 < 3 deg\n");
  if (argc > 3)
  {
    std::ofstream out(argv[3]);
    out << "{\"frame_30_objects_p50_ms\": " << ms[ms.size() / 2] << ", \"frame_30_objects_p95_ms\": "
        << ms[ms.size() * 95 / 100] << ", \"heldout_objects\": " << total << ", \"heldout_accuracy\": " << acc / 100.0
        << ", \"position_error_p95_mm\": " << pos95 << ", \"orientation_error_p95_deg\": " << ang95 << "}\n";
    std::printf("written %s\n", argv[3]);
  }
  return 0;
}
