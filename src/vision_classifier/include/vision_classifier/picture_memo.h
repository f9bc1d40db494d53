// The last picture classified and what was found in it (no ROS). A camera that sees an unchanged scene
// sends the same picture again with a new stamp (camera_sim does not draw it again); the classifier
// does not classify it again either, if it comes through the same camera.
#pragma once

#include "vision_classifier/camera_model.h"
#include "vision_classifier/classifier.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vision_classifier
{
/** @brief True when the two cameras see alike: the same image size, intrinsics and pose, exactly. */
bool sameCamera(const CameraModel& a, const CameraModel& b);

class PictureMemo
{
public:
  /** @brief Classifies the picture into detections (false: it cannot be read, nothing found). */
  using Classify = std::function<bool(std::vector<ShapeDetection>*)>;

  /** @brief The detections of the picture (its pixels as they came, any encoding): those remembered
   *  when it is the last one classified again, through the same camera; else classify()'s, which
   *  are remembered. Null when classify() cannot read it (what was remembered stays). */
  const std::vector<ShapeDetection>* detections(const std::vector<std::uint8_t>& data, std::uint32_t width,
                                                std::uint32_t height, const std::string& encoding,
                                                const CameraModel& camera, const Classify& classify);

  /** @brief Pictures classified, and pictures answered from memory. */
  unsigned long classified() const
  {
    return classified_;
  }
  unsigned long reused() const
  {
    return reused_;
  }

private:
  bool have_ = false;
  std::vector<std::uint8_t> data_;
  std::uint32_t width_ = 0, height_ = 0;
  std::string encoding_;
  CameraModel camera_;
  std::vector<ShapeDetection> detections_;
  unsigned long classified_ = 0, reused_ = 0;
};
}  // namespace vision_classifier
