// Counts every heap allocation of the test program to check that integration steps allocate
// nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "primitives/potential_field.h"
#include "test_demos.h"

namespace {
std::atomic<long> g_allocations{0};

void* counted(std::size_t size, std::size_t alignment) {
  ++g_allocations;
  void* p = alignment > alignof(std::max_align_t)
                ? std::aligned_alloc(alignment, (size + alignment - 1) / alignment * alignment)
                : std::malloc(size ? size : 1);
  if (!p) throw std::bad_alloc();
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

TEST(NoAllocation, GuardCountsAllocations) {
  const long before = g_allocations;
  auto* p = new std::vector<int>(10);
  delete p;
  EXPECT_GE(g_allocations - before, 2);
}

TEST(NoAllocation, DmpStepNeverAllocates) {
  const Dmp dmp = learn_dmp(testing::reach_demo());
  const BoxObstacle box{position_at(testing::reach_demo(), 1.0), {8, 8, 8}};
  const ImpedanceField field;
  DmpIntegrator integrator(dmp, dmp.start, dmp.goal + Vec3(1, 2, 3), dmp.tau, 0.01);
  const long before = g_allocations;
  for (int k = 0; k < 100; ++k) integrator.step();
  for (int k = 0; k < 100; ++k) {  // the potential-field DMP's step, eq 73
    const Vec3 shift =
        goal_impedance(field, {&box, 1}, integrator.position(), integrator.velocity(), dmp.goal);
    integrator.step(dmp.goal + shift);
  }
  EXPECT_EQ(g_allocations - before, 0);
  EXPECT_TRUE(integrator.position().allFinite());
}

TEST(NoAllocation, LwrEvaluationNeverAllocates) {
  const Dmp dmp = learn_dmp(testing::reach_demo());
  const long before = g_allocations;
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < 100; ++k) sum += dmp.forcing(k / 100.0);
  EXPECT_EQ(g_allocations - before, 0);
  EXPECT_TRUE(sum.allFinite());
}

}  // namespace
}  // namespace cogil
