// tlrps_node's rviz markers: the world model's objects (by their type's shape, the held one in
// another colour), their ids, and the planned path of the tool point.
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include "tlrps_control/tlrps.h"

namespace tlrps_control
{
/** @brief The markers of TLRPS's world model and of the motion under way, frame "table". */
visualization_msgs::MarkerArray worldMarkers(Tlrps& tlrps, const ros::Time& stamp);
}  // namespace tlrps_control
