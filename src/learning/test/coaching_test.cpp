#include "learning/coaching.h"

#include <gtest/gtest.h>

#include "core/error.h"

namespace cogil {
namespace {

// Experiment 1B: a box at {56, 10, -46}, pushed on its right side (y - 9) at points around the
// middle and the bottom (successes) and at the top and the edges (failures).
const Box kBox{"box", Vec3(56, 10, -46), Vec3(18, 18, 24), "yellow"};

TEST(Coaching, GaussianOfTheSuccessfulPoints) {
  const double y = 10 - 9;
  const std::vector<PushAttempt> attempts = {{Vec3(55, y, -40), true},  {Vec3(57, y, -38), true},
                                             {Vec3(56, y, -42), true},  {Vec3(58, y, -40), true},
                                             {Vec3(56, y, -25), false}, {Vec3(48, y, -40), false},
                                             {Vec3(64, y, -30), false}};
  const PushPointModel m = fit_push_points(attempts, kBox).value();
  EXPECT_EQ(m.successes, 4u);
  EXPECT_EQ(m.failures, 3u);
  EXPECT_TRUE(m.mean.isApprox(Vec3(56.5, y, -40)));
  // Sample covariance (n - 1): x deviations -1.5, .5, -.5, 1.5; z deviations 0, 2, -2, 0.
  Eigen::Matrix3d expected = Eigen::Matrix3d::Zero();
  expected(0, 0) = (2.25 + 0.25 + 0.25 + 2.25) / 3;
  expected(2, 2) = (0 + 4 + 4 + 0) / 3.0;
  expected(0, 2) = expected(2, 0) = (0 + 1 + 1 + 0) / 3.0;
  EXPECT_TRUE(m.covariance.isApprox(expected, 1e-12)) << m.covariance;
  // Relative to the centre {56, 10, -34}: 0.5 forward, on the right face, 6 cm below the centre.
  EXPECT_TRUE(m.offset.isApprox(Vec3(0.5, -9, -6)));
  const Box moved{"box", Vec3(40, -40, -46), kBox.size, ""};
  EXPECT_TRUE(m.push_point(moved).isApprox(Vec3(40.5, -49, -40)));
}

TEST(Coaching, TooFewSuccessesIsAnInputError) {
  EXPECT_FALSE(fit_push_points({{Vec3(1, 2, 3), true}, {Vec3(1, 2, 4), false}}, kBox));
}

}  // namespace
}  // namespace cogil
