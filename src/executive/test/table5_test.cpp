// Every row of Table 5 reached from plan_task through the behaviors' features and learned models,
// under names no part of the pipeline knows.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "executive/executive.h"
#include "primitives/dmp.h"
#include "primitives/reproduction.h"
#include "primitives/rhythmic_dmp.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

using M = GenerationMethod;

const Box kBox{"box", Vec3(40, -40, -46), Vec3(18, 18, 12), "yellow"};
const Vec3 kTop = kBox.centre() + Vec3(0, 0, 6);

Behavior learned(const std::string& name, Features features, const Json& models = {}) {
  Behavior b = manual_behavior(name, features);
  if (!models.is_null()) b.original_model = models.dump();
  b.models = parse_learned_models(b.original_model, name);
  return b;
}

// The motion plan_task generated for `goal` with the behaviors `taught` (plus starting, ending).
std::vector<BehaviorMotion> planned(std::vector<Behavior> taught, const std::string& goal,
                                    const Scene& scene, bool avoid = false) {
  std::vector<Behavior> all(2);
  all[0].name = kStarting;
  all[1].name = kEnding;
  all[1].pre = Condition::terminal;
  for (Behavior& b : taught) all.push_back(std::move(b));
  Command c;
  c.text = "test the box";
  c.goal = goal;
  c.verb = "test";
  c.object = "box";
  if (avoid) c.subgoals.push_back({"avoid", "obstacles", ""});
  const Plan plan = plan_task(all, {}, {}, test::isac(), scene, "scene.json", c);
  EXPECT_FALSE(plan.motion.empty()) << plan.message;
  return plan.motion;
}

Scene scene(bool with_obstacle = false) {
  Scene s;
  s.objects.push_back(kBox);
  if (with_obstacle) s.obstacles.push_back({"post", Vec3(30, -40, -46), Vec3(4, 4, 30), "blue"});
  return s;
}

// A reach from (20, -30, -20) to the box's top that arcs 8 cm up on its way.
Trajectory arced_reach(double duration = 1.5) {
  Trajectory t;
  const Vec3 a(20, -30, -20);
  for (int k = 0; k <= 60; ++k) {
    const double s = k / 60.0;
    const double smooth = s * s * (3 - 2 * s);
    t.push_back(s * duration,
                a + smooth * (kTop - a) + Vec3(0, 0, 8 * std::sin(std::numbers::pi * s)), 0);
  }
  return t;
}

// z(t) = 5 sin(2 pi t / period) about `at`, `cycles` times.
Trajectory bouncing(double period, int cycles, const Vec3& at) {
  Trajectory t;
  const int n = 40 * cycles;
  for (int k = 0; k <= n; ++k) {
    const double time = period * cycles * k / n;
    t.push_back(time, at + Vec3(0, 0, 5 * std::sin(2 * std::numbers::pi * time / period)), 1);
  }
  return t;
}

const BehaviorMotion& motion_of(const std::vector<BehaviorMotion>& motion,
                                const std::string& name) {
  for (const BehaviorMotion& m : motion)
    if (m.behavior == name) return m;
  throw std::logic_error("no motion of " + name);
}

TEST(Table5, InternalZeroPostOneIsTheAttractorToTheObject) {
  const auto m = planned({learned("nudging", table1(0, 0, 1))}, "nudging", scene());
  EXPECT_EQ(motion_of(m, "nudging").method, M::attractor);
  EXPECT_LT((motion_of(m, "nudging").trajectory.points.back() - kTop).norm(), 1e-9);
}

TEST(Table5, PostTwoKeepsItsDistanceWithThePotentialField) {
  const auto m = planned({learned("hovering", table1(0, 0, 2))}, "hovering", scene(true));
  const BehaviorMotion& h = motion_of(m, "hovering");
  EXPECT_EQ(h.method, M::potential_field);
  EXPECT_LT((h.trajectory.points.back() - (kTop + Vec3(0, 0, 15))).norm(), 2.0);
}

