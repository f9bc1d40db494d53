#include "markers.h"

#include <cmath>

namespace tlrps_control
{
visualization_msgs::MarkerArray worldMarkers(Tlrps& tlrps, const ros::Time& stamp)
{
  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  arr.markers.push_back(clear);
  int id = 0;
  for (const auto& kv : tlrps.model().objects())
  {
    const auto& o = kv.second;
    const auto& ty = tlrps.types().at(o.type);
    visualization_msgs::Marker m;
    m.header.frame_id = "table";
    m.header.stamp = stamp;
    m.ns = "world_model";
    m.id = id++;
    const bool box = ty.shape == workcell_description::Shape::BOX;  // the others as cylinders
    m.type = box ? visualization_msgs::Marker::CUBE : visualization_msgs::Marker::CYLINDER;
    m.pose.position.x = o.x;
    m.pose.position.y = o.y;
    m.pose.position.z = ty.height() / 2.0;
    m.pose.orientation.z = std::sin(o.theta * M_PI / 360.0);
    m.pose.orientation.w = std::cos(o.theta * M_PI / 360.0);
    m.scale.x = ty.size[0];
    m.scale.y = box ? ty.size[1] : ty.size[0];
    m.scale.z = ty.height();
    m.color.r = o.held ? 1.0f : 0.2f;
    m.color.g = 0.6f;
    m.color.b = 1.0f;
    m.color.a = 0.5f;
    arr.markers.push_back(m);
    visualization_msgs::Marker t = m;
    t.ns = "world_model_ids";
    t.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    t.text = kv.first;
    t.pose.position.z = ty.height() + 0.02;
    t.scale.x = t.scale.y = 0;
    t.scale.z = 0.012;
    t.color.r = t.color.g = t.color.b = t.color.a = 1.0f;
    arr.markers.push_back(t);
  }
  if (!tlrps.executor().path().empty())
  {
    visualization_msgs::Marker path;
    path.header.frame_id = "table";
    path.header.stamp = stamp;
    path.ns = "planned_path";
    path.type = visualization_msgs::Marker::LINE_STRIP;
    path.scale.x = 0.003;
    path.color.g = 1.0f;
    path.color.a = 1.0f;
    const auto& wp = tlrps.executor().path();
    for (std::size_t i = 0; i + 1 < wp.size(); ++i)
      for (int k = 0; k < 10; ++k)
      {
        ArmState s = wp[i];
        for (std::size_t j = 0; j < s.q.size(); ++j)
          s.q[j] += (wp[i + 1].q[j] - wp[i].q[j]) * k / 10.0;
        const auto t = tlrps.executor().world().scene().linkPoses(s).at("tool_link").translation();
        geometry_msgs::Point p;
        p.x = t.x();
        p.y = t.y();
        p.z = t.z();
        path.points.push_back(p);
      }
    arr.markers.push_back(path);
  }
  return arr;
}
}  // namespace tlrps_control
