// Two goals at once on the body: each arm pushes its own object; the rehearsal of the two arms
// against each other agrees with what physics does when they cross.
#include <gtest/gtest.h>

#include "execution/executor.h"
#include "executive/executive.h"
#include "fixtures.h"

namespace cogil {
namespace {

Scene two_objects(const Vec3& box, const Vec3& ball) {
  Scene scene;
  scene.objects.push_back({"box", box, Vec3(18, 18, 12), "yellow"});
  scene.objects.push_back({"ball", ball, Vec3(10, 10, 10), "red"});
  return scene;
}

Plan planned_two_goals(const Scene& scene, const std::string& command) {
  return plan_task(table4_library(), {}, {}, test::robot(), scene, "scene.json",
                   parse_command(command));
}

TEST(TwoGoalsOnTheBody, BothTargetsMoveTheirWayWithoutTheArmsTouching) {
  const Scene scene = two_objects(Vec3(45, -30, -46), Vec3(45, 30, -46));
  const Plan p =
      planned_two_goals(scene, "push the box to the right and push the ball to the left");
  ASSERT_EQ(p.decision, Decision::both) << p.message;
  const ExecutionResult r = execute_plan(test::robot(), scene, scene.objects[0], p);
  EXPECT_EQ(r.arm, Strategy::both);
  ASSERT_EQ(r.goals.size(), 2u);
  EXPECT_FALSE(r.arm_contact) << "at t = " << r.arm_contact_time;
  for (std::size_t g = 0; g < 2; ++g) {
    const ExecutionResult& goal = r.goals[g];
    EXPECT_EQ(goal.target, p.goals[g].target.name);
    EXPECT_EQ(goal.arm, strategy_of(p.goals[g].arm));
    EXPECT_FALSE(goal.obstacle_contact) << goal.target << ": " << goal.contact_link;
    EXPECT_TRUE(goal.success) << goal.target << " moved " << goal.displacement_along << " cm";
  }
  // The box went right (-y), the ball left (+y), both at once: each arm's pushes overlap in time.
  EXPECT_LT(r.goals[0].target_displacement.y(), -5);
  EXPECT_GT(r.goals[1].target_displacement.y(), 5);
  EXPECT_LT(r.goals[0].ends.front().start, r.goals[1].ends.back().end);
  EXPECT_LT(r.goals[1].ends.front().start, r.goals[0].ends.back().end);
  EXPECT_TRUE(r.success);
}

TEST(TwoGoalsOnTheBody, ArmsTheRehearsalSawMeetingMeetInPhysics) {
  const Scene scene = two_objects(Vec3(45, -12, -46), Vec3(45, 12, -46));
  const Plan p = planned_two_goals(scene, "reach the ball and reach the box");
  ASSERT_GE(p.attempts.size(), 3u);
  ASSERT_EQ(p.attempts[2].rehearsal.verdict, Verdict::collision_arm);
  // The crossed assignment the rehearsal refused, forced onto the body.
  std::vector<GoalRun> crossed;
  for (int g = 0; g < 2; ++g) {
    const Attempt& a = p.attempts[g];
    crossed.push_back({g == 0 ? scene.objects[1] : scene.objects[0],
                       a.arm == Strategy::right ? Arm::right : Arm::left, a.motion,
                       a.rehearsal.joint_path});
  }
  const ExecutionResult forced = execute_together(test::robot(), scene, crossed);
  EXPECT_TRUE(forced.arm_contact);
  EXPECT_FALSE(forced.success);
  // The assignment it chose is clear of each other.
  ASSERT_EQ(p.decision, Decision::both) << p.message;
  const ExecutionResult chosen = execute_plan(test::robot(), scene, scene.objects[1], p);
  EXPECT_FALSE(chosen.arm_contact) << "at t = " << chosen.arm_contact_time;
  EXPECT_TRUE(chosen.success);
}

TEST(TwoGoalsOnTheBody, GoalsOnOneArmOrOneObjectAreBadInput) {
  const Scene scene = two_objects(Vec3(45, -30, -46), Vec3(45, 30, -46));
  const Plan p =
      planned_two_goals(scene, "push the box to the right and push the ball to the left");
  ASSERT_EQ(p.goals.size(), 2u);
  std::vector<GoalRun> same_arm;
  for (const GoalPlan& g : p.goals) same_arm.push_back({g.target, Arm::right, g.motion, {}});
  EXPECT_THROW(execute_together(test::robot(), scene, same_arm), InputError);
  std::vector<GoalRun> same_object;
  for (const GoalPlan& g : p.goals) same_object.push_back({scene.objects[0], g.arm, g.motion, {}});
  EXPECT_THROW(execute_together(test::robot(), scene, same_object), InputError);
}

}  // namespace
}  // namespace cogil
