// The classifier on rendered pictures, no master: each class at many poses, touching objects, partial
// occlusion by the arm, shapes it was not trained on; the calibration; the data set's reproducibility.
#include <gtest/gtest.h>

#include <cmath>

#include "vision_classifier/dataset.h"
#include "vision_classifier/picture_memo.h"

#include <opencv2/imgproc.hpp>

using namespace vision_classifier;
namespace wd = workcell_description;

namespace
{
const std::string DESC = DESCRIPTION_DIR;

struct World
{
  CameraModel cam = CameraModel::fromFile(DESC + "/config/camera.yaml");
  wd::ComponentTypes types = wd::loadComponentTypes(DESC + "/config/component_types.yaml");
  wd::Workcell wc = wd::loadWorkcell(DESC + "/config/workcell.yaml", types);
  Renderer renderer{ cam, wc };
  Classifier classifier{ ShapeModel::load(DATA_DIR "/model.yaml") };
};

double angleError(double a, double b, double period)
{
  if (period <= 0.0)
    return 0.0;
  double d = std::fmod(std::abs(a - b), period);
  return std::min(d, period - d);
}

const ShapeDetection* nearest(const std::vector<ShapeDetection>& dets, double x, double y, double within = 0.01)
{
  const ShapeDetection* best = nullptr;
  for (const auto& d : dets)
    if (std::hypot(d.x - x, d.y - y) < within && (!best || std::hypot(d.x - x, d.y - y) < std::hypot(best->x - x, best->y - y)))
      best = &d;
  return best;
}
}  // namespace

TEST(Calibration, PixelToTableAndBack)
{
  World w;
  for (double u = 0; u <= 640; u += 80)
    for (double v = 0; v <= 480; v += 60)
      for (double z : { 0.0, 0.02, 0.04 })
      {
        double x, y, u2, v2;
        ASSERT_TRUE(w.cam.pixelToTable(u, v, z, &x, &y));
        ASSERT_TRUE(w.cam.project(Eigen::Vector3d(x, y, z), &u2, &v2));
        EXPECT_NEAR(u2, u, 1e-9);
        EXPECT_NEAR(v2, v, 1e-9);
      }
  // the image centre looks at the camera's foot; its right is table -y, its bottom table -x
  double x, y, x2, y2;
  w.cam.pixelToTable(w.cam.cx, w.cam.cy, 0.0, &x, &y);
  EXPECT_NEAR(x, 0.12, 1e-9);
  EXPECT_NEAR(y, 0.0, 1e-9);
  w.cam.pixelToTable(w.cam.cx + 100, w.cam.cy + 100, 0.0, &x2, &y2);
  EXPECT_NEAR(y2 - y, -0.1, 1e-9);
  EXPECT_NEAR(x2 - x, -0.1, 1e-9);
  EXPECT_NEAR(w.cam.metresPerPixel(0.04), 0.96e-3, 1e-12);
}

TEST(Classifier, EachClassAtManyPosesIsFoundWhereItIs)
{
  World w;
  std::mt19937 rng(77);  // not a training seed
  std::uniform_real_distribution<double> ux(-0.06, 0.33), uy(-0.27, 0.27), ut(0.0, 360.0);
  int total = 0, right = 0;
  std::vector<double> pos_err, ang_err;
  for (const auto& kv : w.types)
    for (int k = 0; k < 60; ++k)
    {
      const double x = ux(rng), y = uy(rng), t = ut(rng);
      const auto img = w.renderer.render({ objectOf(kv.second, x, y, t) }, {}, randomLook(rng), rng);
      const auto dets = w.classifier.detect(img, w.cam, w.types);
      ++total;
      const ShapeDetection* d = nearest(dets, x, y);
      ASSERT_NE(d, nullptr) << kv.first << " at " << x << ", " << y;
      if (d->type != kv.first)
        continue;
      ++right;
      pos_err.push_back(std::hypot(d->x - x, d->y - y));
      ang_err.push_back(angleError(d->theta, t, symmetryPeriod(kv.second.shape)));
      EXPECT_GT(d->confidence, 0.5);
    }
  EXPECT_GE(right, total * 99 / 100) << right << " of " << total;
  std::sort(pos_err.begin(), pos_err.end());
  std::sort(ang_err.begin(), ang_err.end());
  EXPECT_LT(pos_err[pos_err.size() * 95 / 100], 0.002);
  EXPECT_LT(ang_err[ang_err.size() * 95 / 100], 3.0);
}

