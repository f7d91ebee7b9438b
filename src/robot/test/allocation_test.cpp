// Forward and inverse kinematics never touch the heap: the whole program's operator new counts.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "robot_test_util.h"

namespace {
std::atomic<long> g_allocations{0};

void* counted(std::size_t size, std::size_t align) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  void* p = align > alignof(std::max_align_t)
                ? std::aligned_alloc(align, (size + align - 1) / align * align)
                : std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}
}  // namespace

void* operator new(std::size_t size) {
  return counted(size, 0);
}
void* operator new[](std::size_t size) {
  return counted(size, 0);
}
void* operator new(std::size_t size, std::align_val_t a) {
  return counted(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace cogil {
namespace {

TEST(Allocation, KinematicsDoesNotAllocate) {
  const RobotModel& model = test::isac();  // loading allocates; the calls below must not
  std::mt19937 rng(5);
  const JointVector q = test::random_configuration(model, Arm::right, rng);
  const JointVector home = model.arm(Arm::left).home;
  KinematicsWorkspace ws;
  double sink = 0;

  const long before = g_allocations.load();
  forward_kinematics(model, Arm::right, q, ws);
  sink += ws.tool_position.x();
  sink += tool_jacobian(model, Arm::right, q, ws)(0, 0);
  const IkResult reached = inverse_kinematics(model, Arm::left, {Vec3(40, 40, -40)}, home, ws);
  const IkResult missed = inverse_kinematics(model, Arm::left, {Vec3(40, 105, -40)}, home, ws);
  const long after = g_allocations.load();

  EXPECT_TRUE(reached.success);
  EXPECT_FALSE(missed.success);
  EXPECT_EQ(after - before, 0) << "heap allocations in forward/inverse kinematics" << sink;
}

TEST(Allocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  void* p = ::operator new(64);  // a direct call cannot be elided, unlike a new-expression
  ::operator delete(p);
  EXPECT_EQ(g_allocations.load() - before, 1);
}

}  // namespace
}  // namespace cogil