TEST(Table5, PostThreeClosesAndPostFourOpensTheGripper) {
  const auto m =
      planned({learned("approaching", table1(0, 0, 1)), learned("pinching", table1(1, 0, 3)),
               learned("letting go", table1(3, 0, 4))},
              "letting go", scene());
  const BehaviorMotion& close = motion_of(m, "pinching");
  const BehaviorMotion& open = motion_of(m, "letting go");
  EXPECT_EQ(close.method, M::close_gripper);
  EXPECT_EQ(open.method, M::open_gripper);
  EXPECT_EQ(close.trajectory.gripper.back(), 1.0);
  EXPECT_EQ(open.trajectory.gripper.back(), 0.0);
}

TEST(Table5, InternalOneIsTheLearnedDmpEndingAtTheObject) {
  const Json models = {{"dmp", to_json(learn_dmp(arced_reach()))}};
  const auto m = planned({learned("swooping", table1(0, 1, 1), models)}, "swooping", scene());
  const BehaviorMotion& s = motion_of(m, "swooping");
  EXPECT_EQ(s.method, M::dmp);
  EXPECT_LT((s.trajectory.points.back() - kTop).norm(), 1.0);
  double highest = -1e9;  // the demonstrated arc, not the straight line of the attractor
  for (const Vec3& p : s.trajectory.points) highest = std::max(highest, p.z());
  EXPECT_GT(highest, -20 + 2.0);
}

TEST(Table5, AvoidingObstaclesTurnsTheDmpIntoThePotentialFieldDmp) {
  const Json models = {{"dmp", to_json(learn_dmp(arced_reach()))}};
  const auto m =
      planned({learned("swooping", table1(0, 1, 1), models)}, "swooping", scene(true), true);
  EXPECT_EQ(motion_of(m, "swooping").method, M::potential_field_dmp);
}

TEST(Table5, InternalTwoReproducesTheLearnedTrajectoryFromTheHand) {
  const Trajectory demo = arced_reach(2.0);
  const Json models = {{"reproduction", to_json(learn_reproduction(demo))}};
  const auto m = planned({learned("tracing", table1(0, 2, 1), models)}, "tracing", scene());
  const BehaviorMotion& t = motion_of(m, "tracing");
  ASSERT_EQ(t.method, M::reproduction);
  const Vec3 start = t.trajectory.points.front();
  for (std::size_t k = 0; k < t.trajectory.size(); ++k) {
    const double time = t.trajectory.times[k] - t.trajectory.times.front();
    const Vec3 want = position_at(demo, time) - demo.points.front() + start;
    EXPECT_LT((t.trajectory.points[k] - want).norm(), 0.3) << "t = " << time;
  }
}

TEST(Table5, APeriodicBehaviorIsTheRhythmicDmpWithTheDemonstratedPeriod) {
  const double period = 0.9;
  const Trajectory demo = bouncing(period, 1, kTop);
  const Json models = {{"rhythmic", to_json(learn_rhythmic_dmp(demo))}, {"cycles", 4}};
  const auto m =
      planned({learned("approaching", table1(0, 0, 1)), learned("pinching", table1(1, 0, 3)),
               learned("bouncing", table1(3, 1, 3), models)},
              "bouncing", scene());
  const BehaviorMotion& b = motion_of(m, "bouncing");
  ASSERT_EQ(b.method, M::rhythmic_dmp);
  EXPECT_NEAR(b.trajectory.duration(), 4 * period, 0.11);
  EXPECT_NEAR(oscillation_period(b.trajectory), period, 0.05 * period);
  double lo = 1e9, hi = -1e9;
  for (const Vec3& p : b.trajectory.points) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  EXPECT_NEAR(hi - lo, 10.0, 1.5);  // the demonstrated amplitude, 5 cm either side
  EXPECT_LT(
      (b.trajectory.points.front() - motion_of(m, "pinching").trajectory.points.back()).norm(),
      0.5);  // from where the hand is
}

}  // namespace
}  // namespace cogil
