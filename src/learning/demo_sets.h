// learning: the bundled demonstration sets of Chapter IV's experiments (data/demos/).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/types.h"
#include "learning/features.h"

namespace cogil {

struct DemoSet {
  std::string name;      // folder name under data/demos/
  std::string behavior;  // what the set teaches ("yo-yo playing" is a sequence to segment)
  std::string note;      // where it comes from in the dissertation
  Features expected;     // Table 27 / Chapter IV (for sequences: of the new segment)
  std::vector<Demonstration> demonstrations;
};

inline constexpr std::uint64_t kBundledSeed = 2013;

// Exp 1A reaching (16: two locations, both arms, two styles, two starts each), Exp 1A pushing
// left and right (8 each), Table 25-26 physical coaching (4 each), grasping, releasing and
// lifting (5 each), Exp 2 yo-yo playing sequences at five locations, and one cyclic
// demonstration of five yo-yo motions (Figs 95-96).
std::vector<DemoSet> bundled_demo_sets(std::uint64_t seed = kBundledSeed);

// Writes DIR/<set>/NN.json (CONTRACT.md's demonstration format) and DIR/index.json, which lists
// every set with its behavior, note, expected features and files.
void write_demo_sets(const std::vector<DemoSet>& sets, const std::string& directory);

// Reads the sets back through DIR/index.json (validated like any demonstration file).
std::vector<DemoSet> read_demo_sets(const std::string& directory);

}  // namespace cogil
