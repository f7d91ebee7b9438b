#include "primitives/generation_method.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "primitives/gripper.h"

namespace cogil {
namespace {

using M = GenerationMethod;

TEST(GenerationMethod, Table5AsPrinted) {
  EXPECT_EQ(method_for(0, 1), M::attractor);
  EXPECT_EQ(method_for(0, 2), M::potential_field);
  EXPECT_EQ(method_for(0, 3), M::close_gripper);
  EXPECT_EQ(method_for(0, 4), M::open_gripper);
  EXPECT_EQ(method_for(1, 1), M::dmp);
  EXPECT_EQ(method_for(1, 2), M::potential_field_dmp);
  EXPECT_EQ(method_for(1, 3), M::close_gripper);
  // Experiment 2's yo-yo motion {3, 1, 3}: the object is in hand already, the motion is a DMP.
  EXPECT_EQ(method_for(1, 3, false, true), M::dmp);
  EXPECT_EQ(method_for(1, 3, true, true), M::potential_field_dmp);
  EXPECT_EQ(method_for(0, 3, false, true), M::attractor);
  EXPECT_EQ(method_for(1, 4, false, true), M::open_gripper);
  EXPECT_EQ(method_for(1, 4), M::open_gripper);
  for (int post = 0; post <= 4; ++post) {
    EXPECT_EQ(method_for(2, post), M::reproduction);
    EXPECT_EQ(method_for(2, post, true), M::reproduction);
  }
}

TEST(GenerationMethod, ObstaclesSelectThePotentialFieldRows) {
  EXPECT_EQ(method_for(0, 1, true), M::potential_field);
  EXPECT_EQ(method_for(1, 1, true), M::potential_field_dmp);
  EXPECT_EQ(method_for(0, 3, true), M::close_gripper);
  EXPECT_EQ(method_for(3, 1), M::potential_field);
}

TEST(GenerationMethod, RowsOutsideTable5) {
  EXPECT_EQ(method_for(0, 0), M::attractor);
  EXPECT_EQ(method_for(1, 0), M::rhythmic_dmp);
  EXPECT_THROW(method_for(4, 1), InputError);
  EXPECT_THROW(method_for(0, 5), InputError);
  EXPECT_THROW(method_for(-1, 1), InputError);
}

TEST(GenerationMethod, NamesRoundTrip) {
  for (M m : {M::attractor, M::potential_field, M::close_gripper, M::open_gripper, M::dmp,
              M::potential_field_dmp, M::reproduction, M::rhythmic_dmp})
    EXPECT_EQ(generation_method_from_string(to_string(m)), m);
  EXPECT_FALSE(generation_method_from_string("rrt"));
}

TEST(Gripper, HoldsPositionAndRamps) {
  const Vec3 p(10, 20, 30);
  const Trajectory close = gripper_motion(p, true, 0.5);
  EXPECT_NO_THROW(close.validate());
  EXPECT_EQ(close.gripper.front(), 0.0);
  EXPECT_EQ(close.gripper.back(), 1.0);
  EXPECT_NEAR(close.duration(), 0.5, 1e-12);
  EXPECT_EQ(close.path_length(), 0.0);
  for (std::size_t i = 1; i < close.size(); ++i) EXPECT_GE(close.gripper[i], close.gripper[i - 1]);
  const Trajectory open = gripper_motion(p, false);
  EXPECT_EQ(open.gripper.front(), 1.0);
  EXPECT_EQ(open.gripper.back(), 0.0);
  EXPECT_EQ(open.points.back(), p);
}

}  // namespace
}  // namespace cogil
