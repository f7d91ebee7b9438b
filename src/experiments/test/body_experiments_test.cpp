// The rehearsal against physics on seeded random scenes: whatever the rehearsal approves, the
// simulated body carries out without touching an obstacle or hitting the box before the push.
#include <gtest/gtest.h>

#include <iostream>
#include <random>

#include "core/error.h"
#include "experiments/body_experiments.h"
#include "experiments/experiments.h"
#include "language/command.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

// A box somewhere on the table in front of ISAC, in half the scenes an obstacle near it (beside,
// ahead or behind, of Exp. 3B's sizes), never interpenetrating.
Scene random_scene(std::mt19937& rng, double with_obstacle = 0.5) {
  std::uniform_real_distribution<double> x(30, 75), y(-60, 60), near(-30, 30), coin(0, 1);
  const double sizes[] = {1, 5, 10, 20};
  for (;;) {
    Scene scene;
    scene.objects.push_back({"box", Vec3(x(rng), y(rng), -46), Vec3(18, 18, 12), "yellow"});
    if (coin(rng) < with_obstacle) {
      const double s = sizes[std::uniform_int_distribution<int>(0, 3)(rng)];
      const Vec3 at = scene.objects[0].position + Vec3(near(rng), near(rng), 0);
      scene.obstacles.push_back({"obstacle", at, Vec3(s, s, 20), "blue"});
    }
    try {
      validate_scene(scene, scene.objects[0]);
      return scene;
    } catch (const InputError&) {
    }
  }
}

struct RandomTrials {
  TrialTally tally;
  int approved = 0;  // arm trials the rehearsal approved
  int ompl = 0;      // of them, with the global planner's way
};

// `scenes` seeded random scenes (an obstacle in each with probability `with_obstacle`), a push
// each in a random direction, the command followed by `suffix`; every rehearsed arm executed.
RandomTrials random_trials(unsigned seed, int scenes, double with_obstacle,
                           const std::string& suffix) {
  std::mt19937 rng(seed);
  const std::vector<Behavior> behaviors = experiment_behaviors();
  PlanOptions options;
  options.rehearse_every_arm = true;
  const char* commands[] = {"push the box to the right", "push the box to the left",
                            "push the box forward"};
  RandomTrials out;
  for (int i = 0; i < scenes; ++i) {
    const Scene scene = random_scene(rng, with_obstacle);
    const std::string command = commands[std::uniform_int_distribution<int>(0, 2)(rng)] + suffix;
    const Plan plan = plan_task(behaviors, {}, {}, test::isac(), scene, "random scene",
                                parse_command(command), options);
    for (const Attempt& a : plan.attempts)
      out.ompl += a.rehearsal.ok() && !a.motion.empty() &&
                  a.motion.front().method == GenerationMethod::ompl;
    const std::vector<ArmTrial> trials = arm_trials(test::isac(), scene, scene.objects[0], plan);
    const std::string id = "scene " + std::to_string(i) + " (" + command + ")";
    out.tally.add(id, trials);
    for (const ArmTrial& t : trials) {
      out.approved += t.approved();
      EXPECT_FALSE(t.unsafe()) << id << ", box at " << scene.objects[0].position.transpose() << ", "
                               << t.arm << ": " << describe(trials);
    }
  }
  std::cerr << out.tally.markdown() << "\napproved ways of the global planner: " << out.ompl
            << "\n";
  return out;
}

TEST(BodyExperiments, TheRehearsalNeverApprovesAnUnsafeMotionOnRandomScenes) {
  constexpr int kScenes = 60;
  const RandomTrials r = random_trials(2013, kScenes, 0.5, "");
  EXPECT_EQ(r.tally.unsafe, 0);
  EXPECT_GE(r.tally.agreement(), 0.95);
  EXPECT_GE(r.approved, kScenes / 2);  // the scenes exercise the approvals, not only rejections
}

// Every scene has an obstacle and every command says "while avoiding obstacles": the potential
// field and, where a reach still hits the obstacle, the global planner's way, each rehearsed and
// then executed on the body.
TEST(BodyExperiments, AvoidingMotionsAreNeverUnsafeOnRandomScenesWithObstacles) {
  const RandomTrials r = random_trials(2026, 40, 1.0, " while avoiding obstacles");
  EXPECT_EQ(r.tally.unsafe, 0);
  EXPECT_GE(r.tally.agreement(), 0.95);
}

// A rejected arm is forced and its physics reported: Exp. 3A's location 3, where the right arm
// cannot reach (Table 6) and the left pushes the box.
TEST(BodyExperiments, ArmTrialsExecuteTheChosenAndTheForcedArm) {
  Scene scene;
  scene.objects.push_back({"box", Vec3(40, 25, -46), Vec3(18, 18, 12), "yellow"});
  PlanOptions options;
  options.rehearse_every_arm = true;
  const Plan plan = plan_task(experiment_behaviors(), {}, {}, test::isac(), scene, "3a",
                              parse_command("push the box to the right"), options);
  ASSERT_EQ(plan.decision, Decision::left);
  const std::vector<ArmTrial> trials = arm_trials(test::isac(), scene, scene.objects[0], plan);
  ASSERT_EQ(trials.size(), 2u);
  EXPECT_EQ(trials[0].arm, "right");
  EXPECT_EQ(trials[0].role, "forced");
  EXPECT_EQ(trials[1].role, "chosen");
  EXPECT_TRUE(trials[1].execution.success);
  EXPECT_TRUE(trials[1].agrees());
  EXPECT_LT(trials[1].execution.target_displacement.y(), -5.0);
  TrialTally tally;
  tally.add("location 3", trials);
  EXPECT_EQ(tally.trials, 2);
  EXPECT_EQ(tally.disagreements.size(), static_cast<std::size_t>(tally.trials - tally.agree));
  Json summary;
  tally.write_summary(summary);
  for (const char* key :
       {"arm_trials", "rehearsal_physics_agreement", "unsafe_approvals", "disagreements"})
    EXPECT_TRUE(summary.contains(key)) << key;
}

}  // namespace
}  // namespace cogil
