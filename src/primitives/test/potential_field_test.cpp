#include "primitives/potential_field.h"

#include <gtest/gtest.h>

#include <random>

#include "test_demos.h"

namespace cogil {
namespace {

using testing::reach_demo;

double min_clearance(const Trajectory& out, const BoxObstacle& box) {
  double d = 1e9;
  for (const Vec3& p : out.points) d = std::min(d, surface_distance(box, p));
  return d;
}

TEST(BoxGeometry, SurfaceDistanceAndSegments) {
  const BoxObstacle box{{0, 0, 0}, {4, 6, 8}};
  Vec3 n;
  EXPECT_NEAR(surface_distance(box, {5, 0, 0}, &n), 3.0, 1e-12);
  EXPECT_TRUE(n.isApprox(Vec3::UnitX()));
  EXPECT_NEAR(surface_distance(box, {3, 4, 0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(surface_distance(box, {0, 0, -3.5}, &n), -0.5, 1e-12);
  EXPECT_TRUE(n.isApprox(-Vec3::UnitZ()));
  EXPECT_TRUE(segment_hits(box, 0, {-10, 0, 0}, {10, 0, 0}));
  EXPECT_FALSE(segment_hits(box, 0, {-10, 4, 0}, {10, 4, 0}));
  EXPECT_TRUE(segment_hits(box, 1.5, {-10, 4, 0}, {10, 4, 0}));
  const Box table_box{"b", {1, 2, -46}, {4, 6, 8}, "blue"};
  EXPECT_TRUE(box_obstacle(table_box).centre.isApprox(Vec3(1, 2, -42)));
}

TEST(PotentialFieldDmp, KeepsClearanceFromABoxOnThePathAndReachesTheGoal) {
  const Trajectory demo = reach_demo();
  const Dmp dmp = learn_dmp(demo);
  const ImpedanceField field;
  const double margin = 2.0;  // cm
  // Boxes centred on the demonstrated path at several places along it, of several sizes.
  for (double s : {0.35, 0.5, 0.65}) {
    for (const Vec3& size : {Vec3(8, 8, 8), Vec3(12, 6, 16), Vec3(5, 14, 10)}) {
      const BoxObstacle box{position_at(demo, s * demo.duration()), size};
      ASSERT_LT(testing::max_gap_normalised(rollout(dmp, demonstrated_spec(dmp)), demo), 1.0);
      ASSERT_LT(min_clearance(demo, box), 0.0);  // the demonstration goes through it
      const Trajectory out = rollout_avoiding(dmp, demonstrated_spec(dmp), {&box, 1}, field);
      EXPECT_GT(min_clearance(out, box), margin) << "s " << s << " size " << size.transpose();
      EXPECT_LT((out.points.back() - dmp.goal).norm(), 0.5) << "s " << s;
    }
  }
}

TEST(PotentialFieldDmp, WithoutObstaclesItIsTheDmp) {
  const Dmp dmp = learn_dmp(reach_demo());
  RolloutSpec spec = demonstrated_spec(dmp);
  spec.duration = 2 * spec.tau;
  const BoxObstacle far{{-200, 0, 0}, {10, 10, 10}};
  const Trajectory plain = rollout(dmp, spec);
  const Trajectory avoiding = rollout_avoiding(dmp, spec, {&far, 1});
  ASSERT_EQ(plain.size(), avoiding.size());
  for (std::size_t i = 0; i < plain.size(); ++i)  // rollout() sums responses: equal within rounding
    EXPECT_LT((plain.points[i] - avoiding.points[i]).norm(), 1e-10) << i;
}

TEST(PotentialField, GoesAroundAHeadOnBoxAndReachesTheGoal) {
  RolloutSpec spec;
  spec.start = {30, -30, 0};
  spec.goal = {30, 30, 0};
  for (double tau : {0.6, 1.5}) {  // peak speeds of about 350 and 140 cm/s
    spec.tau = tau;
    spec.duration = 4 * tau;
    for (const Vec3& size : {Vec3(10, 10, 10), Vec3(20, 6, 8), Vec3(30, 4, 30)}) {
      const BoxObstacle box{{30, 0, 0}, size};
      const Trajectory out = potential_field(spec, {&box, 1});
      EXPECT_GT(min_clearance(out, box), 2.0) << "tau " << tau << " size " << size.transpose();
      EXPECT_LT((out.points.back() - spec.goal).norm(), 0.5) << "tau " << tau;
    }
  }
}

TEST(PotentialFieldDmp, RandomBoxesOnThePath) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> along(0.25, 0.75), side(4, 14), jitter(-2, 2);
  const Trajectory demo = reach_demo();
  const Dmp dmp = learn_dmp(demo);
  for (int trial = 0; trial < 30; ++trial) {
    const Vec3 centre = position_at(demo, along(rng) * demo.duration()) +
                        Vec3(jitter(rng), jitter(rng), jitter(rng));
    const BoxObstacle box{centre, Vec3(side(rng), side(rng), side(rng))};
    if (surface_distance(box, dmp.start) < 6 || surface_distance(box, dmp.goal) < 6) continue;
    const Trajectory out = rollout_avoiding(dmp, demonstrated_spec(dmp), {&box, 1});
    EXPECT_GT(min_clearance(out, box), 2.0) << "trial " << trial;
    EXPECT_LT((out.points.back() - dmp.goal).norm(), 0.5) << "trial " << trial;
  }
}

TEST(PotentialField, GoalNextToTheBoxStaysReachable) {
  RolloutSpec spec;
  spec.start = {30, -30, 0};
  spec.goal = {30, 7, 0};  // 2 cm from the box face
  spec.tau = 0.6;
  spec.duration = 3.0;
  const BoxObstacle box{{30, 10, 0}, {10, 2, 10}};
  const Trajectory out = potential_field(spec, {&box, 1});
  EXPECT_LT((out.points.back() - spec.goal).norm(), 0.5);
  EXPECT_GT(min_clearance(out, box), 0.5);
}

}  // namespace
}  // namespace cogil
