// Experiment 2's grasp on the body: the hand comes down onto the toy, the gripper closes on it,
// and the toy goes where the hand goes; a gripper closing on air holds nothing.
#include <gtest/gtest.h>

#include "execution/executor.h"
#include "fixtures.h"
#include "primitives/gripper.h"

namespace cogil {
namespace {

using test::robot;
using test::straight;

const Box kToy{"yo-yo", Vec3(45, -30, -46), Vec3(6, 6, 6), "red"};

// Reach down to `grasp_z`, close the gripper, lift 15 cm holding what is in the hand.
std::vector<BehaviorMotion> grasp_and_lift(double grasp_z) {
  const Vec3 above(45, -30, -20), at(45, -30, grasp_z), lifted = at + Vec3(0, 0, 15);
  BehaviorMotion reach = straight("reaching", above, at, 20, 2.0);
  reach.touches_target = true;
  BehaviorMotion grasp;
  grasp.behavior = "grasping";
  grasp.trajectory = gripper_motion(at, true, 1.0, 0.1);
  grasp.touches_target = true;
  BehaviorMotion lift = straight("lifting", at, lifted, 20, 2.0);
  for (double& g : lift.trajectory.gripper) g = 1;
  lift.holds_target = lift.touches_target = true;
  return {reach, grasp, lift};
}

ExecutionResult run(const std::vector<BehaviorMotion>& motion) {
  Scene scene;
  scene.objects = {kToy};
  return execute(robot(), scene, kToy, Arm::right, motion, {});
}

TEST(ExecuteGrasp, TheClosedGripperCarriesTheToyWithTheHand) {
  const ExecutionResult r = run(grasp_and_lift(kToy.position.z() + kToy.size.z()));
  EXPECT_TRUE(r.grasped);
  EXPECT_TRUE(r.success);
  EXPECT_FALSE(r.early_target_contact);           // the hand's touch is the grasp
  EXPECT_GT(r.grasp_time, r.ends[0].end - 1e-9);  // after the reach, while the gripper closes
  EXPECT_NEAR(r.target_displacement.z(), 15.0, 1.5) << r.target_displacement.transpose();
  const Vec3 hand_moved = r.ends[2].actual - r.ends[1].actual;
  EXPECT_LT((r.target_displacement - hand_moved).norm(), 1.5);
}

TEST(ExecuteGrasp, AGripperClosingOnAirHoldsNothing) {
  const ExecutionResult r = run(grasp_and_lift(kToy.position.z() + kToy.size.z() + 5));
  EXPECT_FALSE(r.grasped);
  EXPECT_FALSE(r.success);  // the lift holds the toy: it needed a grasp
  EXPECT_LT(r.target_displacement.norm(), 0.5);
}

}  // namespace
}  // namespace cogil
