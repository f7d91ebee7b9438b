// A redundant arm (data/robot/dual_panda.json: two 7-joint Franka Emika Pandas): the description
// loads with Franka's geometry, IK then FK returns random reachable hand-down targets, and the
// null-space preference brings the answer nearer home without leaving the target.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/files.h"
#include "robot/kinematics.h"
#include "robot_test_util.h"

namespace cogil {
namespace {

const RobotModel& panda() {
  static const RobotModel model = read_robot_model(data_path("robot/dual_panda.json"));
  return model;
}

double to_home(const ArmModel& a, const JointVector& q) {
  return (q - a.home).head<6>().norm();  // the hand's roll (joint 7) is the task's to keep
}

TEST(RedundantArm, PandaPairLoadsWithFrankasGeometry) {
  const RobotModel& m = panda();
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    const ArmModel& a = m.arm(arm);
    ASSERT_EQ(a.dof, 7);
    EXPECT_TRUE(a.redundant());
    ASSERT_EQ(a.links.size(), 5u);
    EXPECT_EQ(a.links.back().name, "end-effector");
    EXPECT_EQ(a.hand_radius, 4.5);
    const double side = arm == Arm::right ? -1 : 1;
    EXPECT_NEAR((a.shoulder - Vec3(0, 25 * side, 0)).norm(), 0, 1e-9);
    EXPECT_EQ(a.joints[3].upper, -0.0698);  // Franka's joint 4 range
    EXPECT_EQ(a.joints[6].effort, 12);
    // q = 0 stands the arm straight up: P3 31.6 cm over the shoulder, P5 38.4 cm over P4's
    // height, the flange 10.7 + the 10 cm finger under P7, offset 8.8 cm forward.
    forward_kinematics(m, arm, JointVector::Zero(), ws);
    EXPECT_NEAR((ws.joint_positions[2] - a.shoulder).z(), 31.6, 1e-9);
    EXPECT_NEAR(ws.joint_positions[4].z() - ws.joint_positions[3].z(), 38.4, 1e-9);
    EXPECT_NEAR(ws.joint_positions[6].x() - ws.joint_positions[5].x(), 8.8, 1e-9);
    EXPECT_NEAR(ws.joint_positions[6].z() - ws.tool_position.z(), 20.7, 1e-9);
    // Home: 30 cm in front of the shoulder and 16 cm below, hand down, within Franka's limits.
    forward_kinematics(m, arm, a.home, ws);
    EXPECT_LT((ws.tool_position - (a.shoulder + Vec3(30, 0, -16))).norm(), 0.01);
    EXPECT_LT(std::acos(std::min(1.0, ws.tool_axis().dot(kToolDown))), 1e-3);
    EXPECT_TRUE(within_limits(m, arm, a.home));
  }
}

TEST(RedundantArm, IkThenFkReturnsTheTarget) {
  std::mt19937 rng(7);
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    double worst = 0;
    int solved = 0;
    for (int n = 0; n < 500; ++n) {
      const JointVector q =
          test::random_reachable(panda(), arm, rng, 75, [](const JointVector&) { return true; });
      forward_kinematics(panda(), arm, q, ws);
      const ToolTarget target{ws.tool_position, ws.tool_axis()};
      const JointVector seed = test::random_configuration(panda(), arm, rng);
      const IkResult r = inverse_kinematics(panda(), arm, target, seed, ws);
      EXPECT_TRUE(r.success) << to_string(arm) << " #" << n << " error " << r.position_error;
      solved += r.success;
      forward_kinematics(panda(), arm, r.q, ws);
      const double error = (ws.tool_position - target.position).norm();
      worst = std::max(worst, error);
      EXPECT_LT(error, 0.1);  // 1 mm
      EXPECT_LT(std::acos(std::min(1.0, ws.tool_axis().dot(target.axis))), 1e-3);
      EXPECT_TRUE(within_limits(panda(), arm, r.q));
    }
    RecordProperty(std::string(to_string(arm)) + "_solved", std::to_string(solved));
    RecordProperty(std::string(to_string(arm)) + "_worst_error_cm", std::to_string(worst));
  }
}

// The null-space steps never leave the target and never move the arm away from home. Seeded with
// a solution whose upper arm is turned 0.6 rad along the self-motion, plain damped least squares
// keeps much of the turn; the null-space steps bring the arm back to the solution a seed at home
// finds.
TEST(RedundantArm, NullSpacePrefersHome) {
  KinematicsWorkspace ws;
  IkOptions plain;
  plain.null_space_steps = 0;
  for (Arm arm : kArms) {
    const ArmModel& a = panda().arm(arm);
    double with = 0, without = 0, from_home = 0;
    int n = 0;
    for (double x : {20, 30, 40})
      for (double y : {-15, 0, 15})
        for (double z : {-28, -16}) {
          const ToolTarget target{a.shoulder + Vec3(x, y, z)};
          const IkResult base = inverse_kinematics(panda(), arm, target, a.home, ws);
          ASSERT_TRUE(base.success);
          JointVector seed = base.q;
          seed[2] += 0.6;
          const IkResult p = inverse_kinematics(panda(), arm, target, seed, ws, plain);
          const IkResult r = inverse_kinematics(panda(), arm, target, seed, ws);
          ASSERT_TRUE(p.success && r.success);
          EXPECT_LE(to_home(a, r.q), to_home(a, p.q) + 1e-9) << x << " " << y << " " << z;
          forward_kinematics(panda(), arm, r.q, ws);
          EXPECT_LT((ws.tool_position - target.position).norm(), 0.01);
          with += to_home(a, r.q);
          without += to_home(a, p.q);
          from_home += to_home(a, base.q);
          ++n;
        }
    EXPECT_LT(with - from_home, 0.1 * (without - from_home)) << to_string(arm);
    RecordProperty(std::string(to_string(arm)) + "_mean_rad_to_home",
                   std::to_string(with / n) + " (plain " + std::to_string(without / n) +
                       ", seeded at home " + std::to_string(from_home / n) + ")");
  }
}

// Along a straight hand-down line, each via point warm-started from the last: the joints move
// smoothly (no jump of the self-motion between neighbouring via points 1 cm apart).
TEST(RedundantArm, WarmStartedPathIsContinuous) {
  KinematicsWorkspace ws;
  for (Arm arm : kArms) {
    const ArmModel& a = panda().arm(arm);
    const double side = arm == Arm::right ? -1 : 1;
    JointVector q = a.home;
    double largest = 0;
    for (int k = 0; k <= 30; ++k) {
      const ToolTarget target{Vec3(40 + k, 25 * side - 10 * side, -25)};
      const IkResult r = inverse_kinematics(panda(), arm, target, q, ws);
      ASSERT_TRUE(r.success) << k;
      if (k > 0) largest = std::max(largest, (r.q - q).cwiseAbs().maxCoeff());
      q = r.q;
    }
    EXPECT_LT(largest, 0.1) << to_string(arm);  // rad per 1 cm of hand motion
  }
}

}  // namespace
}  // namespace cogil
