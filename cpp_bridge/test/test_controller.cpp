// gtest: the bridge core on a tiny two-arm robot (no TIAGo needed): kinematics against finite
// differences, distances on known geometry, the QP solver, and the controller's failure paths.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "safe_teleop_core/collision.hpp"
#include "safe_teleop_core/controller.hpp"
#include "safe_teleop_core/kinematics.hpp"
#include "safe_teleop_core/qp.hpp"

using namespace safe_teleop;

namespace {

const char* kTwoArmUrdf = R"(<?xml version="1.0"?>
<robot name="two_arm">
  <link name="base"/><link name="torso"/>
  <link name="l1"/><link name="l2"/><link name="l_ee"/>
  <link name="r1"/><link name="r2"/><link name="r_ee"/>
  <joint name="torso_joint" type="prismatic"><parent link="base"/><child link="torso"/>
    <origin xyz="0 0 0.5"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="0.3" velocity="0.1" effort="100"/></joint>
  <joint name="l1_joint" type="revolute"><parent link="torso"/><child link="l1"/>
    <origin xyz="0 0.2 0.3" rpy="0.1 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="l2_joint" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz="0.3 0 0" rpy="0 0.2 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="l_ee_joint" type="fixed"><parent link="l2"/><child link="l_ee"/>
    <origin xyz="0.3 0 0"/></joint>
  <joint name="r1_joint" type="revolute"><parent link="torso"/><child link="r1"/>
    <origin xyz="0 -0.2 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="r2_joint" type="revolute"><parent link="r1"/><child link="r2"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="10"/></joint>
  <joint name="r_ee_joint" type="fixed"><parent link="r2"/><child link="r_ee"/>
    <origin xyz="0.3 0 0"/></joint>
</robot>)";

ControllerParams tinyParams() {
  ControllerParams p;
  p.controlled_joints = {"torso_joint", "l1_joint", "l2_joint", "r1_joint", "r2_joint"};
  p.left_ee_link = "l_ee";
  p.right_ee_link = "r_ee";
  return p;
}

std::vector<CapsuleSpec> tinyCapsules() {
  std::vector<CapsuleSpec> caps(2);
  caps[0].name = "left_forearm";
  caps[0].link = "l2";
  caps[0].p1 = Eigen::Vector3d(0.3, 0, 0);
  caps[0].radius = 0.04;
  caps[1].name = "right_forearm";
  caps[1].link = "r2";
  caps[1].p1 = Eigen::Vector3d(0.3, 0, 0);
  caps[1].radius = 0.04;
  return caps;
}

void boxMesh(const Eigen::Vector3d& c, const Eigen::Vector3d& size, std::vector<Eigen::Vector3d>& V,
             std::vector<Eigen::Vector3i>& F) {
  V.clear();
  for (int x : {-1, 1})
    for (int y : {-1, 1})
      for (int z : {-1, 1}) V.push_back(c + 0.5 * Eigen::Vector3d(x * size.x(), y * size.y(), z * size.z()));
  F = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
       {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
}

}  // namespace

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  KinematicModel model(kTwoArmUrdf, tinyParams().controlled_joints);
  ASSERT_EQ(model.dof(), 8);
  const int ee = model.linkIndex("l_ee");
  ASSERT_GE(ee, 0);
  std::srand(3);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Random(model.dof());
    model.update(q);
    const Eigen::Isometry3d T = model.linkPose(ee);
    Matrix6Xd J;
    model.pointJacobian(ee, T.translation(), J);
    const double h = 1e-7;
    for (int d = 0; d < model.dof(); ++d) {
      Eigen::VectorXd qh = q;
      qh[d] += h;
      model.update(qh);
      const Eigen::Isometry3d Th = model.linkPose(ee);
      const Eigen::Vector3d v = (Th.translation() - T.translation()) / h;
      const Eigen::AngleAxisd dR(Th.linear() * T.linear().transpose());
      const Eigen::Vector3d w = dR.axis() * dR.angle() / h;
      EXPECT_LT((v - J.col(d).head<3>()).norm(), 1e-5) << "dof " << d;
      EXPECT_LT((w - J.col(d).tail<3>()).norm(), 1e-5) << "dof " << d;
    }
  }
}

