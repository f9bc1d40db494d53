#include "vision_classifier/classifier.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vision_classifier
{
namespace
{
const double DEG = M_PI / 180.0;

// the smallest spread a feature may have in the model, so that one that barely varies in training
// (a box always has four vertices) does not make every small deviation infinitely unlikely
const std::vector<double> MIN_STD{ 0.02, 0.02, 0.03, 0.01, 0.35, 0.02, 0.01 };

/** @brief The pixel direction of the shape's reference axis (a box's long side, a triangle's vertex). */
cv::Point2d direction(const std::vector<cv::Point>& contour, workcell_description::Shape shape)
{
  using workcell_description::Shape;
  if (shape == Shape::BOX)
  {
    const cv::RotatedRect r = cv::minAreaRect(contour);
    cv::Point2f p[4];
    r.points(p);
    const cv::Point2f a = p[1] - p[0], b = p[2] - p[1];
    const cv::Point2f l = cv::norm(a) >= cv::norm(b) ? a : b;
    return cv::Point2d(l.x, l.y) / cv::norm(l);
  }
  if (shape == Shape::TRIANGLE)
  {
    std::vector<cv::Point2f> tri;
    std::vector<cv::Point> hull;
    cv::convexHull(contour, hull);
    std::vector<cv::Point2f> pts(hull.begin(), hull.end());
    cv::minEnclosingTriangle(pts, tri);
    const cv::Moments m = cv::moments(contour);
    const cv::Point2d c(m.m10 / m.m00, m.m01 / m.m00);
    if (tri.size() != 3)
      return cv::Point2d(1, 0);
    const cv::Point2d d(tri[0].x - c.x, tri[0].y - c.y);
    return d / std::max(cv::norm(d), 1e-9);
  }
  return cv::Point2d(1, 0);
}

double wrap(double a, double period)
{
  if (period <= 0.0)
    return 0.0;
  a = std::fmod(a, period);
  return a < 0.0 ? a + period : a;
}
}  // namespace

const std::vector<std::string>& Features::names()
{
  // (the second Hu moment is left out: it is near zero for a circle, a square and an equilateral
  // triangle, and its logarithm is then noise)
  static const std::vector<std::string> n{ "circularity", "rectangularity", "aspect", "solidity",
                                           "vertices",    "triangularity",  "hu1" };
  return n;
}

double symmetryPeriod(workcell_description::Shape shape)
{
  return workcell_description::ComponentType::shapeSymmetry(shape);
}

double symmetryPeriod(const std::string& shape)
{
  workcell_description::Shape s;
  return workcell_description::shapeFromName(shape, &s) ? symmetryPeriod(s) : 0.0;
}

double contourAngle(const std::vector<cv::Point>& contour, const std::string& shape)
{
  workcell_description::Shape s;
  if (!workcell_description::shapeFromName(shape, &s))
    return 0.0;  // a class that is no shape ("unknown") has no reference axis
  const cv::Point2d d = direction(contour, s);
  return wrap(std::atan2(-d.y, d.x) / DEG, symmetryPeriod(s));
}

Features Classifier::features(const std::vector<cv::Point>& c)
{
  Features f;
  const double area = std::max(cv::contourArea(c), 1.0);
  const double perim = std::max(cv::arcLength(c, true), 1.0);
  const cv::RotatedRect r = cv::minAreaRect(c);
  const double rl = std::max(r.size.width, r.size.height), rs = std::max(std::min(r.size.width, r.size.height), 1e-3f);
  std::vector<cv::Point> hull;
  cv::convexHull(c, hull);
  std::vector<cv::Point> poly;
  cv::approxPolyDP(c, poly, 0.04 * perim, true);
  // the smallest enclosing triangle of the hull is the contour's, and far cheaper to find
  std::vector<cv::Point2f> pts(hull.begin(), hull.end()), tri;
  const double tri_area = pts.size() >= 3 ? cv::minEnclosingTriangle(pts, tri) : area;
  const cv::Moments m = cv::moments(c);
  double hu[7];
  cv::HuMoments(m, hu);
  auto lg = [](double h) { return h == 0.0 ? 0.0 : -std::copysign(1.0, h) * std::log10(std::abs(h)); };
  f.values = { 4.0 * M_PI * area / (perim * perim),
               area / std::max(double(rl * rs), 1.0),
               rl / rs,
               area / std::max(cv::contourArea(hull), 1.0),
               std::min<double>(poly.size(), 8.0),
               area / std::max(tri_area, 1.0),
               lg(hu[0]) };
  return f;
}

ShapeModel ShapeModel::fit(const std::map<std::string, std::vector<Features>>& samples)
{
  ShapeModel m;
  const std::size_t n = Features::names().size();
  for (const auto& kv : samples)
  {
    if (kv.second.size() < 2)
      throw std::runtime_error("class " + kv.first + " has fewer than two samples");
    std::vector<double> mean(n, 0.0), var(n, 0.0);
    for (const auto& f : kv.second)
      for (std::size_t j = 0; j < n; ++j)
        mean[j] += f.values[j] / kv.second.size();
    for (const auto& f : kv.second)
      for (std::size_t j = 0; j < n; ++j)
        var[j] += (f.values[j] - mean[j]) * (f.values[j] - mean[j]) / (kv.second.size() - 1);
    std::vector<double> sd(n);
    for (std::size_t j = 0; j < n; ++j)
      sd[j] = std::max(std::sqrt(var[j]), MIN_STD[j]);
    m.classes.push_back(kv.first);
    m.mean.push_back(mean);
    m.stddev.push_back(sd);
  }
  // "unknown" beyond what 99.9 % of each class's own training samples reach, with room to spare
  std::vector<double> d2s;
  for (const auto& kv : samples)
    for (const auto& f : kv.second)
    {
      std::string best;
      double d2, second;
      m.classify(f, &best, &d2, &second);
      d2s.push_back(d2);
    }
  std::sort(d2s.begin(), d2s.end());
  m.reject = std::max(3.0 * d2s[std::min(d2s.size() - 1, d2s.size() * 999 / 1000)], 4.0 * n);
  return m;
}

void ShapeModel::classify(const Features& f, std::string* best, double* d2, double* second_d2) const
{
  *d2 = *second_d2 = 1e300;
  best->clear();
  for (std::size_t c = 0; c < classes.size(); ++c)
  {
    double s = 0.0;
    for (std::size_t j = 0; j < f.values.size(); ++j)
    {
      const double z = (f.values[j] - mean[c][j]) / stddev[c][j];
      s += z * z;
    }
    if (s < *d2)
    {
      *second_d2 = *d2;
      *d2 = s;
      *best = classes[c];
    }
    else if (s < *second_d2)
      *second_d2 = s;
  }
}

void ShapeModel::save(const std::string& path) const
{
  cv::FileStorage fs(path, cv::FileStorage::WRITE);
  if (!fs.isOpened())
    throw std::runtime_error(path + ": cannot write");
  fs << "trained_from" << trained_from;
  fs << "features" << Features::names();
  fs << "reject" << reject;
  fs << "classes" << "[";
  for (std::size_t c = 0; c < classes.size(); ++c)
    fs << "{" << "name" << classes[c] << "mean" << mean[c] << "stddev" << stddev[c] << "}";
  fs << "]";
}

ShapeModel ShapeModel::load(const std::string& path)
{
  cv::FileStorage fs;
  try
  {
    fs.open(path, cv::FileStorage::READ);
  }
  catch (const cv::Exception& e)
  {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (!fs.isOpened())
    throw std::runtime_error(path + ": cannot read the model (train one with train_classifier)");
  ShapeModel m;
  std::vector<std::string> names;
  fs["features"] >> names;
  if (names != Features::names())
    throw std::runtime_error(path + ": its features are not this classifier's: retrain with train_classifier");
  fs["reject"] >> m.reject;
  fs["trained_from"] >> m.trained_from;
  for (const auto& node : fs["classes"])
  {
    std::string name;
    std::vector<double> mean, sd;
    node["name"] >> name;
    node["mean"] >> mean;
    node["stddev"] >> sd;
    if (mean.size() != names.size() || sd.size() != names.size())
      throw std::runtime_error(path + ": class " + name + " has the wrong number of features");
    m.classes.push_back(name);
    m.mean.push_back(mean);
    m.stddev.push_back(sd);
  }
  if (m.classes.empty())
    throw std::runtime_error(path + ": no classes");
  return m;
}

Classifier::Classifier(const ShapeModel& model, const DetectorParams& params) : model_(model), params_(params)
{
}

cv::Mat Classifier::segment(const cv::Mat& image) const
{
  cv::Mat gray;
  if (image.channels() == 3)
    cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY);
  else if (image.channels() == 4)
    cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY);
  else
    gray = image;
  if (gray.depth() != CV_8U)
    gray.convertTo(gray, CV_8U);
  cv::Mat bin;
  if (params_.threshold > 0)
    cv::threshold(gray, bin, params_.threshold, 255, cv::THRESH_BINARY);
  else
  {
    // a picture of unknown polarity: the objects are what the border mostly is not
    cv::threshold(gray, bin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
    const int b = 2;
    const double border = (cv::sum(bin.rowRange(0, b))[0] + cv::sum(bin.rowRange(bin.rows - b, bin.rows))[0] +
                           cv::sum(bin.colRange(0, b))[0] + cv::sum(bin.colRange(bin.cols - b, bin.cols))[0]) /
                          (255.0 * 2 * b * (bin.rows + bin.cols));
    if (border > 0.5)
      cv::bitwise_not(bin, bin);
  }
  cv::morphologyEx(bin, bin, cv::MORPH_OPEN, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(3, 3)));
  return bin;
}

