#include <gtest/gtest.h>

#include "rehearsal/rehearsal.h"

namespace cogil {
namespace {

const RobotModel& robot() {
  static const RobotModel model = read_robot_model(default_robot_urdf());
  return model;
}

BehaviorMotion straight(const Vec3& a, const Vec3& b, int points) {
  BehaviorMotion m;
  m.behavior = "reaching";
  for (int i = 0; i < points; ++i) {
    const double s = points == 1 ? 1.0 : static_cast<double>(i) / (points - 1);
    m.trajectory.push_back(s, a + (b - a) * s, 0);
  }
  return m;
}

Scene empty_scene() {
  Scene scene;
  scene.table_z = -46;
  return scene;
}

const Box kFarBox{"box", Vec3(200, 0, -46), Vec3(18, 18, 12), "yellow"};

TEST(Rehearsal, ApprovesAClearMotion) {
  const Vec3 a(45, -35, -25), b(50, -20, -25);
  const Rehearsal r = rehearse(robot(), Arm::right, {straight(a, b, 10)}, empty_scene(), kFarBox);
  EXPECT_TRUE(r.ok()) << to_string(r.verdict) << " at " << r.via_point;
  EXPECT_EQ(r.joint_path.size(), 10u);
}

// Two via points on either side of a 1 cm thin wall: no via point touches it, the swept motion
// does.
TEST(Rehearsal, RejectsAThinObstacleBetweenTwoViaPoints) {
  const Vec3 a(45, -40, -28), b(45, -10, -28);
  Scene scene = empty_scene();
  scene.obstacles.push_back({"wall", Vec3(45, -25, -46), Vec3(30, 1, 40), "blue"});
  const Rehearsal r = rehearse(robot(), Arm::right, {straight(a, b, 2)}, scene, kFarBox);
  EXPECT_EQ(r.verdict, Verdict::collision_obstacle);
  EXPECT_EQ(r.via_point, 1);
  EXPECT_EQ(r.obstacle, "wall");
  // Without the wall the same motion passes.
  EXPECT_TRUE(rehearse(robot(), Arm::right, {straight(a, b, 2)}, empty_scene(), kFarBox).ok());
}

TEST(Rehearsal, FarPointIsOutOfTheWorkingSpace) {
  const Vec3 a(45, -35, -25), far(150, -35, -25);
  const Rehearsal r = rehearse(robot(), Arm::right, {straight(a, far, 2)}, empty_scene(), kFarBox);
  EXPECT_EQ(r.verdict, Verdict::out_of_workspace);
  EXPECT_EQ(r.via_point, 1);
  // On the way there, the first via points are reachable; the arm gives out before eq 74 does.
  const Rehearsal gradual =
      rehearse(robot(), Arm::right, {straight(a, far, 40)}, empty_scene(), kFarBox);
  EXPECT_FALSE(gradual.ok());
  EXPECT_GT(gradual.via_point, 0);
}

TEST(Rehearsal, HandTouchingTheTargetBeforeThePushIsACollision) {
  const Box box{"box", Vec3(45, -25, -46), Vec3(18, 18, 12), "yellow"};
  const Vec3 a(45, -25, -10), into(45, -25, -38);  // straight down into the box top
  const Rehearsal r = rehearse(robot(), Arm::right, {straight(a, into, 15)}, empty_scene(), box);
  EXPECT_EQ(r.verdict, Verdict::collision_object);
}

TEST(Rehearsal, PushingMovesTheTargetInsteadOfColliding) {
  const Box box{"box", Vec3(50, -45, -46), Vec3(18, 18, 12), "yellow"};
  BehaviorMotion push = straight(Vec3(50, -30, -40), Vec3(50, -45, -40), 16);
  push.behavior = "pushing right";
  push.pushes_target = true;
  push.push_direction = -Vec3::UnitY();
  const Rehearsal r = rehearse(robot(), Arm::right, {push}, empty_scene(), box);
  EXPECT_TRUE(r.ok()) << to_string(r.verdict) << " " << r.link << " at " << r.via_point;
  EXPECT_GT(-r.target_displacement.y(), 5.0);
  // An obstacle in the way of the pushed box is a collision with the obstacle.
  Scene blocked = empty_scene();
  blocked.obstacles.push_back({"obstacle", Vec3(50, -60, -46), Vec3(5, 5, 20), "blue"});
  EXPECT_EQ(rehearse(robot(), Arm::right, {push}, blocked, box).verdict,
            Verdict::collision_obstacle);
}

}  // namespace
}  // namespace cogil
