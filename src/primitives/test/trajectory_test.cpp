#include "primitives/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "test_demos.h"

namespace cogil {
namespace {

TEST(Trajectory, DurationLengthAndInterpolation) {
  Trajectory t;
  t.push_back(1, {0, 0, 0}, 0);
  t.push_back(2, {3, 4, 0}, 1);
  t.push_back(4, {3, 4, 12}, 1);
  EXPECT_EQ(t.duration(), 3.0);
  EXPECT_EQ(t.path_length(), 17.0);
  EXPECT_TRUE(position_at(t, 1.5).isApprox(Vec3(1.5, 2, 0)));
  EXPECT_EQ(position_at(t, 10), Vec3(3, 4, 12));
  EXPECT_EQ(gripper_at(t, 1.5), 0.5);
  EXPECT_EQ(Trajectory{}.duration(), 0.0);
}

TEST(Trajectory, ResampleUniformly) {
  const Trajectory demo = testing::reach_demo();
  const Trajectory r = resample_uniform(demo, 11);
  ASSERT_EQ(r.size(), 11u);
  EXPECT_NEAR(r.times[5] - r.times[4], demo.duration() / 10, 1e-12);
  EXPECT_EQ(r.points.back(), demo.points.back());
  EXPECT_NEAR(resample_dt(demo, 0.05).times[1], 0.05, 1e-12);
  EXPECT_NEAR(r.path_length(), demo.path_length(), 0.05 * demo.path_length());
  EXPECT_THROW(resample_uniform(demo, 1), InputError);
}

TEST(Trajectory, ValidationNamesTheField) {
  Trajectory t;
  t.push_back(0, Vec3::Zero(), 0);
  t.push_back(0, Vec3::Zero(), 0);
  try {
    t.validate("demo");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("times[1]"), std::string::npos) << e.what();
  }
  t.times[1] = 1;
  t.gripper[1] = 2;
  EXPECT_THROW(t.validate(), InputError);
}

TEST(Trajectory, DifferentiatesExactlyForQuadratics) {
  std::vector<Vec3> v;
  for (int k = 0; k < 10; ++k) v.push_back(Vec3(k * k * 0.01, 2.0 * k * 0.1, 1));
  const auto d = differentiate(v, 0.1);
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(d[k].isApprox(Vec3(2 * k * 0.1, 2, 0), 1e-9)) << k;
}

}  // namespace
TEST(Trajectory, OscillationPeriodOfASineIsItsPeriod) {
  for (double period : {0.4, 0.9, 2.5}) {
    Trajectory t;
    for (int k = 0; k <= 400; ++k) {
      const double time = 4 * period * k / 400.0;
      t.push_back(time, Vec3(0, 0, 3 + 2 * std::sin(2 * M_PI * time / period + 0.3)), 0);
    }
    EXPECT_NEAR(oscillation_period(t), period, 1e-3 * period);
  }
  Trajectory still;
  still.push_back(0, Vec3::Zero(), 0);
  still.push_back(1, Vec3::Zero(), 0);
  EXPECT_EQ(oscillation_period(still), 0.0);
}

}  // namespace cogil
