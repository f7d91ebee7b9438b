// A per-via-point collision check allocates nothing on the heap.
#include <gtest/gtest.h>

#include "core/test/heap_counter.h"

#include <cstdlib>

#include "rehearsal/collision.h"

namespace cogil {
namespace {

TEST(RehearsalAllocation, CollisionCheckDoesNotAllocate) {
  const RobotModel model = read_robot_model(default_robot_urdf());
  Scene scene;
  scene.obstacles.push_back({"obstacle", Vec3(45, -20, -46), Vec3(5, 5, 20), "blue"});
  const Box target{"box", Vec3(40, -45, -46), Vec3(18, 18, 12), "yellow"};
  const RehearsalOptions options;
  CollisionChecker checker(model, Arm::right, scene, target, options);
  JointVector q = model.arm(Arm::right).home;
  CollisionReport report;
  int collisions = 0;
  const long before = test::heap_allocations();
  for (int i = 0; i < 200; ++i) {
    q[0] += 0.01;
    q[2] += 0.005;
    collisions += checker.check(q, i % 2 == 0, -Vec3::UnitY(), report) != Verdict::ok;
  }
  EXPECT_EQ(test::heap_allocations() - before, 0);
  (void)collisions;
}

}  // namespace
}  // namespace cogil