TEST(Classifier, TheSmallPartsInTheBreadboardAreReadByTheShippedModel)
{
  // large.yaml's 10 x 10 breadboard: posts 8 to 9 mm across (8 or 9 pixels; a wedge's top face 38 px)
  // in its sockets among its walls, read by the model classifier_node takes for those types
  World w;
  const std::string types_file = DESC + "/config/component_types_small.yaml";
  const wd::ComponentTypes small = wd::loadComponentTypes(types_file);
  const wd::Workcell board = wd::loadWorkcell(DESC + "/config/workcell_10x10.yaml", small);
  const Renderer renderer(w.cam, board);
  ASSERT_EQ(modelFor(DATA_DIR, types_file), std::string(DATA_DIR) + "/model_small.yaml");
  const Classifier reader{ ShapeModel::load(modelFor(DATA_DIR, types_file)) };
  std::mt19937 rng(79);  // not a training seed
  std::uniform_real_distribution<double> ut(0.0, 360.0);
  std::vector<std::string> names;
  for (const auto& kv : small)
    names.push_back(kv.first);
  int total = 0, right = 0;
  std::vector<double> pos_err;
  for (int picture = 0; picture < 6; ++picture)
  {
    std::vector<RenderObject> objs;
    std::vector<std::string> truth;
    for (std::size_t k = picture % 2; k < board.compartments.size(); k += 2)   // every other socket: 50 a picture
    {
      const auto& c = board.compartments[k];
      truth.push_back(names[rng() % names.size()]);
      objs.push_back(objectOf(small.at(truth.back()), c.x, c.y, ut(rng)));
    }
    const auto dets = reader.detect(renderer.render(objs, {}, randomLook(rng), rng), w.cam, small);
    for (std::size_t i = 0; i < objs.size(); ++i)
    {
      ++total;
      const ShapeDetection* d = nearest(dets, objs[i].x, objs[i].y, 0.006);
      if (d == nullptr || d->type != truth[i])
        continue;
      ++right;
      pos_err.push_back(std::hypot(d->x - objs[i].x, d->y - objs[i].y));
    }
  }
  EXPECT_GE(right, total * 97 / 100) << right << " of " << total;
  ASSERT_FALSE(pos_err.empty());
  std::sort(pos_err.begin(), pos_err.end());
  EXPECT_LT(pos_err[pos_err.size() * 95 / 100], 0.002);
}

TEST(Classifier, TouchingObjectsAreSeparated)
{
  World w;
  std::mt19937 rng(5);
  const auto& cyl = w.types.at("cylinder");
  const auto& box = w.types.at("box");
  // two cylinders touching, and a box against a cylinder
  const std::vector<RenderObject> objs{ objectOf(cyl, 0.0, 0.10, 0.0), objectOf(cyl, 0.0, 0.1305, 0.0),
                                        objectOf(box, 0.0, -0.10, 0.0), objectOf(cyl, 0.0, -0.0725, 0.0) };
  const auto dets = w.classifier.detect(w.renderer.render(objs, {}, RenderParams(), rng), w.cam, w.types);
  ASSERT_EQ(dets.size(), 4u);
  for (const auto& o : objs)
  {
    const ShapeDetection* d = nearest(dets, o.x, o.y, 0.004);
    ASSERT_NE(d, nullptr) << o.x << ", " << o.y;
  }
  EXPECT_EQ(nearest(dets, 0.0, 0.10, 0.004)->type, "cylinder");
  EXPECT_EQ(nearest(dets, 0.0, 0.1305, 0.004)->type, "cylinder");
  EXPECT_EQ(nearest(dets, 0.0, -0.10, 0.004)->type, "box");
}

TEST(Classifier, PartlyHiddenByTheArmIsNeverTakenForAnotherType)
{
  World w;
  std::mt19937 rng(9);
  int wrong = 0, seen = 0;
  for (const auto& kv : w.types)
    for (double cover : { 0.2, 0.4, 0.6 })
    {
      const double x = 0.2, y = 0.15;
      RenderSolid link;  // a forearm crossing the object, above it
      link.pose.translation() = Eigen::Vector3d(x - 0.1 + cover * 0.03 - 0.015, y, 0.12);
      link.size = Eigen::Vector3d(0.2, 0.2, 0.03);
      const auto img = w.renderer.render({ objectOf(kv.second, x, y, 30.0) }, { link }, RenderParams(), rng);
      for (const auto& d : w.classifier.detect(img, w.cam, w.types))
      {
        ++seen;
        if (d.type != "unknown" && d.type != kv.first)
          ++wrong;
      }
    }
  EXPECT_EQ(wrong, 0) << "of " << seen << " detections";
}

