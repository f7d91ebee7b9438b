#include <gtest/gtest.h>

#include "execution/compensator.h"
#include "fixtures.h"

namespace cogil {
namespace {

using test::kBox;
using test::push_plan;
using test::robot;

// The seed's worked example of eq 29 (its eq 30 example has a sign slip, DESIGN.md).
TEST(Compensator, ErrorIsDesiredMinusActual) {
  EXPECT_EQ(compensation_error(Vec3(10, 20, 30), Vec3(20, 40, 60)), Vec3(-10, -20, -30));
}

// A known injected error: a 3-degree elbow encoder offset of the right arm moves the hand by
// a few cm; the measured error, added to the reaching goal (eq 30), removes most of it.
TEST(Compensator, ReducesAKnownInjectedError) {
  const test::PushPlan p = push_plan(kBox, Arm::right);
  const std::vector<BehaviorMotion> reach{p.motion.front()};
  ExecutionOptions options;
  options.encoder_offset_right_deg << 0, 0, 3.0, 0, 0, 0;
  const ExecutionResult calibrated = execute(robot(), p.scene, kBox, Arm::right, reach, {});
  const ExecutionResult off = execute(robot(), p.scene, kBox, Arm::right, reach, {}, options);
  EXPECT_LT(calibrated.reach_error, 0.5);
  EXPECT_GT(off.reach_error, 1.5);
  EXPECT_FALSE(off.early_target_contact);

  Task task;
  task.target = kBox;
  task.direction = Direction::right;
  task.compensation = compensation_error(off);
  KinematicsWorkspace ws;
  forward_kinematics(robot(), Arm::right, robot().arm(Arm::right).home, ws);
  const BehaviorMotion shifted =
      generate_motion({test::table4("reaching"), test::table4("pushing right")}, task,
                      ws.tool_position)
          .front();
  const ExecutionResult fixed = execute(robot(), p.scene, kBox, Arm::right, {shifted}, {}, options);
  const double left = (off.reach_commanded - fixed.reach_actual).norm();
  EXPECT_LT(left, 0.2 * off.reach_error) << "before " << off.reach_error << " after " << left;
}

}  // namespace
}  // namespace cogil
