// The node's obstacle set as the CollisionObject stream left it (ADD, APPEND, MOVE, REMOVE), in
// object frames; each accepted message is turned into one ObstacleOp for the control loop, with
// the shapes already in the world frame and built (convexity check, FCL model), so the loop only
// moves pointers. Runs on the obstacle thread; not thread-safe on its own.
#pragma once

#include <moveit_msgs/CollisionObject.h>
#include <ros/time.h>

#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/shapes.hpp"

namespace safe_teleop_bridge {

// What the control loop does to the controller's obstacles. The controller holds object <id>
// as the parts "<id>#0", "<id>#1", ... (one per shape).
struct ObstacleOp {
  enum Kind { kSet, kRemove, kClear };
  Kind kind = kSet;
  std::string id;                                                // object id (kSet, kRemove)
  std::vector<std::unique_ptr<safe_teleop::ConvexObstacle>> parts;  // kSet: replaces the object
  double d_safety_m = std::numeric_limits<double>::quiet_NaN();  // own d_s (m); NaN: default
};

// World meshes (m) of the controller's parts, "<id>#k" -> (vertices, triangles): for markers.
using MeshMap =
    std::map<std::string, std::pair<std::vector<Eigen::Vector3d>, std::vector<Eigen::Vector3i>>>;

class ObstacleStore {
 public:
  // T_world_frame at a stamp (latest as the fallback); throws std::invalid_argument when there
  // is no transform.
  using WorldFrom = std::function<Eigen::Isometry3d(const std::string&, const ros::Time&)>;

  ObstacleStore(WorldFrom world_from, std::map<std::string, double> d_safety)
      : world_from_(std::move(world_from)), d_safety_(std::move(d_safety)) {}

  // Applies one message all or nothing: throws std::invalid_argument (bad shape, pose, frame,
  // operation), leaving the set unchanged.
  ObstacleOp apply(const moveit_msgs::CollisionObject& msg);
  ObstacleOp clear();
  size_t size() const { return objects_.size(); }
  const MeshMap& meshes() const { return meshes_; }

 private:
  // An object: its shapes in the object frame, their poses, and where it is.
  struct Held {
    std::string frame_id;
    ros::Time stamp;           // the message's stamp: tf is looked up there (latest as fallback)
    geometry_msgs::Pose pose;  // object pose in frame_id (identity when the message gave none)
    std::vector<safe_teleop::LocalShape> shapes;
    std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> shape_poses;
  };
  void readShapes(const moveit_msgs::CollisionObject& msg, Held& obj) const;
  // The object's parts in the world, built; fills the world meshes for the markers.
  ObstacleOp place(const std::string& id, const Held& obj, MeshMap& meshes) const;
  void commitMeshes(const std::string& id, MeshMap&& meshes);

  WorldFrom world_from_;
  std::map<std::string, double> d_safety_;  // object id -> own d_s (m)
  std::map<std::string, Held> objects_;
  MeshMap meshes_;
};

}  // namespace safe_teleop_bridge
