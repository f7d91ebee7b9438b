// learning: splitting a cyclic demonstration into its cycles and normalizing them (Figs 95-96).
#pragma once

#include <vector>

#include "core/expected.h"
#include "core/types.h"

namespace cogil {

namespace cycles {
// A cycle starts and ends at a turning point on the side of the motion where the demonstration
// starts (a yo-yo player's hand at the top); the hand must pass beyond kBand of the range on
// both sides (hysteresis), so jitter near a turning point never splits a cycle.
inline constexpr double kBand = 0.3;
inline constexpr std::size_t kCycleSamples = 100;  // samples of a normalized cycle
}  // namespace cycles

struct Cycle {
  std::size_t begin = 0, end = 0;  // sample indices in the demonstration, both included
  Demonstration demonstration;     // the cycle as a demonstration (see extract())
  // Fig 96: kCycleSamples samples uniform in the cycle's time, start-subtracted and divided by
  // the cycle's amplitude (its peak-to-peak extent along the motion's principal axis).
  Eigen::Matrix3Xd normalized;
};

// Cycles along the principal axis of the hand positions (its main direction of motion). None,
// and why, when the demonstration has no repeated motion (fewer than two turning points).
Expected<std::vector<Cycle>> split_cycles(const Demonstration& cyclic);

// The mean of the normalized cycles (a generalized cycle to compare them with, Table 18).
Eigen::Matrix3Xd mean_cycle(const std::vector<Cycle>& cycles);

}  // namespace cogil
