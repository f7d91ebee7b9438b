#include <gtest/gtest.h>

#include <random>

#include "rehearsal/arms.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

// The smallest distance between two segments by dense sampling of both.
double sampled_distance(const LinkCapsule& x, const LinkCapsule& y) {
  double best = 1e9;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 200; ++j)
      best = std::min(
          best, ((x.a + (x.b - x.a) * (i / 200.0)) - (y.a + (y.b - y.a) * (j / 200.0))).norm());
  return best;
}

TEST(Arms, CapsuleGapIsTheSegmentsDistanceLessBothRadii) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-20, 20);
  for (int n = 0; n < 50; ++n) {
    const LinkCapsule x{"x", Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), 2};
    const LinkCapsule y{"y", Vec3(u(rng), u(rng), u(rng)), Vec3(u(rng), u(rng), u(rng)), 3};
    const double gap = capsule_gap(x, y);
    EXPECT_NEAR(gap, capsule_gap(y, x), 1e-9);
    // The exact minimum is at most the sampled one, and not far below it (0.2 cm grid).
    const double sampled = sampled_distance(x, y) - 5;
    EXPECT_LE(gap, sampled + 1e-9);
    EXPECT_GE(gap, sampled - 0.3);
  }
  // Parallel segments 10 cm apart: the gap is 10 less both radii.
  const LinkCapsule p{"p", Vec3(0, 0, 0), Vec3(10, 0, 0), 1},
      q{"q", Vec3(5, 10, 0), Vec3(20, 10, 0), 2};
  EXPECT_NEAR(capsule_gap(p, q), 7, 1e-9);
}

TEST(Arms, ViaPointTimesFollowEachBehaviorWithItsHold) {
  BehaviorMotion a, b;
  for (int i = 0; i < 3; ++i) a.trajectory.push_back(0.1 * i, Vec3::Zero(), 0);
  for (int i = 0; i < 2; ++i) b.trajectory.push_back(5 + 0.1 * i, Vec3::Zero(), 0);
  const auto t = via_point_times({a, b}, 0.5);
  ASSERT_EQ(t.size(), 5u);
  EXPECT_DOUBLE_EQ(t[2], 0.2);
  EXPECT_DOUBLE_EQ(t[3], 0.7);  // a's 0.2 s and its 0.5 s hold
  EXPECT_DOUBLE_EQ(t[4], 0.8);
}

TEST(Arms, BothArmsAtHomeAreClear) {
  const TimedJointPath r{{0.0}, {test::isac().arm(Arm::right).home}};
  const TimedJointPath l{{0.0}, {test::isac().arm(Arm::left).home}};
  const ArmsRehearsal a = rehearse_arms(test::isac(), r, l);
  EXPECT_TRUE(a.ok);
  EXPECT_GT(a.clearance, RehearsalOptions{}.arm_margin);
}

// The right hand driven to where the left hand waits: the rehearsal finds the contact on the
// way, at a time inside the motion, and names the links.
TEST(Arms, ARightHandReachingTheLeftHandCollidesWithIt) {
  KinematicsWorkspace ws;
  const JointVector left_home = test::isac().arm(Arm::left).home;
  forward_kinematics(test::isac(), Arm::left, left_home, ws);
  const Vec3 left_hand = ws.tool_position;
  const JointVector right_home = test::isac().arm(Arm::right).home;
  forward_kinematics(test::isac(), Arm::right, right_home, ws);
  const Vec3 right_hand = ws.tool_position;
  TimedJointPath right;
  JointVector q = right_home;
  for (int i = 0; i <= 20; ++i) {
    const Vec3 p = right_hand + (left_hand - right_hand) * (i / 20.0);
    q = inverse_kinematics(test::isac(), Arm::right, ToolTarget{p}, q, ws).q;
    right.times.push_back(0.1 * i);
    right.q.push_back(q);
  }
  const ArmsRehearsal hit = rehearse_arms(test::isac(), right, {{0.0}, {left_home}});
  ASSERT_FALSE(hit.ok);
  EXPECT_GT(hit.time, 0.0);
  EXPECT_LE(hit.time, 2.0);
  EXPECT_FALSE(hit.right_link.empty());
  EXPECT_FALSE(hit.left_link.empty());
  EXPECT_LT(hit.clearance, RehearsalOptions{}.arm_margin);
}

}  // namespace
}  // namespace cogil