TEST(Kinematics, RejectsUnknownJoint) {
  EXPECT_THROW(KinematicModel(kTwoArmUrdf, {"nope"}), std::invalid_argument);
  EXPECT_THROW(KinematicModel("<robot", {}), std::invalid_argument);
}

TEST(Distances, CapsuleCapsuleKnownCases) {
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  // Parallel capsules 1 m apart along x, radii 0.1 and 0.2.
  DistanceResult d = capsuleCapsuleDistance(Eigen::Vector3d::Zero(), z, 0.1,
                                            Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(1, 0, 1), 0.2);
  EXPECT_NEAR(d.distance, 0.7, 1e-12);
  EXPECT_NEAR(d.normal.x(), 1.0, 1e-12);
  // Crossing axes: penetration by the sum of radii.
  d = capsuleCapsuleDistance(Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0), 0.1,
                             Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 1, 0), 0.1);
  EXPECT_NEAR(d.distance, -0.2, 1e-12);
}

TEST(Distances, CapsuleBoxSeparatedAndPenetrating) {
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  boxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 0.2, 0.2), V, F);
  ConvexObstacle box(V, F);
  // Horizontal capsule 0.5 m above the box centre: 0.5 - 0.1 - 0.05 = 0.35.
  DistanceResult d = box.distanceToCapsule(Eigen::Vector3d(-0.3, 0, 0.5),
                                           Eigen::Vector3d(0.3, 0, 0.5), 0.05);
  EXPECT_NEAR(d.distance, 0.35, 1e-9);
  EXPECT_NEAR(d.normal.z(), -1.0, 1e-9);  // from the capsule toward the box
  // Overlapping, axis outside: 0.12 - 0.1 - 0.05 = -0.03 (exact path).
  d = box.distanceToCapsule(Eigen::Vector3d(-0.3, 0, 0.12), Eigen::Vector3d(0.3, 0, 0.12), 0.05);
  EXPECT_NEAR(d.distance, -0.03, 1e-9);
  // Axis through the box: depth 0.1 + 0.05 along the best face.
  d = box.distanceToCapsule(Eigen::Vector3d(-0.3, 0, 0.0), Eigen::Vector3d(0.3, 0, 0.0), 0.05);
  EXPECT_NEAR(d.distance, -0.15, 1e-9);
  // A sphere (zero-length capsule).
  d = box.distanceToCapsule(Eigen::Vector3d(0, 0, 0.4), Eigen::Vector3d(0, 0, 0.4), 0.1);
  EXPECT_NEAR(d.distance, 0.2, 1e-9);
}

TEST(Distances, BadObstacleThrows) {
  std::vector<Eigen::Vector3d> box_v;
  std::vector<Eigen::Vector3i> box_f;
  boxMesh(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.2, 0.2, 0.2), box_v, box_f);
  box_v.push_back(Eigen::Vector3d(0.5, 0, 0));  // a vertex outside the faces: not convex
  EXPECT_THROW(ConvexObstacle(box_v, box_f), std::invalid_argument);
  std::vector<Eigen::Vector3d> V(4, Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3i> F(4, Eigen::Vector3i(0, 1, 7));
  EXPECT_THROW(ConvexObstacle(V, F), std::invalid_argument);
  V[0].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ConvexObstacle(V, {{0, 1, 2}}), std::invalid_argument);
}

