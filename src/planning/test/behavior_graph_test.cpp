#include <gtest/gtest.h>

#include <deque>
#include <limits>
#include <random>

#include "memory/library.h"
#include "planning/behavior_graph.h"

namespace cogil {
namespace {

Behavior make(const std::string& name, int pre, int post, double cost = 1) {
  Behavior b;
  b.name = name;
  b.pre = static_cast<Condition>(pre);  // any value: the graph does not read its meaning
  b.post = static_cast<Condition>(post);
  b.cost = cost;
  return b;
}

std::vector<Behavior> with_terminals(std::vector<Behavior> behaviors) {
  Behavior start = make(kStarting, 0, 0), end = make(kEnding, 999, 0);
  behaviors.insert(behaviors.begin(), start);
  behaviors.push_back(end);
  return behaviors;
}

std::vector<Behavior> random_library(std::mt19937& rng, int n, int values, bool weighted) {
  std::uniform_int_distribution<int> value(0, values);
  std::uniform_real_distribution<double> cost(0.5, 3.0);
  std::vector<Behavior> behaviors;
  for (int i = 0; i < n; ++i)
    behaviors.push_back(
        make("b" + std::to_string(i), value(rng), value(rng), weighted ? cost(rng) : 1.0));
  return with_terminals(behaviors);
}

// Shortest cost from "starting" to every node on the explicit graph (Bellman-Ford: brute force).
std::vector<double> brute_force_costs(const BehaviorGraph& g) {
  const auto n = g.nodes().size();
  std::vector<double> d(n, std::numeric_limits<double>::infinity());
  d[g.starting()] = 0;
  const auto edges = g.edges();
  for (std::size_t round = 0; round < n; ++round)
    for (auto [j, i] : edges)
      if (i != g.ending()) d[i] = std::min(d[i], d[j] + g.nodes()[i].cost);
  return d;
}

// Hop counts by breadth-first search on the explicit all-pairs graph.
std::vector<int> bfs_hops(const BehaviorGraph& g) {
  const auto n = g.nodes().size();
  std::vector<int> hops(n, -1);
  hops[g.starting()] = 0;
  std::deque<std::size_t> queue = {g.starting()};
  while (!queue.empty()) {
    const auto j = queue.front();
    queue.pop_front();
    for (std::size_t i = 0; i < n; ++i)
      if (hops[i] < 0 && i != g.ending() && g.has_edge(j, i)) {
        hops[i] = hops[j] + 1;
        queue.push_back(i);
      }
  }
  return hops;
}

void expect_valid_path(const BehaviorGraph& g, const SequenceResult& r, const std::string& goal) {
  ASSERT_GE(r.sequence.size(), 3u);
  EXPECT_EQ(r.sequence.front(), kStarting);
  EXPECT_EQ(r.sequence[r.sequence.size() - 2], goal);
  EXPECT_EQ(r.sequence.back(), kEnding);
  for (std::size_t k = 0; k + 1 < r.sequence.size(); ++k)
    EXPECT_TRUE(g.has_edge(*g.index_of(r.sequence[k]), *g.index_of(r.sequence[k + 1])))
        << r.sequence[k] << " -> " << r.sequence[k + 1];
}

TEST(BehaviorGraph, EveryEdgeObeysTheMatchingRuleAndNoMatchingPairLacksOne) {
  std::mt19937 rng(7);
  const BehaviorGraph g(random_library(rng, 40, 4, false));
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (auto e : g.edges()) EXPECT_TRUE(edges.insert(e).second) << "duplicate edge";
  const auto& nodes = g.nodes();
  for (std::size_t j = 0; j < nodes.size(); ++j)
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      bool expected = j != i && j != g.ending() && i != g.starting() &&
                      (i == g.ending() || accepts(nodes[j].post, nodes[i].pre));
      EXPECT_EQ(edges.count({j, i}) == 1, expected) << nodes[j].name << " -> " << nodes[i].name;
    }
}

TEST(BehaviorGraph, Table4Sequences) {
  const BehaviorGraph g(with_terminals(table4_behaviors()));
  EXPECT_EQ(find_sequence(g, "pushing right").sequence,
            (std::vector<std::string>{"starting", "reaching", "pushing right", "ending"}));
  EXPECT_EQ(
      find_sequence(g, "yo-yo motion").sequence,
      (std::vector<std::string>{"starting", "reaching", "grasping", "yo-yo motion", "ending"}));
  EXPECT_EQ(find_sequence(g, "releasing").sequence,
            (std::vector<std::string>{"starting", "reaching", "grasping", "releasing", "ending"}));
  EXPECT_EQ(find_sequence(g, "reaching").sequence,
            (std::vector<std::string>{"starting", "reaching", "ending"}));
}

TEST(BehaviorGraph, MissingBehaviorMustBeTaught) {
  const BehaviorGraph g(with_terminals({make("reaching", 0, 1)}));
  const auto r = find_sequence(g, "pushing right");
  EXPECT_TRUE(r.sequence.empty());
  EXPECT_EQ(r.missing, (std::vector<std::string>{"pushing right"}));
}

TEST(BehaviorGraph, NoPathNamesThePreConditionNothingProvides) {
  // yo-yo motion needs "object in hand" (3); releasing needs it too, and nothing grasps.
  const BehaviorGraph g(
      with_terminals({make("reaching", 0, 1), make("yo-yo motion", 3, 0), make("juggling", 5, 3)}));
  const auto r = find_sequence(g, "yo-yo motion");
  EXPECT_TRUE(r.sequence.empty());
  EXPECT_TRUE(r.missing.empty());
  EXPECT_NE(r.reason.find("pre-condition 5"), std::string::npos) << r.reason;
}

TEST(BehaviorGraph, DijkstraAgreesWithBreadthFirstSearch) {
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    const int n = 3 + static_cast<int>(seed % 25);
    const BehaviorGraph g(random_library(rng, n, 2 + static_cast<int>(seed % 5), false));
    const auto hops = bfs_hops(g);
    for (std::size_t i = 0; i < g.nodes().size(); ++i) {
      if (i == g.starting() || i == g.ending()) continue;
      const auto& name = g.nodes()[i].name;
      const auto r = find_sequence(g, name);
      if (hops[i] < 0) {
        EXPECT_TRUE(r.sequence.empty()) << "seed " << seed << " " << name;
        EXPECT_FALSE(r.reason.empty());
        continue;
      }
      expect_valid_path(g, r, name);
      EXPECT_EQ(static_cast<int>(r.sequence.size()) - 2, hops[i]) << "seed " << seed << " " << name;
    }
  }
}

