// "While avoiding obstacles" on the body: where the reach hits a post, the global planner's way
// (OMPL) is rehearsed and then gone around in physics.
#include <gtest/gtest.h>

#include "execution/executor.h"
#include "executive/executive.h"
#include "fixtures.h"

namespace cogil {
namespace {

// A tall thin post beside the right hand's way to the push.
Scene post_scene() {
  Scene s;
  s.objects.push_back({"box", Vec3(55, -25, -46), Vec3(18, 18, 12), "yellow"});
  s.obstacles.push_back({"post", Vec3(40, -20, -46), Vec3(4, 4, 40), "blue"});
  return s;
}

// A post beside the way to a box far on the right, where the potential field is caught.
Scene far_post_scene() {
  Scene s;
  s.objects.push_back({"box", Vec3(62.5, -45, -46), Vec3(18, 18, 12), "yellow"});
  s.obstacles.push_back({"post", Vec3(39, -31, -46), Vec3(7.5, 3.5, 44), "blue"});
  return s;
}

// The global planner (seeded RRT-Connect) stops at its first way, the same however long it may
// search; the default 50 ms budget is what a build with sanitizers on a loaded machine can
// exceed (seen once in a fresh clone's .ci/run), so the tests give it 2 s unless they set a budget
// of their own.
Plan planned(const Scene& s, const std::string& command, PlanOptions options = {}) {
  if (options.global.time_budget == GlobalPlanOptions{}.time_budget) options.global.time_budget = 2;
  return plan_task(table4_library(), {}, {}, test::robot(), s, "post.json", parse_command(command),
                   options);
}

void expect_clean_push(const Scene& s, const Plan& plan, const std::string& what) {
  const ExecutionResult r = execute_plan(test::robot(), s, s.objects.front(), plan);
  EXPECT_FALSE(r.obstacle_contact)
      << what << ": " << r.contact_link << " touched " << r.contact_with;
  EXPECT_FALSE(r.early_target_contact) << what;
  EXPECT_TRUE(r.success) << what << ": the box moved " << r.displacement_along << " cm";
}

TEST(Avoidance, TheRightArmGoesAroundThePostBeforeItIsGivenUp) {
  PlanOptions never;  // the reach as generated, no avoidance unless the command asks
  never.avoid_when_blocked = false;
  const Plan plain = planned(post_scene(), "push the box to the right", never);
  ASSERT_FALSE(plain.attempts.empty());
  EXPECT_EQ(plain.attempts[0].rehearsal.verdict, Verdict::collision_obstacle);
  EXPECT_NE(plain.decision, Decision::right);

  for (const char* command :
       {"push the box to the right", "push the box to the right while avoiding obstacles"}) {
    // The field, keeping the hand clear of the post, goes around it.
    const Plan field = planned(post_scene(), command);
    ASSERT_EQ(field.decision, Decision::right) << command << ": " << field.message;
    EXPECT_EQ(field.motion.front().method, GenerationMethod::potential_field) << command;
    expect_clean_push(post_scene(), field, command);
    // Where the field is caught, the global planner's way.
    const Plan global = planned(far_post_scene(), command);
    ASSERT_EQ(global.decision, Decision::right) << command << ": " << global.message;
    EXPECT_EQ(global.motion.front().method, GenerationMethod::ompl) << command;
    expect_clean_push(far_post_scene(), global, command);
  }
  // The field around the bare post (its tool point only) hits it with the hand; the planner's
  // way goes around.
  PlanOptions bare;
  bare.field_keeps_hand_clear = false;
  const Plan global = planned(post_scene(), "push the box to the right", bare);
  ASSERT_EQ(global.decision, Decision::right) << global.message;
  EXPECT_EQ(global.motion.front().method, GenerationMethod::ompl);
  expect_clean_push(post_scene(), global, "the bare field's fallback");
}

TEST(Avoidance, AZeroPlanningBudgetIsBadInput) {
  PlanOptions o;
  o.global.time_budget = 0;
  const Scene s = post_scene();
  // Bad input whether or not the planner would have been needed.
  for (const char* command :
       {"push the box to the right while avoiding obstacles", "reach the box"})
    EXPECT_THROW(planned(s, command, o), InputError) << command;
}

}  // namespace
}  // namespace cogil
