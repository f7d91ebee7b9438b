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

Plan planned(const std::string& command, const PlanOptions& options = {}) {
  const Scene s = post_scene();
  return plan_task(table4_library(), {}, {}, test::robot(), s, "post.json", parse_command(command),
                   options);
}

TEST(Avoidance, TheRightArmGoesAroundThePostBeforeItIsGivenUp) {
  PlanOptions never;  // the reach as generated, no avoidance unless the command asks
  never.avoid_when_blocked = false;
  const Plan plain = planned("push the box to the right", never);
  ASSERT_FALSE(plain.attempts.empty());
  EXPECT_EQ(plain.attempts[0].rehearsal.verdict, Verdict::collision_obstacle);
  EXPECT_NE(plain.decision, Decision::right);

  for (const char* command :
       {"push the box to the right", "push the box to the right while avoiding obstacles"}) {
    const Plan avoiding = planned(command);
    ASSERT_EQ(avoiding.decision, Decision::right) << command << ": " << avoiding.message;
    EXPECT_EQ(avoiding.motion.front().method, GenerationMethod::ompl) << command;
    const Scene s = post_scene();
    const ExecutionResult r = execute_plan(test::robot(), s, s.objects.front(), avoiding);
    EXPECT_FALSE(r.obstacle_contact)
        << command << ": " << r.contact_link << " touched " << r.contact_with;
    EXPECT_FALSE(r.early_target_contact) << command;
    EXPECT_TRUE(r.success) << command << ": the box moved " << r.displacement_along << " cm";
  }
}

TEST(Avoidance, AZeroPlanningBudgetIsBadInput) {
  PlanOptions o;
  o.global.time_budget = 0;
  const Scene s = post_scene();
  EXPECT_THROW(plan_task(table4_library(), {}, {}, test::robot(), s, "post.json",
                         parse_command("push the box to the right while avoiding obstacles"), o),
               InputError);
}

}  // namespace
}  // namespace cogil
