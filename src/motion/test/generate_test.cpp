#include <gtest/gtest.h>

#include "core/error.h"
#include "memory/library.h"
#include "motion/task.h"

namespace cogil {
namespace {

std::vector<Behavior> push_sequence(const std::string& direction) {
  std::vector<Behavior> seq;
  for (const Behavior& b : table4_behaviors())
    if (b.name == "reaching" || b.name == "pushing " + direction) seq.push_back(b);
  if (seq.front().name != "reaching") std::swap(seq[0], seq[1]);
  return seq;
}

Task box_task(const Vec3& at, const std::string& direction) {
  Task task;
  task.target = {"box", at, Vec3(18, 18, 12), "yellow"};
  task.direction = *direction_from_string(direction);
  return task;
}

// Reaching ends beside the face the push needs, and the push moves the hand along the direction.
TEST(Motion, ReachThenPushInEveryDirection) {
  for (const std::string dir : {"right", "left", "forward"}) {
    const Task task = box_task(Vec3(50, 0, -46), dir);
    const auto motions = generate_motion(push_sequence(dir), task, Vec3(20, -30, -20));
    ASSERT_EQ(motions.size(), 2u) << dir;
    EXPECT_EQ(motions[0].method, GenerationMethod::attractor);
    const Vec3 d = direction_vector(*direction_from_string(dir));
    const Vec3 reach_end = motions[0].trajectory.points.back();
    EXPECT_NEAR((reach_end - (push_contact(task, d) - d * task.clearance)).norm(), 0, 1e-9) << dir;
    // Outside the box before the push: the hand is `clearance` from the face.
    const Vec3 rel = reach_end - task.target.centre();
    EXPECT_NEAR(rel.dot(d), -(task.target.size.cwiseProduct(d).cwiseAbs().sum() / 2 + 6), 1e-9);
    EXPECT_TRUE(motions[1].pushes_target);
    const Vec3 travel = motions[1].trajectory.points.back() - motions[1].trajectory.points.front();
    EXPECT_NEAR(travel.normalized().dot(d), 1.0, 1e-6) << dir;
    EXPECT_NEAR(travel.norm(), task.clearance + task.push_distance, 1e-6);
    // The push starts where reaching ended.
    EXPECT_NEAR((motions[1].trajectory.points.front() - reach_end).norm(), 0, 1e-6);
  }
}

TEST(Motion, CompensationShiftsEveryGoal) {
  Task task = box_task(Vec3(50, 0, -46), "right");
  const auto plain = generate_motion(push_sequence("right"), task, Vec3(20, -30, -20));
  task.compensation = Vec3(1, -2, 3);
  const auto shifted = generate_motion(push_sequence("right"), task, Vec3(20, -30, -20));
  EXPECT_NEAR(
      (shifted[0].trajectory.points.back() - plain[0].trajectory.points.back() - task.compensation)
          .norm(),
      0, 1e-9);
}

TEST(Motion, OnlyTheCommandsDirectionsAreDirections) {
  EXPECT_FALSE(direction_from_string("up"));
  for (Direction d : {Direction::right, Direction::left, Direction::forward, Direction::backward})
    EXPECT_EQ(direction_from_string(to_string(d)), d);
  EXPECT_EQ(direction_vector(Direction::none), Vec3::Zero());
}

}  // namespace
}  // namespace cogil
