// train_classifier: renders the training data set of the component shapes with the camera model over
// random poses, lighting, noise and blur, fits the classifier, and writes the data set, a held-out set
// (another seed) and the model. The same seed gives the same files.
//   rosrun vision_classifier train_classifier [--seed 1] [--images 500] [--per-image 8]
//          [--heldout-images 150] [--out DIR] [--camera camera.yaml] [--types component_types.yaml]
#include "vision_classifier/dataset.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

using namespace vision_classifier;

int main(int argc, char** argv)
{
  std::string out = VISION_DATA_DIR;
  const std::string desc = DESCRIPTION_DIR;
  std::string camera_file = desc + "/config/camera.yaml", types_file = desc + "/config/component_types.yaml",
              workcell_file = desc + "/config/workcell.yaml";
  unsigned seed = 1;
  int images = 500, per_image = 8, heldout_images = 150;
  for (int i = 1; i < argc; ++i)
  {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc)
      {
        std::fprintf(stderr, "train_classifier: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--seed")
      seed = static_cast<unsigned>(std::stoul(next()));
    else if (a == "--images")
      images = std::stoi(next());
    else if (a == "--per-image")
      per_image = std::stoi(next());
    else if (a == "--heldout-images")
      heldout_images = std::stoi(next());
    else if (a == "--out")
      out = next();
    else if (a == "--camera")
      camera_file = next();
    else if (a == "--types")
      types_file = next();
    else
    {
      std::fprintf(stderr, "usage: train_classifier [--seed N] [--images N] [--per-image N] [--heldout-images N] "
                           "[--out DIR] [--camera FILE] [--types FILE]\n");
      return 2;
    }
  }
  try
  {
    const CameraModel cam = CameraModel::fromFile(camera_file);
    const auto types = workcell_description::loadComponentTypes(types_file);
    const auto wc = workcell_description::loadWorkcell(workcell_file, types);
    const Renderer renderer(cam, wc);
    const auto train = generate(renderer, types, seed, images, per_image);
    const auto heldout = generate(renderer, types, seed + 1000000u, heldout_images, per_image);
    std::map<std::string, std::vector<Features>> by_class;
    for (const auto& s : train)
      by_class[s.label].push_back(s.features);
    ShapeModel model = ShapeModel::fit(by_class);
    model.trained_from = "train.csv: seed " + std::to_string(seed) + ", " + std::to_string(images) + " images of " +
                         std::to_string(per_image) + " components";
    writeCsv(out + "/train.csv", train);
    writeCsv(out + "/heldout.csv", heldout);
    model.save(out + "/model.yaml");
    int right = 0;
    for (const auto& s : heldout)
    {
      std::string best;
      double d2, second;
      model.classify(s.features, &best, &d2, &second);
      right += best == s.label && d2 <= model.reject ? 1 : 0;
    }
    for (const auto& kv : by_class)
      std::printf("%-10s %5zu training samples\n", kv.first.c_str(), kv.second.size());
    std::printf("held out: %zu samples, %.2f %% classified right (reject beyond d2 = %.1f)\n", heldout.size(),
                100.0 * right / std::max<std::size_t>(heldout.size(), 1), model.reject);
    std::printf("written %s/train.csv, %s/heldout.csv, %s/model.yaml\n", out.c_str(), out.c_str(), out.c_str());
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "train_classifier: %s\n", e.what());
    return 1;
  }
  return 0;
}
