// The reachability pattern of Experiment 3A (Table 6): which arm can push the 18x18x12 box to the
// right from each of the ten locations, judged by inverse kinematics alone.
#include <gtest/gtest.h>

#include <cstdio>

#include "robot_test_util.h"

namespace cogil {
namespace {

using test::isac;

constexpr double kTableZ = -46;
constexpr double kHalfWidth = 9;   // the box is 18 cm wide
constexpr double kHalfHeight = 6;  // and 12 cm high
constexpr double kClearance = 6;   // approach 6 cm outside the +y face
constexpr double kStroke = 15;     // push 15 cm toward -y from contact

// The push geometry the motion module uses: tool point at half the box height, tool axis down,
// first at the approach point beside the +y face, then 15 cm past the face toward -y.
struct PushReach {
  bool approach = false;
  bool push_end = false;
  bool both() const { return approach && push_end; }
};

PushReach reach_push_right(Arm arm, double cx, double cy) {
  KinematicsWorkspace ws;
  const double z = kTableZ + kHalfHeight;
  const Vec3 approach(cx, cy + kHalfWidth + kClearance, z);
  const Vec3 push_end(cx, cy + kHalfWidth - kStroke, z);
  PushReach reach;
  const IkResult a = inverse_kinematics(isac(), arm, {approach}, isac().arm(arm).home, ws);
  reach.approach = a.success;
  const JointVector seed = a.success ? a.q : isac().arm(arm).home;  // warm start from the approach
  reach.push_end = inverse_kinematics(isac(), arm, {push_end}, seed, ws).success;
  return reach;
}

struct Location {
  int number;
  double x, y;
};
constexpr Location kLocations[] = {{1, 40, -40}, {2, 40, 0},   {3, 40, 25}, {4, 40, 50},
                                   {5, 40, 90},  {6, 70, -40}, {7, 70, 0},  {8, 70, 25},
                                   {9, 70, 50},  {10, 70, 90}};

TEST(Reachability, MatchesExperiment3A) {
  for (const Location& l : kLocations) {
    const PushReach right = reach_push_right(Arm::right, l.x, l.y);
    const PushReach left = reach_push_right(Arm::left, l.x, l.y);
    std::printf("location %2d {%2.0f, %3.0f}: right approach %d end %d | left approach %d end %d\n",
                l.number, l.x, l.y, right.approach, right.push_end, left.approach, left.push_end);
    switch (l.number) {
      case 1:
      case 6:
      case 7:
        EXPECT_TRUE(right.both()) << "location " << l.number;
        break;
      case 2:
      case 3:
      case 4:
      case 8:
      case 9:
        EXPECT_TRUE(left.both()) << "location " << l.number;
        break;
      case 5:
        EXPECT_FALSE(left.both()) << "location 5";
        EXPECT_FALSE(right.both()) << "location 5";
        break;
      case 10:
        EXPECT_FALSE(left.both()) << "location 10";
        EXPECT_FALSE(right.both()) << "location 10";
        break;
    }
  }
}

}  // namespace
}  // namespace cogil
