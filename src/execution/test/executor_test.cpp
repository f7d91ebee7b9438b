#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"
#include "execution/executor.h"
#include "fixtures.h"

namespace cogil {
namespace {

using test::kBox;
using test::push_plan;
using test::robot;
using test::straight;

// Experiment 3A's location 1: the rehearsal approves the right arm; physics pushes the box right.
TEST(Execute, PushRightMovesTheBoxRight) {
  const test::PushPlan p = push_plan(kBox, Arm::right);
  ASSERT_TRUE(p.rehearsal.ok()) << to_string(p.rehearsal.verdict);
  const ExecutionResult r =
      execute(robot(), p.scene, kBox, Arm::right, p.motion, p.rehearsal.joint_path);
  EXPECT_TRUE(r.success);
  EXPECT_LE(r.target_displacement.y(), -5.0) << r.target_displacement.transpose();
  EXPECT_LT(std::abs(r.target_displacement.x()), 2.0);
  EXPECT_GE(r.displacement_along, 5.0);
  // A slow push (Task::push_speed) moves the box as far as the rehearsal predicts, not further.
  EXPECT_NEAR(r.target_displacement.y(), p.rehearsal.target_displacement.y(), 1.0);
  ASSERT_EQ(r.ends.size(), 2u);
  EXPECT_EQ(r.ends[1].behavior, "pushing right");
  EXPECT_LT((r.ends[1].commanded - r.ends[1].actual).norm(), 2.0);
  EXPECT_FALSE(r.obstacle_contact);
  EXPECT_FALSE(r.early_target_contact);
  EXPECT_LT(r.reach_error, 1.0);  // a calibrated body tracks the rehearsed joint path
  EXPECT_EQ(r.arm, Strategy::right);
  EXPECT_GT(r.sim_time, r.samples.back().t - 1e-9);
}

// Location 3 with the left arm, via points solved by IK instead of a joint path.
TEST(Execute, LeftArmPushesRightWithIk) {
  const Box box{"box", Vec3(40, 25, -46), Vec3(18, 18, 12), "yellow"};
  const test::PushPlan p = push_plan(box, Arm::left);
  ASSERT_TRUE(p.rehearsal.ok()) << to_string(p.rehearsal.verdict);
  const ExecutionResult r = execute(robot(), p.scene, box, Arm::left, p.motion, {});
  EXPECT_TRUE(r.success) << r.target_displacement.transpose();
  EXPECT_LE(r.target_displacement.y(), -5.0);
}

// Two via points either side of a thin wall (the rehearsal's swept-motion case): the arm runs into
// it.
TEST(Execute, MotionThroughAnObstacleIsAnObstacleContact) {
  const Box far{"box", Vec3(100, 60, -46), Vec3(18, 18, 12), "yellow"};
  Scene scene;
  scene.objects = {far};
  const std::vector<BehaviorMotion> motion{
      straight("reaching", Vec3(45, -40, -28), Vec3(45, -10, -28), 20, 2.0)};
  const ExecutionResult clear = execute(robot(), scene, far, Arm::right, motion, {});
  EXPECT_FALSE(clear.obstacle_contact);
  scene.obstacles.push_back({"wall", Vec3(50, -25, -46), Vec3(12, 1, 40), "blue"});
  const ExecutionResult r = execute(robot(), scene, far, Arm::right, motion, {});
  EXPECT_TRUE(r.obstacle_contact);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.contact_with, "wall");
  EXPECT_NE(r.contact_link.find("right"), std::string::npos) << r.contact_link;
  EXPECT_GT(r.contact_time, 0.0);
}

TEST(Execute, TouchingTheTargetBeforeThePushIsEarlyContact) {
  const Box box{"box", Vec3(45, -25, -46), Vec3(18, 18, 12), "yellow"};
  Scene scene;
  scene.objects = {box};
  const std::vector<BehaviorMotion> down{
      straight("reaching", Vec3(45, -25, -10), Vec3(45, -25, -38), 15, 1.5)};
  const ExecutionResult r = execute(robot(), scene, box, Arm::right, down, {});
  EXPECT_TRUE(r.early_target_contact);
  EXPECT_FALSE(r.success);
  // Where and when: the descending hand, in the reach, before it ends.
  EXPECT_NE(r.early_contact_link.find("right"), std::string::npos) << r.early_contact_link;
  EXPECT_EQ(r.early_contact_behavior, "reaching");
  EXPECT_GT(r.early_contact_time, 0.0);
  EXPECT_LT(r.early_contact_time, 1.5);
  const Json j = to_json(r, false);
  EXPECT_EQ(j.at("early_contact").at("link"), r.early_contact_link);
  const ExecutionResult clear =
      execute(robot(), scene, box, Arm::right,
              {straight("reaching", Vec3(45, -25, -10), Vec3(45, -25, -20), 15, 1.5)}, {});
  EXPECT_FALSE(clear.early_target_contact);
  EXPECT_FALSE(to_json(clear, false).contains("early_contact"));
  EXPECT_EQ(clear.early_contact_time, -1.0);
}

// A "both" plan: the right arm reaches, then the left; each holds still while the other moves.
TEST(Execute, BothArmsTakeTurns) {
  const Box far{"box", Vec3(100, 0, -46), Vec3(18, 18, 12), "yellow"};
  Scene scene;
  scene.objects = {far};
  const std::vector<BehaviorMotion> motion{
      straight("reaching", Vec3(30, -25, -16), Vec3(45, -30, -25), 20, 1.5),
      straight("reaching", Vec3(30, 25, -16), Vec3(45, 30, -25), 20, 1.5)};
  const ExecutionOptions options;
  const ExecutionResult r =
      execute(robot(), scene, far, motion, {Arm::right, Arm::left}, {}, options);
  EXPECT_EQ(r.arm, Strategy::both);
  EXPECT_TRUE(r.success);
  EXPECT_EQ(r.reach_commanded, Vec3(45, 30, -25));  // the last reaching, by the left arm
  EXPECT_LT(r.reach_error, 0.5);
  const ExecutionSample* last_right = nullptr;
  const ExecutionSample* first_left = nullptr;
  for (const ExecutionSample& s : r.samples) {
    if (s.arm == Arm::right) last_right = &s;
    if (s.arm == Arm::left && !first_left) first_left = &s;
  }
  ASSERT_TRUE(last_right && first_left);
  EXPECT_LT((last_right->hand - Vec3(45, -30, -25)).norm(), 0.5);
  EXPECT_GE(first_left->t, 1.5 + options.settle_time - 1e-9);  // after the right arm's hold
  EXPECT_LT((first_left->hand - Vec3(30, 25, -16)).norm(), 0.5);
}

TEST(Execute, RejectsBadInput) {
  const test::PushPlan p = push_plan(kBox, Arm::right);
  Scene overlapping = p.scene;
  overlapping.obstacles.push_back({"obstacle", Vec3(40, -40, -46), Vec3(5, 5, 20), "blue"});
  EXPECT_THROW(execute(robot(), overlapping, kBox, Arm::right, p.motion, {}), InputError);

  std::vector<BehaviorMotion> nan_point = p.motion;
  nan_point[1].trajectory.points[3].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(execute(robot(), p.scene, kBox, Arm::right, nan_point, {}), InputError);

  std::vector<JointVector> nan_path = p.rehearsal.joint_path;
  nan_path[2][1] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(execute(robot(), p.scene, kBox, Arm::right, p.motion, nan_path), InputError);

  std::vector<JointVector> long_path = p.rehearsal.joint_path;
  long_path.push_back(long_path.back());
  EXPECT_THROW(execute(robot(), p.scene, kBox, Arm::right, p.motion, long_path), InputError);

  EXPECT_THROW(execute(robot(), p.scene, kBox, Arm::right, {}, {}), InputError);
}

TEST(Execute, JsonHasTheContractKeys) {
  const test::PushPlan p = push_plan(kBox, Arm::right);
  ExecutionOptions options;
  options.record_dt = 0.1;
  const Json j = to_json(
      execute(robot(), p.scene, kBox, Arm::right, p.motion, p.rehearsal.joint_path, options));
  for (const char* key : {"arm", "success", "target_displacement", "obstacle_contact",
                          "early_target_contact", "reach_error", "trajectory"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["target_displacement"].size(), 3u);
  ASSERT_FALSE(j["trajectory"].empty());
  EXPECT_EQ(j["trajectory"][0]["q"].size(), 6u);
}

}  // namespace
}  // namespace cogil
