// Counts every heap allocation of the test program to check that integration steps allocate
// nothing.
#include <gtest/gtest.h>

#include "core/test/heap_counter.h"

#include <cstdlib>

#include "primitives/potential_field.h"
#include "test_demos.h"

namespace cogil {
namespace {

TEST(NoAllocation, GuardCountsAllocations) {
  const long before = test::heap_allocations();
  static std::vector<int>* volatile escaped;  // a pair the optimizer may not elide
  escaped = new std::vector<int>(10);
  delete escaped;
  EXPECT_GE(test::heap_allocations() - before, 2);
}

TEST(NoAllocation, DmpStepNeverAllocates) {
  const Dmp dmp = learn_dmp(testing::reach_demo());
  const BoxObstacle box{position_at(testing::reach_demo(), 1.0), {8, 8, 8}};
  const ImpedanceField field;
  DmpIntegrator integrator(dmp, dmp.start, dmp.goal + Vec3(1, 2, 3), dmp.tau, 0.01);
  const long before = test::heap_allocations();
  for (int k = 0; k < 100; ++k) integrator.step();
  for (int k = 0; k < 100; ++k) {  // the potential-field DMP's step, eq 73
    const Vec3 shift =
        goal_impedance(field, {&box, 1}, integrator.position(), integrator.velocity(), dmp.goal);
    integrator.step(dmp.goal + shift);
  }
  EXPECT_EQ(test::heap_allocations() - before, 0);
  EXPECT_TRUE(integrator.position().allFinite());
}

// A rollout allocates its trajectory's three lists and nothing else, for a kept DMP toward a new
// goal and for the attractor, which keeps nothing.
TEST(NoAllocation, ARolloutAllocatesItsTrajectory) {
  const Dmp dmp = learn_dmp(testing::reach_demo());
  RolloutSpec spec = demonstrated_spec(dmp);
  rollout(dmp, spec);  // keeps its responses
  spec.goal += Vec3(1, 2, 3);
  long before = test::heap_allocations();
  const Trajectory kept = rollout(dmp, spec);
  EXPECT_EQ(test::heap_allocations() - before, 3);
  const Dmp spring = attractor({}, 0.7);
  before = test::heap_allocations();
  const Trajectory plain = rollout(spring, spec);
  EXPECT_EQ(test::heap_allocations() - before, 3);
  EXPECT_EQ(kept.size(), plain.size());
}

TEST(NoAllocation, LwrEvaluationNeverAllocates) {
  const Dmp dmp = learn_dmp(testing::reach_demo());
  const long before = test::heap_allocations();
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < 100; ++k) sum += dmp.forcing(k / 100.0);
  EXPECT_EQ(test::heap_allocations() - before, 0);
  EXPECT_TRUE(sum.allFinite());
}

}  // namespace
}  // namespace cogil