TEST(Qp, KnownSolutionAndInfeasibility) {
  DenseQpSolver solver;
  Eigen::MatrixXd H = Eigen::MatrixXd::Identity(2, 2);
  Eigen::VectorXd g(2), x;
  g << -1, -1;
  Eigen::MatrixXd G(1, 2);
  G << 1, 0;
  Eigen::VectorXd h(1);
  h << 0.5;
  ASSERT_EQ(solver.solve(H, g, G, h, x), QpStatus::kOptimal);
  EXPECT_NEAR(x[0], 0.5, 1e-12);
  EXPECT_NEAR(x[1], 1.0, 1e-12);
  Eigen::MatrixXd G2(2, 2);
  G2 << 1, 0, -1, 0;
  Eigen::VectorXd h2(2);
  h2 << -1, -1;  // x0 <= -1 and x0 >= 1
  EXPECT_EQ(solver.solve(H, g, G2, h2, x), QpStatus::kInfeasible);
  EXPECT_EQ(x.norm(), 0.0);
  h2[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(H, g, G2, h2, x), QpStatus::kNotFinite);
}

TEST(Controller, TracksAndFailsSafe) {
  Controller ctl(kTwoArmUrdf, tinyParams(), tinyCapsules(), {{"left_forearm", "right_forearm"}});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(ctl.dof());
  q[3] = 0.1;
  q[4] = 0.3;
  q[6] = -0.3;
  EXPECT_EQ(ctl.step(q, 0.01).status, "idle");
  ArmReference ref;
  Eigen::VectorXd q_goal = q;
  q_goal[5] += 0.2;  // a reachable pose: the left elbow turned by 0.2 rad
  ref.T_world_ee = ctl.linkPose(q_goal, "l_ee");
  ref.engaged = true;
  ctl.setReference("left", ref);
  const Eigen::Vector3d target = ref.T_world_ee.translation();
  for (int k = 0; k < 300; ++k) {
    StepResult r = ctl.step(q, 0.01);
    ASSERT_EQ(r.status, "ok") << r.message;
    q += r.qdot * 0.01;
  }
  EXPECT_LT((ctl.linkPose(q, "l_ee").translation() - target).norm(), 1e-3);
  Eigen::VectorXd bad = q;
  bad[4] = std::nan("");
  StepResult r = ctl.step(bad, 0.01);
  EXPECT_EQ(r.status, "bad_input");
  EXPECT_EQ(r.qdot.norm(), 0.0);
  // The left forearm deeper than max_recovery_depth_m inside a box: no separation is demanded,
  // every motion that does not approach is allowed (it used to freeze: qp_infeasible).
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  const Eigen::Isometry3d T2 = ctl.linkPose(q, "l2");
  boxMesh(T2 * Eigen::Vector3d(0.15, 0, 0), Eigen::Vector3d(0.6, 0.6, 0.6), V, F);
  ctl.setObstacle("box", V, F);
  r = ctl.step(q, 0.01);
  EXPECT_EQ(r.status, "ok") << r.message;
  EXPECT_NE(r.message.find("deeper than max_recovery_depth_m"), std::string::npos) << r.message;
  const QpProblem& deep_qp = ctl.lastQp(1);
  const Eigen::VectorXd gx = deep_qp.G * deep_qp.x;
  for (int i = 0; i < gx.size(); ++i) EXPECT_LE(gx[i], deep_qp.h[i] + 1e-9);
  ctl.setAvoidance(false);
  EXPECT_EQ(ctl.step(q, 0.01).status, "ok");
  ArmReference nan_ref = ref;
  nan_ref.twist[0] = std::nan("");
  EXPECT_THROW(ctl.setReference("left", nan_ref), std::invalid_argument);
  EXPECT_THROW(ctl.setReference("middle", ref), std::invalid_argument);
}

