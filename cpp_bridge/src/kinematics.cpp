#include "safe_teleop_core/kinematics.hpp"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <deque>
#include <limits>
#include <stdexcept>

namespace safe_teleop {

namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << pose.position.x, pose.position.y, pose.position.z;
  T.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y,
                                  pose.rotation.z).normalized().toRotationMatrix();
  return T;
}

}  // namespace

KinematicModel::KinematicModel(const std::string& urdf_xml,
                               const std::vector<std::string>& controlled_joints) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model || !model->getRoot()) {
    throw std::invalid_argument("urdfdom could not parse the URDF (see its log for the reason)");
  }
  const double inf = std::numeric_limits<double>::infinity();
  dofs_.push_back({"base_x", "base_prismatic", -inf, inf, 0.0});
  dofs_.push_back({"base_y", "base_prismatic", -inf, inf, 0.0});
  dofs_.push_back({"base_yaw", "base_revolute", -inf, inf, 0.0});
  dof_link_.assign(kBaseDofs, 0);

  std::unordered_map<std::string, int> wanted;
  for (size_t i = 0; i < controlled_joints.size(); ++i) {
    if (wanted.count(controlled_joints[i])) {
      throw std::invalid_argument("joint listed twice: " + controlled_joints[i]);
    }
    wanted[controlled_joints[i]] = kBaseDofs + static_cast<int>(i);
  }
  dofs_.resize(kBaseDofs + controlled_joints.size());
  dof_link_.resize(dofs_.size(), -1);

  // Breadth-first over the tree: parents come before children.
  Link root;
  root.name = model->getRoot()->name;
  links_.push_back(root);
  link_index_[root.name] = 0;
  std::deque<urdf::LinkConstSharedPtr> queue{model->getRoot()};
  while (!queue.empty()) {
    urdf::LinkConstSharedPtr parent = queue.front();
    queue.pop_front();
    const int parent_index = link_index_.at(parent->name);
    std::vector<urdf::LinkSharedPtr> children = parent->child_links;
    std::sort(children.begin(), children.end(),
              [](const urdf::LinkSharedPtr& a, const urdf::LinkSharedPtr& b) {
                return a->name < b->name;
              });
    for (const auto& child : children) {
      const urdf::JointConstSharedPtr& joint = child->parent_joint;
      Link link;
      link.name = child->name;
      link.parent = parent_index;
      link.origin = toIsometry(joint->parent_to_joint_origin_transform);
      link.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      if (link.axis.norm() > 0) link.axis.normalize();
      const bool revolute = joint->type == urdf::Joint::REVOLUTE ||
                            joint->type == urdf::Joint::CONTINUOUS;
      const bool prismatic = joint->type == urdf::Joint::PRISMATIC;
      link.chain_dofs = links_[parent_index].chain_dofs;
      auto it = wanted.find(joint->name);
      if (it != wanted.end()) {
        if (!revolute && !prismatic) {
          throw std::invalid_argument("controlled joint is not revolute/continuous/prismatic: " +
                                      joint->name);
        }
        link.joint_kind = revolute ? 1 : 2;
        link.dof = it->second;
        link.chain_dofs.push_back(link.dof);
        DofInfo info;
        info.name = joint->name;
        info.type = joint->type == urdf::Joint::REVOLUTE
                        ? "revolute"
                        : (joint->type == urdf::Joint::CONTINUOUS ? "continuous" : "prismatic");
        info.lower = joint->limits ? joint->limits->lower : -inf;
        info.upper = joint->limits ? joint->limits->upper : inf;
        info.velocity = joint->limits ? joint->limits->velocity : 0.0;
        if (joint->type == urdf::Joint::CONTINUOUS) {
          info.lower = -inf;
          info.upper = inf;
        }
        dofs_[link.dof] = info;
        dof_link_[link.dof] = static_cast<int>(links_.size());
        wanted.erase(it);
      }
      link_index_[link.name] = static_cast<int>(links_.size());
      links_.push_back(link);
      queue.push_back(child);
    }
  }
  if (!wanted.empty()) {
    throw std::invalid_argument("controlled joint not in the URDF: " + wanted.begin()->first);
  }
  poses_.assign(links_.size(), Eigen::Isometry3d::Identity());
}

