#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "safe_teleop_core/urdf_joints.hpp"

namespace {

const char* kTwoJointUrdf = R"(<?xml version="1.0"?>
<robot name="tiny">
  <link name="base"/><link name="a"/><link name="b"/><link name="c"/><link name="d"/>
  <joint name="j_rev" type="revolute"><parent link="base"/><child link="a"/>
    <limit lower="-1.5" upper="2.0" velocity="1.95" effort="43"/></joint>
  <joint name="j_cont" type="continuous"><parent link="a"/><child link="b"/></joint>
  <joint name="j_pri" type="prismatic"><parent link="b"/><child link="c"/>
    <limit lower="0" upper="0.35" velocity="0.07" effort="2000"/></joint>
  <joint name="j_fix" type="fixed"><parent link="c"/><child link="d"/></joint>
</robot>)";

TEST(UrdfJoints, ReadsActuatedJointsAndLimits) {
  const auto joints = safe_teleop::actuatedJointsFromUrdf(kTwoJointUrdf);
  ASSERT_EQ(joints.size(), 3u);  // fixed joint skipped
  EXPECT_EQ(joints[0].name, "j_cont");
  EXPECT_TRUE(std::isinf(joints[0].lower) && joints[0].lower < 0);
  EXPECT_TRUE(std::isinf(joints[0].upper) && joints[0].upper > 0);
  EXPECT_EQ(joints[1].name, "j_pri");
  EXPECT_EQ(joints[1].type, "prismatic");
  EXPECT_DOUBLE_EQ(joints[1].upper, 0.35);
  EXPECT_EQ(joints[2].name, "j_rev");
  EXPECT_DOUBLE_EQ(joints[2].lower, -1.5);
  EXPECT_DOUBLE_EQ(joints[2].velocity, 1.95);
  EXPECT_DOUBLE_EQ(joints[2].effort, 43.0);
}

TEST(UrdfJoints, RejectsMalformedXml) {
  EXPECT_THROW(safe_teleop::actuatedJointsFromUrdf("<robot name='x'><joint"),
               std::invalid_argument);
  EXPECT_THROW(safe_teleop::actuatedJointsFromUrdf(""), std::invalid_argument);
}

TEST(UrdfJoints, LoadsTiagoDual) {
  const char* path = std::getenv("SAFE_TELEOP_TIAGO_URDF");
  if (path == nullptr || *path == '\0') GTEST_SKIP() << "SAFE_TELEOP_TIAGO_URDF not set";
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::stringstream text;
  text << in.rdbuf();
  const auto joints = safe_teleop::actuatedJointsFromUrdf(text.str());
  int arm_joints = 0;
  for (const auto& j : joints) {
    if (j.name.rfind("arm_left_", 0) == 0 || j.name.rfind("arm_right_", 0) == 0) {
      ++arm_joints;
      EXPECT_EQ(j.type, "revolute") << j.name;
      EXPECT_LT(j.lower, j.upper) << j.name;
      EXPECT_GT(j.velocity, 0.0) << j.name;
    }
  }
  EXPECT_EQ(arm_joints, 14);
}

}  // namespace
