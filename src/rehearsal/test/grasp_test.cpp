// Grasping (Experiment 2): the hand may close on the target it is about to grasp, no other link
// may touch it, and a target in hand moves with the hand instead of being an obstacle.
#include <gtest/gtest.h>

#include "motion/task.h"
#include "rehearsal/rehearsal.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

BehaviorMotion straight(const std::string& name, const Vec3& a, const Vec3& b, int points) {
  BehaviorMotion m;
  m.behavior = name;
  for (int i = 0; i < points; ++i) {
    const double s = static_cast<double>(i) / (points - 1);
    m.trajectory.push_back(s, a + (b - a) * s, 0);
  }
  return m;
}

Scene scene_with(const Box& toy) {
  Scene scene;
  scene.table_z = -46;
  scene.objects.push_back(toy);
  return scene;
}

const Box kToy{"yo-yo", Vec3(45, -30, -46), Vec3(6, 6, 6), "red"};

// Coming down 2 cm into the toy's top: a collision for a plain reach, not for the reach to a
// grasp.
TEST(RehearsalGrasp, OnlyTheHandMayCloseOnTheTargetItGrasps) {
  BehaviorMotion reach = straight("reaching", Vec3(45, -30, -20), Vec3(45, -30, -42), 8);
  const Scene scene = scene_with(kToy);
  const Rehearsal plain = rehearse(test::isac(), Arm::right, {reach}, scene, kToy);
  EXPECT_EQ(plain.verdict, Verdict::collision_object);
  EXPECT_EQ(plain.link, "end-effector");
  reach.touches_target = true;
  const Rehearsal grasp = rehearse(test::isac(), Arm::right, {reach}, scene, kToy);
  EXPECT_TRUE(grasp.ok()) << to_string(grasp.verdict) << " " << grasp.link;
  // Going 24 cm down into a tall target, the wrist follows the hand into it: a collision.
  const Box tall{"tall", Vec3(45, -30, -46), Vec3(6, 6, 30), "red"};
  BehaviorMotion deep = straight("reaching", Vec3(45, -30, -10), Vec3(45, -30, -40), 10);
  deep.touches_target = true;
  const Rehearsal wrist = rehearse(test::isac(), Arm::right, {deep}, scene_with(tall), tall);
  EXPECT_EQ(wrist.verdict, Verdict::collision_object);
  EXPECT_NE(wrist.link, "end-effector");
}

TEST(RehearsalGrasp, ATargetInHandIsNoObstacleButTheTableStillIs) {
  BehaviorMotion held = straight("yo-yo motion", Vec3(45, -30, -40), Vec3(45, -30, -25), 8);
  held.holds_target = true;
  held.touches_target = true;
  EXPECT_TRUE(rehearse(test::isac(), Arm::right, {held}, scene_with(kToy), kToy).ok());
  BehaviorMotion down = straight("yo-yo motion", Vec3(45, -30, -40), Vec3(45, -30, -60), 8);
  down.holds_target = true;
  const Rehearsal r = rehearse(test::isac(), Arm::right, {down}, scene_with(kToy), kToy);
  EXPECT_FALSE(r.ok());
}

// generate_motion marks the reach before a grasp, the grasp and what follows with the toy in hand.
TEST(RehearsalGrasp, GenerationMarksTheGraspingBehaviors) {
  Task task;
  task.target = kToy;
  const auto motion =
      generate_motion({manual_behavior("reaching", 0, 0, 1), manual_behavior("grasping", 1, 0, 3),
                       manual_behavior("lifting", 3, 0, 1)},
                      task, Vec3(30, -25, -16));
  ASSERT_EQ(motion.size(), 3u);
  EXPECT_TRUE(motion[0].touches_target);
  EXPECT_FALSE(motion[0].holds_target);
  EXPECT_TRUE(motion[1].touches_target);
  EXPECT_FALSE(motion[1].holds_target);
  EXPECT_TRUE(motion[2].holds_target);
  const Scene scene = scene_with(kToy);
  EXPECT_TRUE(rehearse(test::isac(), Arm::right, motion, scene, kToy).ok());
}

}  // namespace
}  // namespace cogil