// Obstacles arriving with the forearm already inside d_s (issue 3 follow-up): the demanded
// separation is capped (feasible at 500 Hz), and opposite pairs are relaxed, never approached.
TEST(Controller, PairsInsideSafetyDistance) {
  // The cap and the relaxation on their own: rows over dt, no acceleration bounds (from rest they
  // would keep the first step from separating at the cap; tested in AccelerationBounds).
  ControllerParams params = tinyParams();
  params.command_horizon_s = 0.0;
  params.max_joint_acceleration = 0.0;
  Controller ctl(kTwoArmUrdf, params, tinyCapsules(), {{"left_forearm", "right_forearm"}});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(ctl.dof());
  q[3] = 0.1;
  q[4] = 0.3;
  q[6] = -0.3;
  ArmReference ref;
  ref.T_world_ee = ctl.linkPose(q, "l_ee");
  ref.engaged = true;
  ctl.setReference("left", ref);
  const auto caps = ctl.capsulesAt(q);
  const Eigen::Vector3d mid = 0.5 * (caps[0].a + caps[0].b);
  const double r = caps[0].radius;
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  // A box under the forearm, its top 15 mm above the capsule's lowest point.
  boxMesh(mid - Eigen::Vector3d(0, 0, r - 0.015 + 0.05), Eigen::Vector3d(0.05, 0.05, 0.1), V, F);
  ctl.setObstacle("under", V, F);
  StepResult res = ctl.step(q, 0.002);
  ASSERT_EQ(res.status, "ok") << res.message;
  EXPECT_EQ(res.qp_status, "optimal");
  const double d0 = res.min_obstacle_distance_m;
  EXPECT_LT(d0, -0.01);  // inside the box (deeper than 15 mm: the forearm is tilted)
  for (int k = 0; k < 100; ++k) {
    res = ctl.step(q, 0.002);
    ASSERT_EQ(res.status, "ok") << res.message;
    q += res.qdot * 0.002;
  }
  // Out at about the cap (0.1 m/s for 0.2 s), not at the joint limits.
  EXPECT_GT(res.min_obstacle_distance_m, d0 + 0.5 * 0.1 * 0.2);
  EXPECT_LT(res.min_obstacle_distance_m, d0 + 1.5 * 0.1 * 0.2 + 1e-3);
  // Sandwiched: a second box above, 10 mm clear: the capped rows conflict -> relaxed.
  const auto caps2 = ctl.capsulesAt(q);
  const Eigen::Vector3d mid2 = 0.5 * (caps2[0].a + caps2[0].b);
  ctl.clearObstacles();
  boxMesh(mid2 - Eigen::Vector3d(0, 0, r + 0.01 + 0.01), Eigen::Vector3d(0.02, 0.02, 0.02), V, F);
  ctl.setObstacle("under", V, F);
  boxMesh(mid2 + Eigen::Vector3d(0, 0, r + 0.01 + 0.01), Eigen::Vector3d(0.02, 0.02, 0.02), V, F);
  ctl.setObstacle("over", V, F);
  res = ctl.step(q, 0.002);
  ASSERT_EQ(res.status, "ok") << res.message;
  EXPECT_EQ(res.qp_status, "relaxed");
  EXPECT_EQ(res.relaxed_rows, 2);
  const QpProblem& qp = ctl.lastQp(1);
  const Eigen::VectorXd gx = qp.G * qp.x;
  for (int i = 0; i < gx.size(); ++i) {
    EXPECT_LE(gx[i], std::max(qp.h[i], 0.0) + 1e-6) << "row " << i;  // hard, or no approach
  }
}