TEST(BehaviorGraph, WeightedDijkstraAgreesWithBruteForce) {
  for (unsigned seed = 100; seed < 140; ++seed) {
    std::mt19937 rng(seed);
    const BehaviorGraph g(random_library(rng, 20, 4, true));
    const auto costs = brute_force_costs(g);
    for (std::size_t i = 0; i < g.nodes().size(); ++i) {
      if (i == g.starting() || i == g.ending()) continue;
      const auto r = find_sequence(g, g.nodes()[i].name);
      if (std::isinf(costs[i])) {
        EXPECT_TRUE(r.sequence.empty());
        continue;
      }
      expect_valid_path(g, r, g.nodes()[i].name);
      EXPECT_NEAR(r.cost, costs[i], 1e-9) << "seed " << seed;
      double sum = 0;
      for (std::size_t k = 1; k + 1 < r.sequence.size(); ++k)
        sum += g.nodes()[*g.index_of(r.sequence[k])].cost;
      EXPECT_NEAR(sum, r.cost, 1e-9);
    }
  }
}

// index_of finds every behavior by its name (of two with one name, the later), and no other name;
// the nodes keep the library's order, names, features and costs.
TEST(BehaviorGraphTest, IndexOfFindsEveryNameAndTheLaterOfTwo) {
  std::mt19937 rng(7);
  std::vector<Behavior> behaviors = random_library(rng, 300, 4, true);
  behaviors.insert(behaviors.end() - 1, make("b17", 2, 3, 0.7));  // a second "b17"
  const BehaviorGraph g(behaviors);
  ASSERT_EQ(g.nodes().size(), behaviors.size());
  for (std::size_t i = 0; i < behaviors.size(); ++i) {
    EXPECT_EQ(g.nodes()[i].name, behaviors[i].name);
    EXPECT_EQ(g.nodes()[i].pre, behaviors[i].pre);
    EXPECT_EQ(g.nodes()[i].post, behaviors[i].post);
    EXPECT_EQ(g.nodes()[i].cost, behaviors[i].cost);
    const auto found = g.index_of(behaviors[i].name);
    ASSERT_TRUE(found.has_value()) << behaviors[i].name;
    EXPECT_EQ(g.nodes()[*found].name, behaviors[i].name);
  }
  EXPECT_EQ(g.index_of("b17"), behaviors.size() - 2);
  for (const char* unknown : {"", "b", "b300", "zzz", "b17 "}) EXPECT_FALSE(g.index_of(unknown));
}

}  // namespace
}  // namespace cogil
