#include "vision_classifier/picture_memo.h"

namespace vision_classifier
{
bool sameCamera(const CameraModel& a, const CameraModel& b)
{
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy && a.cx == b.cx &&
         a.cy == b.cy && a.table_T_camera.matrix() == b.table_T_camera.matrix();
}

const std::vector<ShapeDetection>* PictureMemo::detections(const std::vector<std::uint8_t>& data, std::uint32_t width,
                                                           std::uint32_t height, const std::string& encoding,
                                                           const CameraModel& camera, const Classify& classify)
{
  if (have_ && width == width_ && height == height_ && encoding == encoding_ && sameCamera(camera, camera_) &&
      data == data_)
  {
    ++reused_;
    return &detections_;
  }
  std::vector<ShapeDetection> found;
  if (!classify(&found))
    return nullptr;
  ++classified_;
  have_ = true;
  data_ = data;
  width_ = width;
  height_ = height;
  encoding_ = encoding;
  camera_ = camera;
  detections_ = std::move(found);
  return &detections_;
}
}  // namespace vision_classifier
