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

// Writes DIR/<set>/NN.json (CONTRACT.md's demonstration format) and DIR/index.json, which lists
// every set with its behavior, note, expected features and files.
void write_demo_sets(const std::vector<DemoSet>& sets, const std::string& directory);

// Reads the sets back through DIR/index.json (validated like any demonstration file).
std::vector<DemoSet> read_demo_sets(const std::string& directory);

}  // namespace cogil