// Acceleration bounds: the speed grows by at most a dt per step; a stop is never limited.
TEST(Controller, AccelerationBounds) {
  ControllerParams params = tinyParams();
  params.max_joint_acceleration = 5.0;
  Controller ctl(kTwoArmUrdf, params, tinyCapsules(), {});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(ctl.dof());
  q[4] = 0.3;
  ArmReference ref;
  ref.T_world_ee = ctl.linkPose(q, "l_ee");
  ref.T_world_ee.translation() += Eigen::Vector3d(0.0, 0.1, 0.05);
  ref.engaged = true;
  ctl.setReference("left", ref);
  const double dt = 0.002, a_dt = 5.0 * dt;
  Eigen::VectorXd prev = Eigen::VectorXd::Zero(ctl.dof());
  double fastest = 0;
  for (int k = 0; k < 200; ++k) {
    const StepResult r = ctl.step(q, dt);
    ASSERT_EQ(r.status, "ok") << r.message;
    for (int j = 0; j < ctl.dof(); ++j) {
      EXPECT_LE(std::abs(r.qdot[j]), std::abs(prev[j]) + a_dt + 1e-9) << "dof " << j;
    }
    fastest = std::max(fastest, r.qdot.cwiseAbs().maxCoeff());
    prev = r.qdot;
    q += r.qdot * dt;
  }
  EXPECT_GT(fastest, 10 * a_dt);  // it did speed up, over many steps
  ArmReference release = ref;     // released while moving: it stops at once (hold)
  release.engaged = false;
  ctl.setReference("left", release);
  ArmReference right;
  right.T_world_ee = ctl.linkPose(q, "r_ee");
  right.engaged = true;
  ctl.setReference("right", right);
  const StepResult r = ctl.step(q, dt);
  ASSERT_EQ(r.status, "ok") << r.message;
  EXPECT_LT(r.qdot.norm(), 1e-6);
}

// Hold semantics (issue 12 item 1): disengaged references never become the released arm's
// target; the node's hold (identity pose, engaged = false) used to drive it toward the origin.
TEST(Controller, ReleasedArmIgnoresDisengagedPoses) {
  Controller ctl(kTwoArmUrdf, tinyParams(), tinyCapsules(), {});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(ctl.dof());
  q[4] = 0.3;
  ArmReference left;
  left.T_world_ee = ctl.linkPose(q, "l_ee");
  left.engaged = true;
  ArmReference right;
  right.T_world_ee = ctl.linkPose(q, "r_ee");
  right.engaged = true;
  ctl.setReference("left", left);
  ctl.setReference("right", right);
  ASSERT_EQ(ctl.step(q, 0.002).status, "ok");
  ArmReference garbage;  // identity, disengaged
  ctl.setReference("left", garbage);
  const Eigen::Vector3d released = ctl.linkPose(q, "l_ee").translation();
  for (int k = 0; k < 500; ++k) {
    ctl.setReference("left", garbage);
    const StepResult r = ctl.step(q, 0.002);
    ASSERT_EQ(r.status, "ok") << r.message;
    q += r.qdot * 0.002;
  }
  EXPECT_LT((ctl.linkPose(q, "l_ee").translation() - released).norm(), 1e-3);
  EXPECT_FALSE(ctl.armEngaged("left"));
  EXPECT_TRUE(ctl.armEngaged("right"));
}

TEST(Controller, PairPatterns) {
  const auto caps = tinyCapsules();
  const auto pairs = expandPairPatterns(caps, {{"left_*", "right_*"}, {"*", "*"}}, {});
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_TRUE(expandPairPatterns(caps, {{"left_*", "right_*"}}, {{"right_*", "left_*"}}).empty());
  EXPECT_THROW(expandPairPatterns(caps, {{"nothing", "*"}}, {}), std::invalid_argument);
}

