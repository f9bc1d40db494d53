// train_classifier: renders the training data set of the component shapes with the camera model over
// random poses, lighting, noise and blur, fits the classifier, and writes the data set, a held-out set
// (another seed) and the model. The same seed gives the same files.
//   rosrun vision_classifier train_classifier [--seed 1] [--images 500] [--per-image 8]
//          [--heldout-images 150] [--out DIR] [--camera camera.yaml]
//          [--types component_types.yaml --workcell workcell.yaml]...
// Each --types and --workcell pair is a set of component types seen over its workcell, with a model of
// its own (model<suffix>.yaml, train<suffix>.csv, heldout<suffix>.csv: typeSetSuffix); by default two:
// the default types over the 3 x 3 bin (model.yaml) and the small parts over the 10 x 10 breadboard
// (model_small.yaml, for large.yaml). classifier_node takes the one of its scenario's types (modelFor).
#include "vision_classifier/dataset.h"

#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

using namespace vision_classifier;

int main(int argc, char** argv)
{
  std::string out = VISION_DATA_DIR;
  const std::string desc = DESCRIPTION_DIR;
  std::string camera_file = desc + "/config/camera.yaml";
  std::vector<std::string> types_files, workcell_files;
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
      types_files.push_back(next());
    else if (a == "--workcell")
      workcell_files.push_back(next());
    else
    {
      std::fprintf(stderr, "usage: train_classifier [--seed N] [--images N] [--per-image N] [--heldout-images N] "
                           "[--out DIR] [--camera FILE] [--types FILE --workcell FILE]...\n");
      return 2;
    }
  }
  if (types_files.empty() && workcell_files.empty())
  {
    types_files = { desc + "/config/component_types.yaml", desc + "/config/component_types_small.yaml" };
    workcell_files = { desc + "/config/workcell.yaml", desc + "/config/workcell_10x10.yaml" };
  }
  if (types_files.size() != workcell_files.size())
  {
    std::fprintf(stderr, "train_classifier: %zu --types but %zu --workcell: give them in pairs\n", types_files.size(),
                 workcell_files.size());
    return 2;
  }
  try
  {
    const CameraModel cam = CameraModel::fromFile(camera_file);
    for (std::size_t k = 0; k < types_files.size(); ++k)
    {
      const auto types = workcell_description::loadComponentTypes(types_files[k]);
      const auto wc = workcell_description::loadWorkcell(workcell_files[k], types);
      const Renderer renderer(cam, wc);
      const auto train = generate(renderer, types, seed, images, per_image);
      const auto heldout = generate(renderer, types, seed + 1000000u, heldout_images, per_image);
      std::map<std::string, std::vector<Features>> by_class;
      for (const auto& s : train)
        by_class[s.label].push_back(s.features);
      ShapeModel model = ShapeModel::fit(by_class);
      const std::string suffix = typeSetSuffix(types_files[k]);
      model.trained_from = "train" + suffix + ".csv: seed " + std::to_string(seed) + ", " + std::to_string(images) +
                           " images of " + std::to_string(per_image) + " components of " +
                           types_files[k].substr(types_files[k].find_last_of('/') + 1);
      writeCsv(out + "/train" + suffix + ".csv", train);
      writeCsv(out + "/heldout" + suffix + ".csv", heldout);
      model.save(out + "/model" + suffix + ".yaml");
      int right = 0;
      for (const auto& s : heldout)
      {
        std::string best;
        double d2, second;
        model.classify(s.features, &best, &d2, &second);
        right += best == s.label && d2 <= model.reject ? 1 : 0;
      }
      std::printf("%s over %s:\n", types_files[k].c_str(), workcell_files[k].c_str());
      for (const auto& kv : by_class)
        std::printf("  %-10s %5zu training samples\n", kv.first.c_str(), kv.second.size());
      std::printf("  held out: %zu samples, %.2f %% classified right (reject beyond d2 = %.1f)\n", heldout.size(),
                  100.0 * right / std::max<std::size_t>(heldout.size(), 1), model.reject);
      std::printf("  written %s/train%s.csv, %s/heldout%s.csv, %s/model%s.yaml\n", out.c_str(), suffix.c_str(),
                  out.c_str(), suffix.c_str(), out.c_str(), suffix.c_str());
    }
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "train_classifier: %s\n", e.what());
    return 1;
  }
  return 0;
}
