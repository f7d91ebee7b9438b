#include <benchmark/benchmark.h>

#include <random>

#include "memory/library.h"
#include "planning/behavior_graph.h"

namespace cogil {
namespace {

// A library of n behaviors: Table 4's, then random ones over the five feature values.
std::vector<Behavior> library_of(std::size_t n) {
  std::vector<Behavior> all;
  Behavior start, end;
  start.name = kStarting;
  end.name = kEnding;
  end.pre = Condition::terminal;
  all.push_back(start);
  for (const Behavior& b : table4_behaviors()) all.push_back(b);
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> value(0, 4);
  while (all.size() + 1 < n) {
    Behavior b;
    b.name = "behavior " + std::to_string(all.size());
    b.pre = static_cast<Condition>(value(rng));
    b.post = static_cast<Condition>(value(rng));
    all.push_back(b);
  }
  all.push_back(end);
  return all;
}

void BM_GraphBuild(benchmark::State& state) {
  const auto behaviors = library_of(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    BehaviorGraph graph(behaviors);
    benchmark::DoNotOptimize(graph);
  }
}
BENCHMARK(BM_GraphBuild)->Arg(10)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void BM_SequenceQuery(benchmark::State& state) {
  const BehaviorGraph graph(library_of(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) {
    auto result = find_sequence(graph, "yo-yo motion");
    benchmark::DoNotOptimize(result);
  }
}
BENCHMARK(BM_SequenceQuery)->Arg(10)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace cogil
