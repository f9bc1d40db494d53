// The workspace description in plain C++ (no ROS, no LCM): the detection type that the vision system
// sends and TLRPS's world model reads. workcell_lcm/codec.h puts it on LCM, workcell_lcm/ros.h on ROS.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace workcell_lcm
{
/** @brief One detection of a frame: a component type (or "unknown"), its pose in the table frame
 *  (metres, degrees within the shape's symmetry) and the classifier's confidence. The one detection
 *  type of the vision system's output and of TLRPS's world model. */
struct Detection
{
  std::string type;
  double x = 0.0;
  double y = 0.0;
  double theta = 0.0;
  double confidence = 1.0;
};

/** @brief One frame's workspace description. */
struct Workspace
{
  std::int64_t utime = 0;       // ROS time of the image, microseconds
  std::int64_t sent_utime = 0;  // ROS time when it was sent, microseconds (latency measurements)
  std::uint32_t frame = 0;      // frame number, increasing by one per image
  std::vector<Detection> detections;
};

}  // namespace workcell_lcm
