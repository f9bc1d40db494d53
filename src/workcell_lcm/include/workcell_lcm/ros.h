// The workspace description between its plain form (workcell_lcm/codec.h) and its ROS mirror,
// workcell_msgs/WorkspaceDescription (/vision/workspace, frame_id "table").
#pragma once

#include <workcell_lcm/codec.h>
#include <workcell_msgs/WorkspaceDescription.h>

namespace workcell_lcm
{
/** @brief The ROS message as the plain workspace (sent_utime 0). */
inline Workspace fromMsg(const workcell_msgs::WorkspaceDescription& msg)
{
  Workspace ws;
  ws.utime = static_cast<std::int64_t>(msg.header.stamp.toNSec() / 1000);
  ws.frame = msg.frame;
  for (const auto& d : msg.detections)
    ws.detections.push_back(Detection{ d.type, d.x, d.y, d.theta, d.confidence });
  return ws;
}

/** @brief The plain workspace as the ROS message (frame_id "table"). */
inline workcell_msgs::WorkspaceDescription toMsg(const Workspace& ws)
{
  workcell_msgs::WorkspaceDescription msg;
  msg.header.stamp.fromNSec(static_cast<std::uint64_t>(ws.utime) * 1000);
  msg.header.frame_id = "table";
  msg.frame = ws.frame;
  for (const auto& d : ws.detections)
  {
    workcell_msgs::Detection m;
    m.type = d.type;
    m.x = d.x;
    m.y = d.y;
    m.theta = d.theta;
    m.confidence = static_cast<float>(d.confidence);
    msg.detections.push_back(m);
  }
  return msg;
}

}  // namespace workcell_lcm
