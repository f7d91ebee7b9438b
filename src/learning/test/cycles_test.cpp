#include "learning/cycles.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "learning/features.h"
#include "learning/test/hand_made.h"

namespace cogil {
namespace {

using test::HandMade;

const Box kHeldYoyo{"yo-yo", Vec3(40, -25, -18), Vec3(6, 4, 6), ""};

TEST(Cycles, FiveThrowsMakeFiveCycles) {
  HandMade h(kHeldYoyo.centre(), 0.3, 4, 1);
  h.hold(0.3);
  const double depths[] = {20, 23, 18, 21, 19}, periods[] = {0.9, 1.0, 0.85, 0.95, 0.9};
  for (int i = 0; i < 5; ++i) h.throw_down(depths[i], periods[i]).hold(0.05 * i);
  const Demonstration d = h.hold(0.3).done(kHeldYoyo);
  const std::vector<Cycle> cycles = split_cycles(d).value();
  ASSERT_EQ(cycles.size(), 5u);
  double expected_start = 0.3;
  for (int i = 0; i < 5; ++i) {
    const Cycle& c = cycles[static_cast<std::size_t>(i)];
    // Each cycle runs from one top to the next (the hold before a throw blurs its start).
    EXPECT_NEAR(d.samples[c.end].t, expected_start + periods[i], 0.2) << i;
    expected_start += periods[i] + 0.05 * i;
    // Fig 96: normalized in time (fixed count) and amplitude (peak-to-peak 1 on the main axis).
    EXPECT_EQ(c.normalized.cols(), static_cast<Eigen::Index>(cycles::kCycleSamples));
    EXPECT_NEAR(-c.normalized.row(2).minCoeff(), 1.0, 0.1) << i;
    EXPECT_EQ(c.demonstration.samples.front().t, d.samples[c.begin].t);
  }
  const Eigen::Matrix3Xd mean = mean_cycle(cycles);
  for (const Cycle& c : cycles) EXPECT_LT((c.normalized - mean).cwiseAbs().maxCoeff(), 0.25);
  // Generalized together (Fig 97): similar dynamics, the yo-yo in hand before and after.
  std::vector<Demonstration> demos;
  for (const Cycle& c : cycles) demos.push_back(c.demonstration);
  EXPECT_EQ(generalize(score(demos)), table1(3, 1, 3));
}

TEST(Cycles, AReachIsNotCyclic) {
  const Box box = test::table_box(42, -12);
  const Demonstration d = HandMade(Vec3(10, -40, -10)).move_to(Vec3(42, -12, -31), 1.5).done(box);
  EXPECT_FALSE(split_cycles(d));
}

}  // namespace
}  // namespace cogil