TEST(Classifier, ShapesItWasNotTrainedOnAreUnknown)
{
  World w;
  std::mt19937 rng(11);
  RenderObject star, ell, big;
  for (int k = 0; k < 10; ++k)
  {
    const double r = k % 2 ? 0.009 : 0.022;
    star.outline.emplace_back(r * std::cos(k * M_PI / 5), r * std::sin(k * M_PI / 5));
  }
  star.x = 0.0;
  star.y = 0.1;
  ell.outline = { { -0.02, -0.02 }, { 0.02, -0.02 }, { 0.02, -0.008 }, { -0.008, -0.008 }, { -0.008, 0.02 }, { -0.02, 0.02 } };
  ell.x = 0.0;
  ell.y = -0.1;
  big = objectOf(w.types.at("cylinder"), 0.25, 0.2, 0.0);  // the right shape, twice the size
  for (auto& p : big.outline)
    p *= 2.0;
  const auto dets =
      w.classifier.detect(w.renderer.render({ star, ell, big }, {}, RenderParams(), rng), w.cam, w.types);
  ASSERT_EQ(dets.size(), 3u);
  for (const auto& d : dets)
    EXPECT_EQ(d.type, "unknown") << "at " << d.x << ", " << d.y;
}

TEST(Classifier, APictureOfEitherPolarityWithoutCalibration)
{
  World w;
  std::mt19937 rng(13);
  const std::vector<RenderObject> objs{ objectOf(w.types.at("cylinder"), 0.0, 0.1, 0.0),
                                        objectOf(w.types.at("box"), 0.0, -0.1, 30.0),
                                        objectOf(w.types.at("triangle"), -0.05, 0.0, 10.0) };
  RenderParams p;
  cv::Mat img = w.renderer.render(objs, {}, p, rng);
  DetectorParams otsu;
  otsu.threshold = 0;  // as classify_image: Otsu, polarity from the border
  const Classifier any(w.classifier.model(), otsu);
  for (bool invert : { false, true })
  {
    cv::Mat pic = invert ? 255 - img : img.clone();
    const auto dets = any.detect(pic);
    std::map<std::string, int> n;
    for (const auto& d : dets)
      ++n[d.type];
    EXPECT_EQ(n["cylinder"], 1) << (invert ? "dark on light" : "light on dark");
    EXPECT_EQ(n["box"], 1);
    EXPECT_EQ(n["triangle"], 1);
  }
}

TEST(Classifier, ADrawingThatIsNotOurRenderIsReadToo)
{
  // what a user might have: shapes drawn with OpenCV's primitives, dark on a light page, at sizes our
  // camera never sees, a little blurred
  World w;
  DetectorParams otsu;
  otsu.threshold = 0;
  const Classifier any(w.classifier.model(), otsu);
  cv::Mat page(480, 640, CV_8U, cv::Scalar(235));
  cv::circle(page, cv::Point(100, 120), 45, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
  cv::RotatedRect r(cv::Point2f(320, 120), cv::Size2f(130, 100), 25);
  cv::Point2f c[4];
  r.points(c);
  std::vector<cv::Point> rect(c, c + 4);
  cv::fillConvexPoly(page, rect, cv::Scalar(30), cv::LINE_AA);
  std::vector<cv::Point> tri{ { 480, 380 }, { 600, 380 }, { 540, 276 } };
  cv::fillConvexPoly(page, tri, cv::Scalar(30), cv::LINE_AA);
  cv::circle(page, cv::Point(150, 360), 70, cv::Scalar(30), cv::FILLED, cv::LINE_AA);
  cv::GaussianBlur(page, page, cv::Size(0, 0), 1.2);
  std::map<std::string, int> n;
  for (const auto& d : any.detect(page))
    ++n[d.type];
  EXPECT_EQ(n["cylinder"], 2);
  EXPECT_EQ(n["box"], 1);
  EXPECT_EQ(n["triangle"], 1);
  EXPECT_EQ(n["unknown"], 0);
}

TEST(PictureMemo, TheSamePictureThroughTheSameCameraIsClassifiedOnce)
{
  const World w;
  std::mt19937 rng(3);
  const cv::Mat img = w.renderer.render({ objectOf(w.types.at("box"), 0.10, 0.20, 30.0) }, {}, RenderParams(), rng);
  const std::vector<std::uint8_t> pixels(img.data, img.data + img.total());
  int calls = 0;
  const PictureMemo::Classify classify = [&](std::vector<ShapeDetection>* out) {
    ++calls;
    const cv::Mat view(img.rows, img.cols, CV_8UC1, const_cast<std::uint8_t*>(pixels.data()));
    *out = w.classifier.detect(view, w.cam, w.types);
    return true;
  };
  PictureMemo memo;
  const std::uint32_t W = img.cols, H = img.rows;
  const auto* first = memo.detections(pixels, W, H, "mono8", w.cam, classify);
  ASSERT_NE(first, nullptr);
  ASSERT_EQ(first->size(), 1u);
  const ShapeDetection box = first->front();
  EXPECT_EQ(box.type, "box");
  const auto* again = memo.detections(pixels, W, H, "mono8", w.cam, classify);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(calls, 1) << "the same picture again is not classified again";
  ASSERT_EQ(again->size(), 1u);
  EXPECT_EQ(again->front().x, box.x);
  EXPECT_EQ(memo.classified(), 1u);
  EXPECT_EQ(memo.reused(), 1u);

  // any change is another picture: one pixel, the encoding, the size, the camera's intrinsics or pose
  std::vector<std::uint8_t> one_pixel = pixels;
  one_pixel[one_pixel.size() / 2] ^= 1;
  memo.detections(one_pixel, W, H, "mono8", w.cam, classify);
  EXPECT_EQ(calls, 2);
  memo.detections(pixels, W, H, "mono8", w.cam, classify);
  EXPECT_EQ(calls, 3) << "only the last picture is remembered";
  memo.detections(pixels, W, H, "8UC1", w.cam, classify);
  EXPECT_EQ(calls, 4);
  memo.detections(pixels, H, W, "8UC1", w.cam, classify);
  EXPECT_EQ(calls, 5);
  CameraModel moved = w.cam;
  moved.table_T_camera.translation().x() += 1e-6;
  memo.detections(pixels, H, W, "8UC1", moved, classify);
  EXPECT_EQ(calls, 6);
  CameraModel zoomed = moved;
  zoomed.fx += 1e-9;
  memo.detections(pixels, H, W, "8UC1", zoomed, classify);
  EXPECT_EQ(calls, 7);
  EXPECT_TRUE(sameCamera(w.cam, w.cam));
  EXPECT_FALSE(sameCamera(w.cam, moved));

  // a picture that cannot be read finds nothing, and what was remembered stays
  memo.detections(pixels, W, H, "mono8", w.cam, classify);
  EXPECT_EQ(calls, 8);
  const PictureMemo::Classify unreadable = [&](std::vector<ShapeDetection>*) {
    ++calls;
    return false;
  };
  EXPECT_EQ(memo.detections(one_pixel, W, H, "yuv422", w.cam, unreadable), nullptr);
  EXPECT_EQ(calls, 9);
  const auto* kept = memo.detections(pixels, W, H, "mono8", w.cam, classify);
  EXPECT_EQ(calls, 9);
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->size(), 1u);
}

