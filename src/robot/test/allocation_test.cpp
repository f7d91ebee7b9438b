// Forward and inverse kinematics never touch the heap: the whole program's operator new counts.
#include <gtest/gtest.h>

#include "core/test/heap_counter.h"

#include <cstdlib>

#include "robot_test_util.h"

namespace cogil {
namespace {

TEST(Allocation, KinematicsDoesNotAllocate) {
  const RobotModel& model = test::isac();  // loading allocates; the calls below must not
  std::mt19937 rng(5);
  const JointVector q = test::random_configuration(model, Arm::right, rng);
  const JointVector home = model.arm(Arm::left).home;
  KinematicsWorkspace ws;
  double sink = 0;

  const long before = test::heap_allocations();
  forward_kinematics(model, Arm::right, q, ws);
  sink += ws.tool_position.x();
  sink += tool_jacobian(model, Arm::right, q, ws)(0, 0);
  const IkResult reached = inverse_kinematics(model, Arm::left, {Vec3(40, 40, -40)}, home, ws);
  const IkResult missed = inverse_kinematics(model, Arm::left, {Vec3(40, 105, -40)}, home, ws);
  const long after = test::heap_allocations();

  EXPECT_TRUE(reached.success);
  EXPECT_FALSE(missed.success);
  EXPECT_EQ(after - before, 0) << "heap allocations in forward/inverse kinematics" << sink;
}

TEST(Allocation, CounterSeesAllocations) {
  const long before = test::heap_allocations();
  void* p = ::operator new(64);  // a direct call cannot be elided, unlike a new-expression
  ::operator delete(p);
  EXPECT_EQ(test::heap_allocations() - before, 1);
}

}  // namespace
}  // namespace cogil
