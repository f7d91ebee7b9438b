// A per-via-point collision check allocates nothing on the heap.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "rehearsal/collision.h"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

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
  const long before = allocations.load();
  for (int i = 0; i < 200; ++i) {
    q[0] += 0.01;
    q[2] += 0.005;
    collisions += checker.check(q, i % 2 == 0, -Vec3::UnitY(), report) != Verdict::ok;
  }
  EXPECT_EQ(allocations.load() - before, 0);
  (void)collisions;
}

}  // namespace
}  // namespace cogil
