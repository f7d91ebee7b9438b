#include <gtest/gtest.h>

#include <cstdlib>

#include "core/error.h"
#include "executive/executive.h"
#include "executive/plan_report.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

std::vector<Behavior> behaviors() {
  std::vector<Behavior> all(2);
  all[0].name = kStarting;
  all[1].name = kEnding;
  all[1].pre = Condition::terminal;
  for (const Behavior& b : table4_behaviors()) all.push_back(b);
  return all;
}

Scene two_objects(const Vec3& box, const Vec3& ball) {
  Scene scene;
  scene.objects.push_back({"box", box, Vec3(18, 18, 12), "yellow"});
  scene.objects.push_back({"ball", ball, Vec3(10, 10, 10), "red"});
  return scene;
}

Plan plan_two_goals(const Scene& scene, const std::string& text) {
  return plan_task(behaviors(), {}, {}, test::isac(), scene, "scene.json", parse_command(text));
}

// The total number of via points of a goal's motion.
std::size_t via_points(const std::vector<BehaviorMotion>& motion) {
  std::size_t n = 0;
  for (const BehaviorMotion& m : motion) n += m.trajectory.size();
  return n;
}

TEST(TwoGoals, EachGoalGetsAnArmAndTheDecisionIsBoth) {
  const Plan p = plan_two_goals(two_objects(Vec3(45, -30, -46), Vec3(45, 30, -46)),
                                "push the box to the right and push the ball to the left");
  ASSERT_EQ(p.decision, Decision::both) << p.message;
  ASSERT_EQ(p.goals.size(), 2u);
  EXPECT_EQ(p.goals[0].target.name, "box");
  EXPECT_EQ(p.goals[1].target.name, "ball");
  EXPECT_NE(p.goals[0].arm, p.goals[1].arm);
  // Each goal's motion ends at its own target and the plan's trajectory holds both arms' entries.
  for (const GoalPlan& g : p.goals) {
    ASSERT_FALSE(g.motion.empty());
    EXPECT_LT(
        (g.motion.back().trajectory.points.back().head<2>() - g.target.position.head<2>()).norm(),
        20.0);
    EXPECT_EQ(g.joint_path.size(), via_points(g.motion));
  }
  std::size_t right = 0, left = 0;
  for (Arm a : p.motion_arms) (a == Arm::right ? right : left)++;
  EXPECT_GT(right, 0u);
  EXPECT_GT(left, 0u);
  const Attempt& both = p.attempts.back();
  EXPECT_EQ(both.arm, Strategy::both);
  EXPECT_TRUE(both.rehearsal.ok());
  EXPECT_GE(both.arm_clearance, RehearsalOptions{}.arm_margin);
}

TEST(TwoGoals, TheOtherGoalsObjectIsAnObstacleToEachArm) {
  // The ball sits on the box's push path: pushing the box to the left would drive it into the
  // ball, so no arm may take that goal; the plan refuses and says why.
  const Plan p = plan_two_goals(two_objects(Vec3(45, -10, -46), Vec3(45, 10, -46)),
                                "push the box to the left and reach the ball");
  EXPECT_EQ(p.decision, Decision::refuse) << p.message;
  bool box_blocked_by_ball = false;
  for (const Attempt& a : p.attempts)
    if (a.goal == 0 && a.rehearsal.obstacle == "ball") box_blocked_by_ball = true;
  EXPECT_TRUE(box_blocked_by_ball) << p.message;
}

TEST(TwoGoals, ArmsThatWouldCrossAreRehearsedAgainstEachOther) {
  // The first goal's object on the left, the second's on the right: the right arm on the first
  // and the left on the second would cross in front of the body; the rehearsal of both arms at
  // once finds them meeting, and the goals change arms.
  const Plan p = plan_two_goals(two_objects(Vec3(45, -12, -46), Vec3(45, 12, -46)),
                                "reach the ball and reach the box");
  ASSERT_EQ(p.decision, Decision::both) << p.message;
  EXPECT_EQ(p.goals[0].target.name, "ball");
  EXPECT_EQ(p.goals[0].arm, Arm::left);
  EXPECT_EQ(p.goals[1].arm, Arm::right);
  ASSERT_GE(p.attempts.size(), 5u);
  const Attempt& crossed = p.attempts[2];
  EXPECT_EQ(crossed.arm, Strategy::both);
  EXPECT_EQ(crossed.rehearsal.verdict, Verdict::collision_arm);
  EXPECT_LT(crossed.arm_clearance, RehearsalOptions{}.arm_margin);
  EXPECT_GE(p.attempts.back().arm_clearance, RehearsalOptions{}.arm_margin);
}

// The second goal's attempt runs beside the first's (core/beside.h) when there are two threads:
// the same plan, attempts and stage messages as one after the other, whether the plan ends with
// both arms, a change of arms or a refusal.
TEST(TwoGoals, TheGoalsAttemptedAtOnceGiveThePlanOfOneAfterTheOther) {
  const std::pair<Scene, const char*> cases[] = {
      {two_objects(Vec3(45, -30, -46), Vec3(45, 30, -46)),
       "push the box to the right and push the ball to the left"},
      {two_objects(Vec3(45, -12, -46), Vec3(45, 12, -46)), "reach the ball and reach the box"},
      {two_objects(Vec3(45, -10, -46), Vec3(45, 10, -46)),
       "push the box to the left and reach the ball"},
  };
  for (const auto& [scene, text] : cases) {
    std::array<Json, 2> plans;
    std::array<std::vector<std::string>, 2> stages;
    for (int threads : {1, 2}) {
      ::setenv("COGIL_THREADS", std::to_string(threads).c_str(), 1);
      PlanOptions options;
      std::vector<std::string>& told = stages[static_cast<std::size_t>(threads - 1)];
      options.on_stage = [&told](const std::string& stage, const std::string& detail) {
        told.push_back(stage + ": " + detail);
      };
      plans[static_cast<std::size_t>(threads - 1)] = plan_json(plan_task(
          behaviors(), {}, {}, test::isac(), scene, "scene.json", parse_command(text), options));
    }
    ::unsetenv("COGIL_THREADS");
    EXPECT_EQ(plans[0], plans[1]) << text;
    EXPECT_EQ(stages[0], stages[1]) << text;
    EXPECT_GE(stages[0].size(), 4u) << text;  // each attempted arm's generation and rehearsal
  }
}

TEST(TwoGoals, BadCommandsAreInputErrors) {
  const Scene scene = two_objects(Vec3(45, -30, -46), Vec3(45, 30, -46));
  EXPECT_THROW(plan_two_goals(scene, "push the box to the right and push the toy to the left"),
               InputError);
  Scene one;
  one.objects.push_back({"box", Vec3(45, -30, -46), Vec3(18, 18, 12), "yellow"});
  // "the object" is the scene's only object: the box, named twice.
  EXPECT_THROW(plan_two_goals(one, "push the box to the right and push the object to the left"),
               InputError);
}

TEST(TwoGoals, AGoalNotLearnedAsksToBeTaught) {
  const Plan p = plan_two_goals(two_objects(Vec3(45, -30, -46), Vec3(45, 30, -46)),
                                "push the box to the right and wave the ball");
  EXPECT_EQ(p.decision, Decision::learn);
  ASSERT_FALSE(p.missing.empty());
  EXPECT_EQ(p.missing.front(), "waving");
}

}  // namespace
}  // namespace cogil
