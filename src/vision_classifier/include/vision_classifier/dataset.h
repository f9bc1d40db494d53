// The training data set (no ROS): labelled examples rendered with the camera model over random poses,
// lighting, noise and blur, reproducibly from a seed. train_classifier writes them and the model;
// the tests and the benchmark draw held-out sets the same way with other seeds.
#pragma once

#include "vision_classifier/classifier.h"
#include "vision_classifier/render.h"

#include <random>
#include <string>
#include <vector>

namespace vision_classifier
{
/** @brief One labelled example: the shape, its blob's features and its true pose. */
struct Sample
{
  std::string label;  // the shape: cylinder, box, triangle
  std::string type;   // the component type
  Features features;
  double x = 0.0, y = 0.0, theta = 0.0;
};

/** @brief A scene of the data set: the picture and what is in it. */
struct Scene
{
  cv::Mat image;
  std::vector<std::string> types;
  std::vector<RenderObject> objects;
};

/** @brief Random realism: lighting gradient and direction, brightness, noise, blur. */
RenderParams randomLook(std::mt19937& rng);

/** @brief A picture of `count` components of random types at random poses, none touching, within the
 *  camera's view of the table. */
Scene randomScene(const Renderer& renderer, const workcell_description::ComponentTypes& types, int count,
                  std::mt19937& rng);

/** @brief `images` scenes of `per_image` components each; every blob matched to the component it is. */
std::vector<Sample> generate(const Renderer& renderer, const workcell_description::ComponentTypes& types,
                             unsigned seed, int images, int per_image);

void writeCsv(const std::string& path, const std::vector<Sample>& samples);
std::vector<Sample> readCsv(const std::string& path);

/** @brief The suffix of a type set's files: "" for component_types.yaml (model.yaml, train.csv),
 *  "_small" for component_types_small.yaml (model_small.yaml, train_small.csv), and so on. */
std::string typeSetSuffix(const std::string& types_file);

/** @brief The model for a component types file: `dir`/model<suffix>.yaml if it exists (trained on that
 *  type set), else `dir`/model.yaml (the default types: busy.yaml's and wearout.yaml's have their
 *  shapes and sizes). */
std::string modelFor(const std::string& dir, const std::string& types_file);

}  // namespace vision_classifier