TEST(DataSet, TheSameSeedGivesTheSameSamplesAndModel)
{
  World w;
  const auto a = generate(w.renderer, w.types, 5, 6, 5);
  const auto b = generate(w.renderer, w.types, 5, 6, 5);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 20u);
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    EXPECT_EQ(a[i].label, b[i].label);
    EXPECT_EQ(a[i].features.values, b[i].features.values);
  }
  const auto c = generate(w.renderer, w.types, 6, 6, 5);
  EXPECT_FALSE(c.size() == a.size() && c[0].features.values == a[0].features.values) << "another seed differs";
  // the committed data sets and models are what train_classifier writes, one of each type set
  for (const std::string suffix : { "", "_small" })
  {
    const auto train = readCsv(std::string(DATA_DIR) + "/train" + suffix + ".csv");
    std::map<std::string, std::vector<Features>> by;
    for (const auto& s : train)
      by[s.label].push_back(s.features);
    const ShapeModel fitted = ShapeModel::fit(by);
    const ShapeModel shipped = ShapeModel::load(std::string(DATA_DIR) + "/model" + suffix + ".yaml");
    ASSERT_EQ(fitted.classes, shipped.classes) << suffix;
    for (std::size_t c2 = 0; c2 < fitted.classes.size(); ++c2)
      for (std::size_t j = 0; j < fitted.mean[c2].size(); ++j)
        EXPECT_NEAR(fitted.mean[c2][j], shipped.mean[c2][j], 1e-6) << suffix;
  }
}

TEST(DataSet, EachTypeSetHasItsModelAndAnyOtherTheDefault)
{
  EXPECT_EQ(typeSetSuffix("/x/config/component_types.yaml"), "");
  EXPECT_EQ(typeSetSuffix("/x/config/component_types_small.yaml"), "_small");
  EXPECT_EQ(typeSetSuffix("parts.yaml"), "_parts");
  EXPECT_EQ(modelFor(DATA_DIR, DESC + "/config/component_types.yaml"), std::string(DATA_DIR) + "/model.yaml");
  // the wear-out types have the default shapes and sizes, and no model of their own
  EXPECT_EQ(modelFor(DATA_DIR, DESC + "/config/component_types_wearout.yaml"), std::string(DATA_DIR) + "/model.yaml");
}

int main(int argc, char** argv)
{
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