std::vector<std::pair<std::vector<cv::Point>, Features>> Classifier::blobs(const cv::Mat& image) const
{
  cv::Mat bin = segment(image);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(bin.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  std::vector<std::vector<cv::Point>> parts;
  for (auto& c : contours)
  {
    const double area = cv::contourArea(c);
    if (area < params_.min_area_px)
      continue;
    std::vector<cv::Point> hull;
    cv::convexHull(c, hull);
    const double solidity = area / std::max(cv::contourArea(hull), 1.0);
    if (!params_.split_touching || solidity > 0.955)
    {
      parts.push_back(c);
      continue;
    }
    // touching objects: as many cores as the distance transform shows, grown back by watershed
    const cv::Rect box = cv::boundingRect(c) + cv::Size(4, 4) - cv::Point(2, 2);
    const cv::Rect roi = box & cv::Rect(0, 0, bin.cols, bin.rows);
    cv::Mat mask = cv::Mat::zeros(roi.size(), CV_8U);
    cv::drawContours(mask, std::vector<std::vector<cv::Point>>{ c }, 0, cv::Scalar(255), cv::FILLED, cv::LINE_8,
                     cv::noArray(), 0, -roi.tl());
    cv::Mat dist;
    cv::distanceTransform(mask, dist, cv::DIST_L2, 5);
    double maxv;
    cv::minMaxLoc(dist, nullptr, &maxv);
    cv::Mat cores = dist > 0.6 * maxv;
    cv::Mat markers;
    const int n = cv::connectedComponents(cores, markers, 8, CV_32S);
    if (n <= 2)
    {
      parts.push_back(c);
      continue;
    }
    markers.setTo(n, mask == 0);  // the background is a marker of its own
    cv::Mat color;
    cv::cvtColor(mask, color, cv::COLOR_GRAY2BGR);
    cv::watershed(color, markers);
    for (int k = 1; k < n; ++k)
    {
      cv::Mat part = markers == k;
      std::vector<std::vector<cv::Point>> pc;
      cv::findContours(part, pc, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE, roi.tl());
      for (auto& q : pc)
        if (cv::contourArea(q) >= params_.min_area_px)
          parts.push_back(q);
    }
  }
  std::vector<std::pair<std::vector<cv::Point>, Features>> out;
  for (auto& p : parts)
    out.emplace_back(p, features(p));
  return out;
}

std::vector<ShapeDetection> Classifier::detect(const cv::Mat& image) const
{
  std::vector<ShapeDetection> out;
  for (const auto& b : blobs(image))
  {
    ShapeDetection d;
    std::string best;
    double d2, second;
    model_.classify(b.second, &best, &d2, &second);
    const cv::Moments m = cv::moments(b.first);
    d.u = m.m10 / m.m00;
    d.v = m.m01 / m.m00;
    d.area_px = m.m00;
    d.contour = b.first;
    if (d2 > model_.reject)
    {
      d.type = "unknown";
      d.confidence = static_cast<float>(std::min(1.0, d2 / model_.reject - 1.0));
    }
    else
    {
      d.type = best;
      // among the classes, how much more likely the best is than the runner-up
      d.confidence = 1.0 / (1.0 + std::exp(-0.5 * (second - d2)));
      d.theta = contourAngle(b.first, best);
    }
    out.push_back(d);
  }
  return out;
}

namespace
{
/** The length of a type's outline seen from above (m). */
double outlineLength(const workcell_description::ComponentType& type)
{
  const auto pts = type.outline();
  double len = 0.0;
  for (std::size_t i = 0; i < pts.size(); ++i)
  {
    const auto& a = pts[i];
    const auto& b = pts[(i + 1) % pts.size()];
    len += std::hypot(b.first - a.first, b.second - a.second);
  }
  return len;
}
}  // namespace

std::vector<ShapeDetection> Classifier::detect(const cv::Mat& image, const CameraModel& cam,
                                               const workcell_description::ComponentTypes& types) const
{
  std::vector<ShapeDetection> out = detect(image);
  for (auto& d : out)
  {
    // the shape the model names is the model's class name; the component type with that shape
    // (of several types of that shape, the one whose size the top face has)
    const workcell_description::ComponentType* ty = nullptr;
    double best_err = 1e9;
    for (const auto& kv : types)
      if (kv.first == d.type || workcell_description::shapeName(kv.second.shape) == d.type)
      {
        const double mpp = cam.metresPerPixel(kv.second.height());
        const double err = std::abs(d.area_px * mpp * mpp / kv.second.area() - 1.0);
        if (err < best_err)
        {
          best_err = err;
          ty = &kv.second;
        }
      }
    const double z = ty ? ty->height() : 0.04;  // the top face of an unknown blob: assume the usual height
    cam.pixelToTable(d.u, d.v, z, &d.x, &d.y);
    if (!ty)
    {
      d.type = "unknown";
      continue;
    }
    d.type = ty->name;
    const double mpp = cam.metresPerPixel(z);
    // the blur and the threshold move the outline by up to about edge_px: on a small part (large.yaml's
    // 9 mm wedge, 38 px) that alone takes a third of the area, on the default types (about 700 px) a tenth
    const double expected_px = ty->area() / (mpp * mpp);
    const double allowed_px = params_.size_tolerance * expected_px + params_.edge_px * outlineLength(*ty) / mpp;
    if (std::abs(d.area_px - expected_px) > allowed_px)
    {
      d.type = "unknown";  // the right shape at the wrong size
      d.confidence = 0.0;
      continue;
    }
    // the orientation in the table frame: the reference axis mapped through the calibration
    const cv::Point2d dir = direction(d.contour, ty->shape);
    double x1, y1;
    cam.pixelToTable(d.u + 10.0 * dir.x, d.v + 10.0 * dir.y, z, &x1, &y1);
    d.theta = wrap(std::atan2(y1 - d.y, x1 - d.x) / DEG, symmetryPeriod(ty->shape));
  }
  return out;
}

}  // namespace vision_classifier
