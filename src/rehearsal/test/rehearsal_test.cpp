#include <gtest/gtest.h>

#include "rehearsal/rehearsal.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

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
  const Rehearsal r =
      rehearse(test::isac(), Arm::right, {straight(a, b, 10)}, empty_scene(), kFarBox);
  EXPECT_TRUE(r.ok()) << to_string(r.verdict) << " at " << r.via_point;
  EXPECT_EQ(r.joint_path.size(), 10u);
}

// Two via points on either side of a 1 cm thin wall: no via point touches it, the swept motion
// does.
TEST(Rehearsal, RejectsAThinObstacleBetweenTwoViaPoints) {
  const Vec3 a(45, -40, -28), b(45, -10, -28);
  Scene scene = empty_scene();
  scene.obstacles.push_back({"wall", Vec3(45, -25, -46), Vec3(30, 1, 40), "blue"});
  const Rehearsal r = rehearse(test::isac(), Arm::right, {straight(a, b, 2)}, scene, kFarBox);
  EXPECT_EQ(r.verdict, Verdict::collision_obstacle);
  EXPECT_EQ(r.via_point, 1);
  EXPECT_EQ(r.obstacle, "wall");
  // Without the wall the same motion passes.
  EXPECT_TRUE(rehearse(test::isac(), Arm::right, {straight(a, b, 2)}, empty_scene(), kFarBox).ok());
}

TEST(Rehearsal, FarPointIsOutOfTheWorkingSpace) {
  const Vec3 a(45, -35, -25), far(150, -35, -25);
  const Rehearsal r =
      rehearse(test::isac(), Arm::right, {straight(a, far, 2)}, empty_scene(), kFarBox);
  EXPECT_EQ(r.verdict, Verdict::out_of_workspace);
  EXPECT_EQ(r.via_point, 1);
  // On the way there, the first via points are reachable; the arm gives out before eq 74 does.
  const Rehearsal gradual =
      rehearse(test::isac(), Arm::right, {straight(a, far, 40)}, empty_scene(), kFarBox);
  EXPECT_FALSE(gradual.ok());
  EXPECT_GT(gradual.via_point, 0);
}

TEST(Rehearsal, HandTouchingTheTargetBeforeThePushIsACollision) {
  const Box box{"box", Vec3(45, -25, -46), Vec3(18, 18, 12), "yellow"};
  const Vec3 a(45, -25, -10), into(45, -25, -38);  // straight down into the box top
  const Rehearsal r =
      rehearse(test::isac(), Arm::right, {straight(a, into, 15)}, empty_scene(), box);
  EXPECT_EQ(r.verdict, Verdict::collision_object);
}

TEST(Rehearsal, PushingMovesTheTargetInsteadOfColliding) {
  const Box box{"box", Vec3(50, -45, -46), Vec3(18, 18, 12), "yellow"};
  BehaviorMotion push = straight(Vec3(50, -30, -40), Vec3(50, -45, -40), 16);
  push.behavior = "pushing right";
  push.pushes_target = true;
  push.push_direction = -Vec3::UnitY();
  const Rehearsal r = rehearse(test::isac(), Arm::right, {push}, empty_scene(), box);
  EXPECT_TRUE(r.ok()) << to_string(r.verdict) << " " << r.link << " at " << r.via_point;
  EXPECT_GT(-r.target_displacement.y(), 5.0);
  // An obstacle in the way of the pushed box is a collision with the obstacle.
  Scene blocked = empty_scene();
  blocked.obstacles.push_back({"obstacle", Vec3(50, -60, -46), Vec3(5, 5, 20), "blue"});
  EXPECT_EQ(rehearse(test::isac(), Arm::right, {push}, blocked, box).verdict,
            Verdict::collision_obstacle);
}

BehaviorMotion push_right(const Vec3& from, double distance) {
  BehaviorMotion push = straight(from, from - Vec3(0, distance, 0), 16);
  push.behavior = "pushing right";
  push.pushes_target = true;
  push.push_direction = -Vec3::UnitY();
  return push;
}

