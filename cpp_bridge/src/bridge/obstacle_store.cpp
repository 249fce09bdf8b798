// The obstacle set of the live node (obstacle_store.hpp).
#include "obstacle_store.hpp"

#include <stdexcept>

#include "ros_convert.hpp"
#include "safety_distance.hpp"

namespace st = safe_teleop;

namespace safe_teleop_bridge {

void ObstacleStore::readShapes(const moveit_msgs::CollisionObject& msg, Held& obj) const {
  for (size_t i = 0; i < msg.primitives.size(); ++i) {
    obj.shapes.push_back(st::primitiveShape(toPrimitive(msg.primitives[i])));
    if (i < msg.primitive_poses.size() && !poseValid(msg.primitive_poses[i], true)) {
      throw std::invalid_argument("primitive pose is not finite");
    }
    obj.shape_poses.push_back(i < msg.primitive_poses.size() ? toIsometry(msg.primitive_poses[i])
                                                             : Eigen::Isometry3d::Identity());
  }
  for (size_t i = 0; i < msg.meshes.size(); ++i) {
    obj.shapes.push_back(meshShape(msg.meshes[i]));
    if (i < msg.mesh_poses.size() && !poseValid(msg.mesh_poses[i], true)) {
      throw std::invalid_argument("mesh pose is not finite");
    }
    obj.shape_poses.push_back(i < msg.mesh_poses.size() ? toIsometry(msg.mesh_poses[i])
                                                        : Eigen::Isometry3d::Identity());
  }
}

ObstacleOp ObstacleStore::place(const std::string& id, const Held& obj, MeshMap& meshes) const {
  if (!poseValid(obj.pose, true)) throw std::invalid_argument("object pose is not finite");
  const Eigen::Isometry3d T = world_from_(obj.frame_id, obj.stamp) * toIsometry(obj.pose);
  ObstacleOp op;
  op.kind = ObstacleOp::kSet;
  op.id = id;
  op.d_safety_m = ownSafetyDistance(d_safety_, id);  // NaN: the controller's default
  for (size_t k = 0; k < obj.shapes.size(); ++k) {
    std::vector<Eigen::Vector3d> world;
    world.reserve(obj.shapes[k].vertices.size());
    for (const auto& v : obj.shapes[k].vertices) world.push_back(T * obj.shape_poses[k] * v);
    // Validated (convexity) and built here, on the obstacle thread, never in the control loop.
    op.parts.emplace_back(new st::ConvexObstacle(world, obj.shapes[k].triangles));
    meshes[id + "#" + std::to_string(k)] = std::make_pair(world, obj.shapes[k].triangles);
  }
  return op;
}

void ObstacleStore::commitMeshes(const std::string& id, MeshMap&& meshes) {
  for (auto it = meshes_.begin(); it != meshes_.end();) {
    it = isPartOf(it->first, id) ? meshes_.erase(it) : std::next(it);
  }
  for (auto& kv : meshes) meshes_[kv.first] = std::move(kv.second);
}

ObstacleOp ObstacleStore::clear() {
  objects_.clear();
  meshes_.clear();
  ObstacleOp op;
  op.kind = ObstacleOp::kClear;
  return op;
}

ObstacleOp ObstacleStore::apply(const moveit_msgs::CollisionObject& msg) {
  using moveit_msgs::CollisionObject;
  if (msg.operation == CollisionObject::REMOVE) {
    if (msg.id.empty()) return clear();
    objects_.erase(msg.id);
    commitMeshes(msg.id, MeshMap());
    ObstacleOp op;
    op.kind = ObstacleOp::kRemove;
    op.id = msg.id;
    return op;
  }
  if (msg.id.empty()) throw std::invalid_argument("empty id");
  if (msg.operation == CollisionObject::ADD || msg.operation == CollisionObject::APPEND) {
    Held obj;
    const bool append = msg.operation == CollisionObject::APPEND && objects_.count(msg.id);
    if (append) {
      obj = objects_[msg.id];
    } else {
      obj.frame_id = msg.header.frame_id;
      obj.stamp = msg.header.stamp;
      obj.pose = msg.pose;
    }
    Held added;
    readShapes(msg, added);
    if (append && msg.header.frame_id != obj.frame_id) {
      // Shapes of an APPEND in another frame: express them in the object's frame.
      const Eigen::Isometry3d T =
          (world_from_(obj.frame_id, obj.stamp) * toIsometry(obj.pose)).inverse() *
          world_from_(msg.header.frame_id, msg.header.stamp) * toIsometry(msg.pose);
      for (auto& p : added.shape_poses) p = T * p;
    } else if (append) {
      const Eigen::Isometry3d T = toIsometry(obj.pose).inverse() * toIsometry(msg.pose);
      for (auto& p : added.shape_poses) p = T * p;
    }
    obj.shapes.insert(obj.shapes.end(), added.shapes.begin(), added.shapes.end());
    obj.shape_poses.insert(obj.shape_poses.end(), added.shape_poses.begin(),
                           added.shape_poses.end());
    if (obj.shapes.empty()) throw std::invalid_argument("no mesh or primitive");
    MeshMap meshes;
    ObstacleOp op = place(msg.id, obj, meshes);
    objects_[msg.id] = obj;
    commitMeshes(msg.id, std::move(meshes));
    return op;
  }
  if (msg.operation == CollisionObject::MOVE) {
    auto it = objects_.find(msg.id);
    if (it == objects_.end()) throw std::invalid_argument("MOVE of an unknown object");
    Held moved = it->second;
    moved.frame_id = msg.header.frame_id.empty() ? moved.frame_id : msg.header.frame_id;
    moved.stamp = msg.header.stamp;
    moved.pose = msg.pose;
    // Old-style MOVE: new shape poses, in the order primitives then meshes.
    std::vector<geometry_msgs::Pose> poses = msg.primitive_poses;
    poses.insert(poses.end(), msg.mesh_poses.begin(), msg.mesh_poses.end());
    for (size_t k = 0; k < poses.size() && k < moved.shape_poses.size(); ++k) {
      if (!poseValid(poses[k], true)) throw std::invalid_argument("shape pose is not finite");
      moved.shape_poses[k] = toIsometry(poses[k]);
    }
    MeshMap meshes;
    ObstacleOp op = place(msg.id, moved, meshes);
    it->second = moved;
    commitMeshes(msg.id, std::move(meshes));
    return op;
  }
  throw std::invalid_argument("unknown operation " + std::to_string(msg.operation));
}

}  // namespace safe_teleop_bridge