std::vector<std::string> KinematicModel::dofNames() const {
  std::vector<std::string> names;
  for (const auto& d : dofs_) names.push_back(d.name);
  return names;
}

int KinematicModel::linkIndex(const std::string& name) const {
  auto it = link_index_.find(name);
  return it == link_index_.end() ? -1 : it->second;
}

void KinematicModel::update(const Eigen::VectorXd& q) {
  if (q.size() != dof()) {
    throw std::invalid_argument("q has " + std::to_string(q.size()) + " entries, expected " +
                                std::to_string(dof()));
  }
  Eigen::Isometry3d T_world_root = Eigen::Isometry3d::Identity();
  T_world_root.translation() << q[0], q[1], 0.0;
  T_world_root.linear() = Eigen::AngleAxisd(q[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base_position_ << q[0], q[1], 0.0;
  poses_[0] = T_world_root;
  for (size_t i = 1; i < links_.size(); ++i) {
    const Link& link = links_[i];
    Eigen::Isometry3d T = poses_[link.parent] * link.origin;
    if (link.dof >= 0) {
      const double v = q[link.dof];
      if (link.joint_kind == 1) {
        T.linear() = T.linear() * Eigen::AngleAxisd(v, link.axis).toRotationMatrix();
      } else {
        T.translation() += T.linear() * (link.axis * v);
      }
    }
    poses_[i] = T;
  }
  updated_ = true;
}

void KinematicModel::stashPoses() {
  stashed_poses_.swap(poses_);
  if (poses_.size() != stashed_poses_.size()) poses_.resize(stashed_poses_.size());
  stashed_base_position_ = base_position_;
}

void KinematicModel::restorePoses() {
  poses_.swap(stashed_poses_);
  base_position_ = stashed_base_position_;
}

bool KinematicModel::dofMovesLink(int d, int link) const {
  if (d < kBaseDofs) return true;
  const auto& chain = links_[link].chain_dofs;
  return std::find(chain.begin(), chain.end(), d) != chain.end();
}

void KinematicModel::pointJacobian(int link, const Eigen::Vector3d& p, Matrix6Xd& J) const {
  J.setZero(6, dof());
  // Virtual planar base: translations along world x, y and a rotation about world z through
  // the base origin.
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  const Eigen::Vector3d r = p - base_position_;
  J(0, 2) = -r.y();
  J(1, 2) = r.x();
  J(5, 2) = 1.0;
  for (int d : links_[link].chain_dofs) {
    const int li = dof_link_[d];
    const Eigen::Isometry3d& T = poses_[li];
    const Eigen::Vector3d a = T.linear() * links_[li].axis;
    if (links_[li].joint_kind == 1) {
      J.col(d).head<3>() = a.cross(p - T.translation());
      J.col(d).tail<3>() = a;
    } else {
      J.col(d).head<3>() = a;
    }
  }
}

void KinematicModel::pointJacobianLinear(int link, const Eigen::Vector3d& p,
                                         Matrix3Xd& J) const {
  J.setZero(3, dof());
  J(0, 0) = 1.0;
  J(1, 1) = 1.0;
  const Eigen::Vector3d r = p - base_position_;
  J(0, 2) = -r.y();
  J(1, 2) = r.x();
  for (int d : links_[link].chain_dofs) {
    const int li = dof_link_[d];
    const Eigen::Isometry3d& T = poses_[li];
    const Eigen::Vector3d a = T.linear() * links_[li].axis;
    J.col(d) = links_[li].joint_kind == 1 ? Eigen::Vector3d(a.cross(p - T.translation())) : a;
  }
}

}  // namespace safe_teleop
