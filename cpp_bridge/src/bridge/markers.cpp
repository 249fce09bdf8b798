// rviz markers of the live node (markers.hpp).
#include "markers.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <set>

namespace safe_teleop_bridge {

visualization_msgs::MarkerArray buildMarkers(
    const std::vector<safe_teleop::Controller::CapsuleWorld>& capsules,
    const std::vector<safe_teleop::PairInfo>& pairs, const MeshMap& meshes,
    const std::string& frame, const ros::Time& stamp, const ros::Duration& lifetime) {
  using visualization_msgs::Marker;
  visualization_msgs::MarkerArray arr;
  std::set<std::string> hot;  // capsules in an active constraint
  for (const auto& p : pairs) {
    if (p.active) {
      hot.insert(p.a);
      hot.insert(p.b);
    }
  }
  auto base = [&](const std::string& ns, int id, int type) {
    Marker m;
    m.header.frame_id = frame;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.lifetime = lifetime;
    return m;
  };
  auto point = [](const Eigen::Vector3d& e) {
    geometry_msgs::Point pt;
    pt.x = e.x();
    pt.y = e.y();
    pt.z = e.z();
    return pt;
  };
  int id = 0;
  for (const auto& c : capsules) {
    const bool active = hot.count(c.name) > 0;
    Marker ends = base("bridge_capsule_ends", id, Marker::SPHERE_LIST);
    Marker body = base("bridge_capsules", id, Marker::CYLINDER);
    for (auto* m : {&ends, &body}) {
      m->color.r = active ? 1.0f : 0.2f;
      m->color.g = active ? 0.1f : 0.6f;
      m->color.b = active ? 0.1f : 1.0f;
      m->color.a = 0.35f;
    }
    ends.scale.x = ends.scale.y = ends.scale.z = 2 * c.radius;
    ends.points.push_back(point(c.a));
    ends.points.push_back(point(c.b));
    const Eigen::Vector3d axis = c.b - c.a;
    const double len = axis.norm();
    const Eigen::Quaterniond qrot =
        len > 1e-9 ? Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis / len)
                   : Eigen::Quaterniond::Identity();
    body.pose.position = point(0.5 * (c.a + c.b));
    body.pose.orientation.x = qrot.x();
    body.pose.orientation.y = qrot.y();
    body.pose.orientation.z = qrot.z();
    body.pose.orientation.w = qrot.w();
    body.scale.x = body.scale.y = 2 * c.radius;
    body.scale.z = std::max(len, 1e-4);
    arr.markers.push_back(ends);
    arr.markers.push_back(body);
    ++id;
  }
  id = 0;
  for (const auto& kv : meshes) {
    const auto& ob = kv.second;
    Marker m = base("bridge_obstacles", id++, Marker::TRIANGLE_LIST);
    m.scale.x = m.scale.y = m.scale.z = 1.0;
    m.color.r = 1.0f;
    m.color.g = 0.6f;
    m.color.a = 0.4f;
    for (const auto& t : ob.second) {
      for (int k = 0; k < 3; ++k) m.points.push_back(point(ob.first[t[k]]));
    }
    arr.markers.push_back(m);
  }
  Marker lines = base("bridge_closest_points", 0, Marker::LINE_LIST);
  lines.scale.x = 0.005;
  for (const auto& p : pairs) {
    if (!p.in_qp) continue;
    std_msgs::ColorRGBA col;
    col.r = 1.0f;
    col.g = p.active ? 0.0f : 0.9f;
    col.a = 1.0f;
    for (const auto* e : {&p.point_a, &p.point_b}) {
      lines.points.push_back(point(*e));
      lines.colors.push_back(col);
    }
  }
  if (lines.points.empty()) lines.action = Marker::DELETE;
  arr.markers.push_back(lines);
  return arr;
}

}  // namespace safe_teleop_bridge
