#include "primitives/reproduction.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "test_demos.h"

namespace cogil {
namespace {

using testing::max_gap_normalised;
using testing::reach_demo;

TEST(Reproduction, GeneratesTheSameTrajectory) {
  const Trajectory demo = reach_demo();
  const Reproduction model = learn_reproduction(demo);
  const Trajectory out = reproduce(model, 0.01);
  EXPECT_NEAR(out.duration(), demo.duration(), 1e-12);
  EXPECT_LT(max_gap_normalised(out, demo), 0.05);
  EXPECT_LT((out.points.front() - demo.points.front()).norm(), 0.05);
  EXPECT_LT((out.points.back() - demo.points.back()).norm(), 0.05);
}

TEST(Reproduction, TranslatesToANewStart) {
  const Trajectory demo = reach_demo();
  const Reproduction model = learn_reproduction(demo);
  const Vec3 start(0, 10, -20);
  const Trajectory moved = reproduce(model, 0.01, start, 1.0);
  const Trajectory same = reproduce(model, 0.01);
  EXPECT_TRUE(moved.points.front().isApprox(start));
  const Vec3 shift = start - same.points.front();
  for (std::size_t i = 0; i < same.size(); ++i)
    EXPECT_LT((moved.points[i] - same.points[i] - shift).norm(), 1e-9);
  EXPECT_EQ(moved.gripper.back(), 1.0);
}

TEST(Reproduction, AveragesDemonstrationsInNormalisedTime) {
  Trajectory slow = reach_demo({40, -30, 0}, {60, 10, 20}, 2.5);
  Trajectory fast = reach_demo({40, -30, 2}, {60, 10, 22}, 1.5);
  const std::vector<Trajectory> demos = {slow, fast};
  const Reproduction model = learn_reproduction(demos);
  EXPECT_NEAR(model.duration, 2.0, 1e-12);
  const Trajectory middle = reach_demo({40, -30, 1}, {60, 10, 21}, 2.0);
  EXPECT_LT(max_gap_normalised(reproduce(model), middle), 0.05);
}

TEST(Reproduction, RejectsBadInput) {
  EXPECT_THROW(learn_reproduction(std::vector<Trajectory>{}), InputError);
  Trajectory one;
  one.push_back(0, Vec3::Zero(), 0);
  EXPECT_THROW(learn_reproduction(one), InputError);
  EXPECT_THROW(reproduce(learn_reproduction(reach_demo()), 0.0), InputError);
}

}  // namespace
}  // namespace cogil
