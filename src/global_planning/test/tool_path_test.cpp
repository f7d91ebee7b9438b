#include "global_planning/tool_path.h"

#include <gtest/gtest.h>

#include <array>
#include <thread>

#include "core/error.h"
#include "rehearsal/rehearsal.h"
#include "robot/test/robot_test_util.h"

namespace cogil {
namespace {

Vec3 home_tool(Arm arm) {
  KinematicsWorkspace ws;
  forward_kinematics(test::isac(), arm, test::isac().arm(arm).home, ws);
  return ws.tool_position;
}

// A box to push to the right and a block under the straight way from the right hand to the push's
// approach.
struct Case {
  Box target{"box", Vec3(55, -25, -46), Vec3(18, 18, 12), "yellow"};
  Scene scene;
  Vec3 approach = Vec3(55, -10, -40);  // 6 cm off the face at y = -16, half the box's height up
  Case() {
    scene.objects.push_back(target);
    scene.obstacles.push_back({"block", Vec3(42, -18, -46), Vec3(12, 12, 18), "blue"});
  }
};

Rehearsal rehearsed(const Case& c, const Trajectory& t) {
  BehaviorMotion m;
  m.behavior = "way";
  m.trajectory = t;
  RehearsalOptions o;
  o.obstacle_margin = 1.0;
  return rehearse(test::isac(), Arm::right, {m}, c.scene, c.target, o);
}

Trajectory straight(const Vec3& a, const Vec3& b) {
  Trajectory t;
  for (int k = 0; k <= 20; ++k) t.push_back(0.1 * k, a + (b - a) * (k / 20.0), 0);
  return t;
}

TEST(GlobalPlanning, FindsAWayAroundWhatBlocksTheStraightLine) {
  const Case c;
  const Vec3 from = home_tool(Arm::right);
  ASSERT_FALSE(rehearsed(c, straight(from, c.approach)).ok()) << "the case must block the line";
  const auto path = plan_tool_path(test::isac(), Arm::right, from, c.approach, c.scene, c.target);
  ASSERT_TRUE(path) << path.error();
  const Trajectory t = timed_path(*path, {});
  EXPECT_LT((t.points.front() - from).norm(), 1e-9);
  EXPECT_LT((t.points.back() - c.approach).norm(), 1e-9);
  const Rehearsal r = rehearsed(c, t);  // the rehearsal's own judgement, swept checks included
  EXPECT_TRUE(r.ok()) << to_string(r.verdict) << " at " << r.via_point << " " << r.link;
  for (std::size_t k = 1; k < t.size(); ++k)  // no via point jumps
    EXPECT_LT((t.points[k] - t.points[k - 1]).norm(), 25.0 * 0.1 * 2);
}

TEST(GlobalPlanning, SeededRunsRepeat) {
  const Case c;
  const Vec3 from = home_tool(Arm::right);
  const auto a = plan_tool_path(test::isac(), Arm::right, from, c.approach, c.scene, c.target);
  const auto b = plan_tool_path(test::isac(), Arm::right, from, c.approach, c.scene, c.target);
  ASSERT_TRUE(a) << a.error();
  ASSERT_TRUE(b);
  ASSERT_EQ(a->size(), b->size());
  for (std::size_t i = 0; i < a->size(); ++i) EXPECT_EQ((*a)[i], (*b)[i]);
}

// OMPL seeds every sampler from one process-wide generator, which each search reseeds: searches
// on two threads at once (a two-goal command's arms, a sweep's cases) give the way of one alone.
TEST(GlobalPlanning, SearchesOnTwoThreadsAtOnceRepeatTheWayOfOneAlone) {
  const Case c;
  const Vec3 from = home_tool(Arm::right);
  const auto alone = plan_tool_path(test::isac(), Arm::right, from, c.approach, c.scene, c.target);
  ASSERT_TRUE(alone) << alone.error();
  for (int round = 0; round < 4; ++round) {
    std::array<Expected<std::vector<Vec3>>, 2> ways{Unexpected{""}, Unexpected{""}};
    std::thread other([&] {
      ways[1] = plan_tool_path(test::isac(), Arm::right, from, c.approach, c.scene, c.target);
    });
    ways[0] = plan_tool_path(test::isac(), Arm::right, from, c.approach, c.scene, c.target);
    other.join();
    for (const auto& way : ways) {
      ASSERT_TRUE(way) << way.error();
      ASSERT_EQ(way->size(), alone->size()) << "round " << round;
      for (std::size_t i = 0; i < way->size(); ++i) EXPECT_EQ((*way)[i], (*alone)[i]);
    }
  }
}

TEST(GlobalPlanning, AGoalInsideAnObstacleHasNoWay) {
  Case c;
  const auto path = plan_tool_path(test::isac(), Arm::right, home_tool(Arm::right),
                                   c.scene.obstacles[0].centre(), c.scene, c.target);
  EXPECT_FALSE(path);
  EXPECT_NE(path.error().find("right arm"), std::string::npos);
}

TEST(GlobalPlanning, AZeroBudgetIsBadInput) {
  const Case c;
  GlobalPlanOptions o;
  o.time_budget = 0;
  EXPECT_THROW(plan_tool_path(test::isac(), Arm::right, home_tool(Arm::right), c.approach, c.scene,
                              c.target, o),
               InputError);
}

}  // namespace
}  // namespace cogil
