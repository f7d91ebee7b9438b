#include <gtest/gtest.h>

#include "core/error.h"
#include "executive/executive.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

std::vector<Behavior> library_behaviors(bool with_push = true) {
  std::vector<Behavior> all(2);
  all[0].name = kStarting;
  all[1].name = kEnding;
  all[1].pre = Condition::terminal;
  for (const Behavior& b : table4_behaviors())
    if (with_push || b.name.rfind("pushing", 0) != 0) all.push_back(b);
  return all;
}

Scene box_at(double x, double y) {
  Scene scene;
  scene.objects.push_back({"box", Vec3(x, y, -46), Vec3(18, 18, 12), "yellow"});
  return scene;
}

Plan plan(const Scene& scene, const std::string& text, bool with_push = true) {
  return plan_task(library_behaviors(with_push), {}, {}, test::isac(), scene, "scene.json",
                   parse_command(text));
}

TEST(Executive, RightArmFirstWhenItCan) {
  const Plan p = plan(box_at(40, -40), "push the box to the right");
  EXPECT_EQ(p.decision, Decision::right);
  ASSERT_EQ(p.attempts.size(), 1u);
  EXPECT_EQ(p.attempts[0].arm, Strategy::right);
  EXPECT_EQ(p.sequence.sequence,
            (std::vector<std::string>{"starting", "reaching", "pushing right", "ending"}));
  ASSERT_EQ(p.motion.size(), 2u);
}

TEST(Executive, TransfersTheSequenceToTheLeftArm) {
  const Plan p = plan(box_at(40, 50), "push the box to the right");
  EXPECT_EQ(p.decision, Decision::left);
  ASSERT_EQ(p.attempts.size(), 2u);
  EXPECT_FALSE(p.attempts[0].rehearsal.ok());
  EXPECT_TRUE(p.attempts[1].rehearsal.ok());
  EXPECT_NE(p.message.find("left arm"), std::string::npos) << p.message;
  for (Arm arm : p.motion_arms) EXPECT_EQ(arm, Arm::left);
}

TEST(Executive, RefusesOutOfReachWithEachArmsReason) {
  const Plan p = plan(box_at(70, 90), "push the box to the right");
  EXPECT_EQ(p.decision, Decision::refuse);
  EXPECT_NE(p.message.find("Right arm:"), std::string::npos);
  EXPECT_NE(p.message.find("Left arm:"), std::string::npos);
  for (const Attempt& a : p.attempts) EXPECT_FALSE(a.rehearsal.ok());
}

TEST(Executive, AsksToBeTaughtWhatIsMissing) {
  const Plan p = plan(box_at(40, -40), "push the box to the right", false);
  EXPECT_EQ(p.decision, Decision::learn);
  EXPECT_EQ(p.missing, (std::vector<std::string>{"pushing right"}));
  EXPECT_TRUE(p.attempts.empty());
}

TEST(Executive, ObjectNotInSceneIsBadInput) {
  EXPECT_THROW(plan(box_at(40, -40), "push the ball to the right"), InputError);
}

// Whatever the scene, an approved arm's rehearsal is ok and the right arm is always tried first.
TEST(Executive, DecisionsFollowTheRehearsalOnAGrid) {
  for (double x : {35.0, 55.0, 75.0})
    for (double y : {-60.0, -20.0, 20.0, 60.0, 100.0}) {
      const Plan p = plan(box_at(x, y), "push the box to the left");
      ASSERT_FALSE(p.attempts.empty());
      EXPECT_EQ(p.attempts[0].arm, Strategy::right);
      if (p.decision == Decision::right) {
        EXPECT_TRUE(p.attempts[0].rehearsal.ok());
      }
      if (p.decision == Decision::left) {
        EXPECT_FALSE(p.attempts[0].rehearsal.ok());
        EXPECT_TRUE(p.attempts[1].rehearsal.ok());
      }
      if (p.decision == Decision::refuse) {
        for (const Attempt& a : p.attempts) EXPECT_FALSE(a.rehearsal.ok());
      }
    }
}

TEST(Executive, ArmChainsFollowPreConditions) {
  auto b = [](const char* name, int pre, int post) {
    Behavior x;
    x.name = name;
    x.pre = *condition_from_int(pre);
    x.post = *condition_from_int(post);
    return x;
  };
  const std::vector<Behavior> sequence = {b("starting", 0, 0),     b("reaching", 0, 1),
                                          b("grasping", 1, 3),     b("moving", 0, 1),
                                          b("pushing left", 1, 1), b("ending", 999, 0)};
  BehaviorSequence in_order;
  for (const Behavior& x : sequence) in_order.push_back(&x);
  const auto chains = arm_chains(in_order);
  ASSERT_EQ(chains.size(), 2u);
  EXPECT_EQ(chains[0].size(), 2u);
  EXPECT_EQ(chains[1].front()->name, "moving");
  EXPECT_EQ(chains[1].front(), &sequence[3]);  // the caller's behaviors, not copies
}

TEST(Executive, CompensatorShiftsTheGoals) {
  Compensation c;
  c.error = Vec3(0, 0, 3);
  const auto behaviors = library_behaviors();
  const Command command = parse_command("push the box to the right");
  const Plan plain = plan_task(behaviors, {}, {}, test::isac(), box_at(40, -40), "s", command);
  const Plan shifted = plan_task(behaviors, c, {}, test::isac(), box_at(40, -40), "s", command);
  EXPECT_NEAR(
      (shifted.motion[0].trajectory.points.back() - plain.motion[0].trajectory.points.back()).z(),
      3.0, 1e-9);
}

}  // namespace
}  // namespace cogil
