// Kinematic tree of a URDF (urdfdom + Eigen): forward kinematics and point Jacobians for the
// controller's generalized coordinates. No ROS headers.
//
// Generalized coordinates q (size dof()):
//   q[0..2] = [p_x (m), p_y (m), psi (rad)]: a planar virtual base, world -> URDF root
//             (base_footprint); always present in q, switched on/off by the controller;
//   q[3..]  = the "controlled" URDF joints, in the order given to the constructor.
// Every other movable URDF joint is held at 0. All frames are expressed in "world".
#pragma once

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <string>
#include <unordered_map>
#include <vector>

namespace safe_teleop {

using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

struct DofInfo {
  std::string name;   // "base_x", "base_y", "base_yaw" or the URDF joint name
  std::string type;   // "base_prismatic", "base_revolute", "revolute", "continuous", "prismatic"
  double lower;       // rad or m (-inf when unlimited)
  double upper;       // rad or m (+inf when unlimited)
  double velocity;    // rad/s or m/s (0 when the URDF gives none)
};

class KinematicModel {
 public:
  static constexpr int kBaseDofs = 3;

  // Throws std::invalid_argument on an unparsable URDF or an unknown / fixed joint name.
  KinematicModel(const std::string& urdf_xml, const std::vector<std::string>& controlled_joints);

  int dof() const { return static_cast<int>(dofs_.size()); }
  const std::vector<DofInfo>& dofs() const { return dofs_; }
  std::vector<std::string> dofNames() const;
  int numLinks() const { return static_cast<int>(links_.size()); }
  const std::string& linkName(int i) const { return links_[i].name; }
  // Index of a link, -1 when absent.
  int linkIndex(const std::string& name) const;
  const std::string& rootLink() const { return links_[0].name; }

  // Computes T_world_link for every link at q. Must be called before the queries below.
  void update(const Eigen::VectorXd& q);
  const Eigen::Isometry3d& linkPose(int link) const { return poses_[link]; }
  // Set the poses of the last update() aside (no copy: the buffers are swapped; call update()
  // before any query), and bring them back with restorePoses(): the same values as calling
  // update() again at that q, without recomputing them.
  void stashPoses();
  void restorePoses();

  // 6 x dof Jacobian [linear; angular] of the point p_world rigidly attached to `link`,
  // world-aligned (d p_world/dt = J.topRows(3) qdot; omega_world = J.bottomRows(3) qdot).
  void pointJacobian(int link, const Eigen::Vector3d& p_world, Matrix6Xd& J) const;
  // Linear part only (3 x dof).
  void pointJacobianLinear(int link, const Eigen::Vector3d& p_world, Matrix3Xd& J) const;
  // True when dof `d` moves `link`.
  bool dofMovesLink(int d, int link) const;

 private:
  struct Link {
    std::string name;
    int parent = -1;                 // link index, -1 for the root
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // T_parent_jointframe
    int joint_kind = 0;              // 0 fixed / held, 1 revolute, 2 prismatic
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           // in the joint (=child) frame
    int dof = -1;                    // index in q, -1 when not controlled
    std::vector<int> chain_dofs;     // controlled dofs (>= kBaseDofs) on the path from the root
  };
  std::vector<Link> links_;
  std::unordered_map<std::string, int> link_index_;
  std::vector<DofInfo> dofs_;
  std::vector<int> dof_link_;        // for dof >= kBaseDofs: the link whose parent joint it is
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> poses_;
  Eigen::Vector3d base_position_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> stashed_poses_;
  Eigen::Vector3d stashed_base_position_ = Eigen::Vector3d::Zero();
  bool updated_ = false;
};

}  // namespace safe_teleop
