#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "core/error.h"
#include "execution/world.h"
#include "fixtures.h"
#include "robot/kinematics.h"

namespace cogil {
namespace {

using test::kBox;
using test::robot;

Scene box_scene() {
  Scene s;
  s.objects = {kBox};
  return s;
}

// The simulated body and the kinematics come from the same URDF: equal tool points everywhere.
TEST(World, KinematicsAgreeWithTheRobotModel) {
  World world(robot(), box_scene(), kBox);
  std::mt19937 rng(7);
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    const ArmModel& a = robot().arm(arm);
    for (int n = 0; n < 50; ++n) {
      JointVector q = JointVector::Zero();
      for (int i = 0; i < a.dof; ++i)
        q[i] = std::uniform_real_distribution<double>(a.lower[i], a.upper[i])(rng);
      world.set_arm(arm, q);
      forward_kinematics(robot(), arm, q, ws);
      EXPECT_LT((world.tool_point(arm) - ws.tool_position).norm(), 1e-6)
          << to_string(arm) << " q = " << q.transpose();
      EXPECT_LT((world.joint_angles(arm) - q).norm(), 1e-12);
    }
  }
}

TEST(World, JointLimitsTorquesAndMassesComeFromTheUrdf) {
  World world(robot(), box_scene(), kBox);
  const mjModel* m = world.model();
  for (Arm arm : kArms) {
    const ArmModel& a = robot().arm(arm);
    for (int i = 0; i < a.dof; ++i) {
      const std::string name = std::string(to_string(arm)) + "_j" + std::to_string(i + 1);
      const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      ASSERT_GE(j, 0) << name;
      EXPECT_TRUE(m->jnt_limited[j]);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j], a.lower[i]);
      EXPECT_DOUBLE_EQ(m->jnt_range[2 * j + 1], a.upper[i]);
      EXPECT_DOUBLE_EQ(world.torque_limits(arm)[i], a.joints[i].effort);
    }
    const std::string upper = std::string(to_string(arm)) + "_b2";
    EXPECT_DOUBLE_EQ(m->body_mass[mj_name2id(m, mjOBJ_BODY, upper.c_str())], 3.0);
  }
  EXPECT_DOUBLE_EQ(m->body_mass[mj_name2id(m, mjOBJ_BODY, "target")], 0.5);
  EXPECT_NEAR(world.target_position().z(), -46, 1e-9);
}

TEST(World, RejectsInterpenetratingBoxes) {
  Scene scene = box_scene();
  scene.obstacles.push_back({"obstacle", Vec3(45, -40, -46), Vec3(5, 5, 20), "blue"});
  EXPECT_THROW(validate_scene(scene, kBox), InputError);
  EXPECT_THROW(World(robot(), scene, kBox), InputError);
  try {
    validate_scene(scene, kBox);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("interpenetrates"), std::string::npos) << e.what();
  }
  // Side by side is fine.
  scene.obstacles.back().position = Vec3(40, -15, -46);
  EXPECT_NO_THROW(validate_scene(scene, kBox));
}

TEST(World, RejectsABoxSunkIntoTheTableOrOverTheHand) {
  Scene scene;
  Box sunk = kBox;
  sunk.position.z() = -50;
  scene.objects = {sunk};
  EXPECT_THROW(validate_scene(scene, sunk), InputError);
  // A tall box around the right hand's home position.
  const Box tall{"tower", Vec3(30, -25, -46), Vec3(20, 20, 45), "blue"};
  const Box far{"box", Vec3(70, 40, -46), Vec3(18, 18, 12), "yellow"};
  scene.objects = {far};
  scene.obstacles = {tall};
  EXPECT_NO_THROW(validate_scene(scene, far));  // the boxes alone are fine
  EXPECT_THROW(World(robot(), scene, far), InputError);
  Box bad = kBox;
  bad.size.x() = -1;
  scene.obstacles.clear();
  EXPECT_THROW(validate_scene(scene, bad), InputError);
}

TEST(World, MjcfLoadsFromAString) {
  const std::string xml = world_mjcf(robot(), box_scene(), kBox);
  EXPECT_NE(xml.find("autolimits=\"true\""), std::string::npos);
  EXPECT_NE(xml.find("<freejoint/>"), std::string::npos);
  EXPECT_NE(xml.find("type=\"capsule\""), std::string::npos);
}

}  // namespace
}  // namespace cogil
