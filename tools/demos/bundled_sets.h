// tools/demos: the synthetic demonstration sets bundled in data/demos/ (a developer tool, not
// part of the production libraries: the program reads the sets from data/demos/).
#pragma once

#include <cstdint>
#include <vector>

#include "learning/demo_sets.h"

namespace cogil {

inline constexpr std::uint64_t kBundledSeed = 2013;

// Exp 1A reaching (16: two locations, both arms, two styles, two starts each), Exp 1A pushing
// left and right (8 each), Table 25-26 physical coaching (4 each), grasping, releasing and
// lifting (5 each), Exp 2 yo-yo playing sequences at five locations, and one cyclic
// demonstration of five yo-yo motions (Figs 95-96).
std::vector<DemoSet> bundled_demo_sets(std::uint64_t seed = kBundledSeed);

}  // namespace cogil