// A per-obstacle capsule filter (the bystander layer: an unnamed object the gripper may touch):
// the obstacle has no pair with an excluded capsule, so it neither holds that capsule back nor
// counts in its distances, and it still holds back every other capsule.
TEST(Controller, ObstacleExcludedCapsules) {
  ControllerParams params = tinyParams();
  Controller ctl(kTwoArmUrdf, params, tinyCapsules(), {{"left_forearm", "right_forearm"}});
  Eigen::VectorXd q = Eigen::VectorXd::Zero(ctl.dof());
  q[3] = 0.1;
  q[4] = 0.3;
  q[6] = -0.3;
  Eigen::VectorXd q_goal = q;
  q_goal[5] += 0.3;  // the left elbow turned by 0.3 rad: the forearm sweeps down
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector3i> F;
  // A 4 cm box where the left forearm's middle will be at q_goal (inside it then), 10 cm
  // below the forearm at q: the goal is only reachable through the box.
  const auto goal_caps = ctl.capsulesAt(q_goal);
  const Eigen::Vector3d goal_mid = 0.5 * (goal_caps[0].a + goal_caps[0].b);
  boxMesh(goal_mid, Eigen::Vector3d(0.04, 0.04, 0.04), V, F);
  ArmReference ref;
  ref.T_world_ee = ctl.linkPose(q_goal, "l_ee");
  ref.engaged = true;
  const Eigen::Vector3d target = ref.T_world_ee.translation();
  auto run = [&](Controller& c, Eigen::VectorXd x) {
    c.setReference("left", ref);
    for (int k = 0; k < 500; ++k) {
      StepResult r = c.step(x, 0.01);
      EXPECT_EQ(r.status, "ok") << r.message;
      x += r.qdot * 0.01;
    }
    return x;
  };
  // Applied to every capsule (the default): the forearm is held at d_s, short of the goal.
  ctl.setObstacle("crate", V, F, 0.01);
  EXPECT_TRUE(ctl.obstacleExcludedCapsules("crate").empty());
  Eigen::VectorXd held = run(ctl, q);
  EXPECT_GT((ctl.linkPose(held, "l_ee").translation() - target).norm(), 0.01);
  StepResult r = ctl.step(held, 0.01);
  EXPECT_GT(r.min_obstacle_distance_m, 0.01 - 2e-3);
  // The left forearm excluded: it goes through the box to the goal; no pair names it.
  Controller free_ctl(kTwoArmUrdf, params, tinyCapsules(), {{"left_forearm", "right_forearm"}});
  free_ctl.setObstacle("crate", V, F, 0.01);
  free_ctl.setObstacleExcludedCapsules("crate", {"left_*"});
  EXPECT_EQ(free_ctl.obstacleExcludedCapsules("crate"), std::vector<std::string>{"left_forearm"});
  Eigen::VectorXd through = run(free_ctl, q);
  EXPECT_LT((free_ctl.linkPose(through, "l_ee").translation() - target).norm(), 1e-3);
  r = free_ctl.step(through, 0.01);
  for (const PairInfo& p : r.pairs) {
    if (p.obstacle) EXPECT_NE(p.a.str(), "left_forearm") << p.b.str();
  }
  // The right forearm (not excluded) is 0.4 m away in y: the only obstacle distance left.
  EXPECT_GT(r.min_obstacle_distance_m, 0.2);
  // The filter is per obstacle: a second box at the same place holds the forearm back again.
  free_ctl.setObstacle("named", V, F);
  r = free_ctl.step(through, 0.01);
  EXPECT_LT(r.min_obstacle_distance_m, 0.0);
  // set_obstacle of the id clears its filter; bad ids and patterns throw.
  free_ctl.setObstacle("crate", V, F, 0.01);
  EXPECT_TRUE(free_ctl.obstacleExcludedCapsules("crate").empty());
  EXPECT_THROW(free_ctl.setObstacleExcludedCapsules("nope", {"left_*"}), std::invalid_argument);
  EXPECT_THROW(free_ctl.setObstacleExcludedCapsules("crate", {"gripper_*"}),
               std::invalid_argument);
  free_ctl.setObstacleExcludedCapsules("crate", {"left_*"});
  free_ctl.setObstacleExcludedCapsules("crate", {});
  EXPECT_TRUE(free_ctl.obstacleExcludedCapsules("crate").empty());
  EXPECT_TRUE(free_ctl.removeObstacle("crate"));
  EXPECT_THROW(free_ctl.obstacleExcludedCapsules("crate"), std::invalid_argument);
}