// The box of PushingMovesTheTargetInsteadOfColliding pushed with the hand `across` cm off the
// middle of its face (along x).
Rehearsal push_off_centre(double across) {
  const Box box{"box", Vec3(50, -45, -46), Vec3(18, 18, 12), "yellow"};
  return rehearse(test::isac(), Arm::right, {push_right(Vec3(50 + across, -30, -40), 15)},
                  empty_scene(), box);
}

// Only the middle of the face carries the box straight; a hand beside the box passes it by.
TEST(Rehearsal, APushMovesTheTargetOnlyFromTheMiddleOfTheFace) {
  const Rehearsal middle = push_off_centre(2);
  EXPECT_TRUE(middle.ok()) << to_string(middle.verdict);
  EXPECT_GT(-middle.target_displacement.y(), 5.0);
  for (double across : {6.0, 14.0}) {  // near the edge (half-width 9), beside the box
    const Rehearsal off = push_off_centre(across);
    EXPECT_EQ(off.verdict, Verdict::unreachable) << across << ": " << to_string(off.verdict);
    EXPECT_TRUE(off.target_displacement.isZero()) << across;
  }
}

// Where eq 76 does not converge, the rehearsal goes on with the closest pose, as the executor
// commands it, and judges the miss by its effect.
TEST(Rehearsal, AMissedViaPointIsJudgedByWhatTheClosestPoseDoes) {
  const Vec3 a(45, -35, -25), across_the_body(40, 45, -40);  // past the right arm's adduction
  const BehaviorMotion reach = straight(a, across_the_body, 20);
  const Rehearsal strict = rehearse(test::isac(), Arm::right, {reach}, empty_scene(), kFarBox);
  EXPECT_EQ(strict.verdict, Verdict::unreachable);
  EXPECT_GT(strict.largest_miss, RehearsalOptions{}.reach_tolerance);
  EXPECT_EQ(strict.joint_path.size(), static_cast<std::size_t>(strict.via_point));
  RehearsalOptions lenient;
  lenient.reach_tolerance = 1e3;
  const Rehearsal closest =
      rehearse(test::isac(), Arm::right, {reach}, empty_scene(), kFarBox, lenient);
  EXPECT_TRUE(closest.ok()) << to_string(closest.verdict);
  EXPECT_EQ(closest.joint_path.size(), reach.trajectory.size());
  EXPECT_GT(closest.largest_miss, strict.largest_miss - 1e-9);
  // A push whose start the arm misses by a little still moves the box: approved.
  KinematicsWorkspace ws;
  const JointVector home = test::isac().arm(Arm::right).home;
  IkResult best;
  double start_y = 34;
  for (; start_y < 60; start_y += 0.5) {  // the first push start the arm cannot reach exactly
    best = inverse_kinematics(test::isac(), Arm::right,
                              ToolTarget{Vec3(40, start_y, -40), kToolDown, true}, home, ws);
    if (!best.success) break;
  }
  ASSERT_FALSE(best.success);
  const Vec3 start(40, start_y, -40);
  const Box near{"box", Vec3(40, start_y - 16, -46), Vec3(18, 18, 12), "yellow"};
  const Rehearsal pushed =
      rehearse(test::isac(), Arm::right,
               {straight(Vec3(45, -25, -16), start + Vec3(0, 0, 20), 10),
                straight(start + Vec3(0, 0, 20), start, 10), push_right(start, 10)},
               empty_scene(), near);
  EXPECT_GT(pushed.largest_miss, 0.0);
  EXPECT_LT(pushed.largest_miss, 3.0);
  EXPECT_TRUE(pushed.ok()) << to_string(pushed.verdict) << " " << pushed.link;
  EXPECT_GT(-pushed.target_displacement.y(), 5.0);
}

}  // namespace
}  // namespace cogil
