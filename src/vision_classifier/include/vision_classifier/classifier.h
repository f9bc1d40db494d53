// The shape classifier (no ROS): cv::Mat in, detections out.
//
// Segmentation: the objects' top faces are the brightest thing on the table (or, in a picture of
// unknown polarity, the class Otsu's threshold finds on the side the border is not). Touching objects
// are split where the distance transform shows two cores. Per blob: scale-free features (circularity,
// rectangularity, aspect of the minimum-area rectangle, solidity, polygon vertices, Hu moments), which
// a per-class Gaussian model trained on rendered examples classifies; a blob too far from every class
// is "unknown". With a calibration, the pose comes in table coordinates at the type's top face, its
// size is checked against the type's, and the orientation is reported within the shape's symmetry.
#pragma once

#include "vision_classifier/camera_model.h"

#include <opencv2/core.hpp>
#include <workcell_description/config.h>

#include <map>
#include <string>
#include <vector>

namespace vision_classifier
{
/** @brief The features of one blob, in this order in the model. */
struct Features
{
  static const std::vector<std::string>& names();
  std::vector<double> values;
};

/** @brief One detection: the type (or "unknown"), its pose and how sure the classifier is. */
struct ShapeDetection
{
  std::string type;
  double u = 0.0, v = 0.0;        // centroid of the top face, pixels
  double x = 0.0, y = 0.0;        // table frame (with a calibration)
  double theta = 0.0;             // degrees: table frame with a calibration, else image (counter-clockwise)
  double confidence = 0.0;
  double area_px = 0.0;
  std::vector<cv::Point> contour;
};

/** @brief The trained model: per class, the mean and spread of each feature. */
struct ShapeModel
{
  std::vector<std::string> classes;
  std::vector<std::vector<double>> mean, stddev;
  double reject = 30.0;  // squared standardized distance beyond which a blob is "unknown"
  std::string trained_from;

  /** @brief Fit each class's mean and spread to its samples. */
  static ShapeModel fit(const std::map<std::string, std::vector<Features>>& samples);
  void save(const std::string& path) const;
  /** @brief Throws std::runtime_error naming the file and the problem. */
  static ShapeModel load(const std::string& path);

  /** @brief The best class and its squared standardized distance; the second best's too. */
  void classify(const Features& f, std::string* best, double* d2, double* second_d2) const;
};

/** @brief Parameters of the detector, with their defaults. */
struct DetectorParams
{
  int threshold = 160;        // grey level of top faces; <= 0: Otsu, polarity from the picture's border
  double min_area_px = 20.0;  // smaller blobs are noise (the smallest top face, large.yaml's 9 mm wedge, is
                              // about 38 px at 1 m; at 60 px every part of the breadboard was dropped)
  double size_tolerance = 0.3;  // with a calibration: a top face off its type's area by more (plus edge_px
                                // along its outline) is "unknown"
  double edge_px = 0.7;         // pixels the blur and the threshold may move an outline by
  bool split_touching = true;
};

class Classifier
{
public:
  Classifier(const ShapeModel& model, const DetectorParams& params = DetectorParams());

  /** @brief Blobs and their features, pixels only (no classification). */
  std::vector<std::pair<std::vector<cv::Point>, Features>> blobs(const cv::Mat& image) const;

  /** @brief Detections in pixels (theta in the image): no calibration. */
  std::vector<ShapeDetection> detect(const cv::Mat& image) const;

  /** @brief Detections in table coordinates through the camera, sizes checked against the types. */
  std::vector<ShapeDetection> detect(const cv::Mat& image, const CameraModel& camera,
                                     const workcell_description::ComponentTypes& types) const;

  /** @brief The features of a contour. */
  static Features features(const std::vector<cv::Point>& contour);

  const ShapeModel& model() const
  {
    return model_;
  }

private:
  cv::Mat segment(const cv::Mat& gray) const;
  ShapeModel model_;
  DetectorParams params_;
};

/** @brief The orientation of a contour of `shape` in the image, degrees counter-clockwise from the image's
 *  +u axis as seen with v up, within the shape's symmetry. */
double contourAngle(const std::vector<cv::Point>& contour, const std::string& shape);

/** @brief Degrees after which the shape repeats: cylinder 0 (any), box 180, triangle 120. */
double symmetryPeriod(const std::string& shape);
double symmetryPeriod(workcell_description::Shape shape);

}  // namespace vision_classifier
