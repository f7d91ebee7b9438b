// planning: the behavior graph of Fig. 43 and the behavior sequence search of eq 65 (Dijkstra).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "memory/behavior.h"

namespace cogil {

// The matching rule of Fig. 43: behavior i may follow behavior j when j's post-result is i's
// pre-condition. A pre-condition of 0 ("unnecessary") accepts any predecessor.
inline bool accepts(Condition post_of_previous, Condition pre_of_next) {
  return pre_of_next == Condition::unnecessary || pre_of_next == post_of_previous;
}

// Nodes are the library's behaviors. Edges j -> i wherever accepts(post_j, pre_i), except into
// "starting", out of "ending" and self-loops; every behavior has an edge to "ending", which
// closes each sequence (eq 65). Built by indexing behaviors by feature value, not all pairs.
// What the graph keeps of a behavior: its name, its features and its cost (not its learned
// models, so that building the graph for a command copies no trajectories).
struct GraphNode {
  std::string name;
  Condition pre = Condition::unnecessary;
  InternalConstraint internal = InternalConstraint::unnecessary;
  Condition post = Condition::unnecessary;
  double cost = 1.0;
};

class BehaviorGraph {
 public:
  explicit BehaviorGraph(const std::vector<Behavior>& behaviors);

  const std::vector<GraphNode>& nodes() const { return nodes_; }
  std::optional<std::size_t> index_of(const std::string& name) const;
  std::size_t starting() const { return starting_; }
  std::size_t ending() const { return ending_; }

  bool has_edge(std::size_t from, std::size_t to) const;
  std::vector<std::size_t> successors(std::size_t from) const;
  std::vector<std::pair<std::size_t, std::size_t>> edges() const;

  // The distinct feature values of the graph's states: "starting"'s post-result and every other
  // behavior's pre-condition and post-result, ascending.
  const std::vector<Condition>& values() const { return values_; }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  std::size_t slot(Condition value) const;  // its index in values(), or npos
  // The cheapest behavior from values()[pre] to values()[post] (the first of equal costs), or
  // npos: the condensed graph Dijkstra runs on.
  std::size_t cheapest(std::size_t pre, std::size_t post) const {
    return cheapest_[pre * values_.size() + post];
  }

 private:
  std::vector<GraphNode> nodes_;
  std::vector<std::size_t> by_name_;  // node indices in the order of their names
  std::vector<Condition> values_;
  // The behaviors a sequence may enter, grouped by their pre-condition's slot (library order
  // within a group): group k is entering_[entering_begin_[k] .. entering_begin_[k + 1]).
  std::vector<std::size_t> entering_;
  std::vector<std::size_t> entering_begin_;
  std::vector<std::size_t> cheapest_;  // values_.size()^2, row by pre-condition
  std::size_t starting_ = 0;
  std::size_t ending_ = 0;
};

struct SequenceResult {
  std::vector<std::string> sequence;  // "starting", ..., the goal, "ending"; empty when none
  std::vector<std::string> missing;   // behaviors that must be taught first
  std::string reason;                 // why there is no sequence
  double cost = 0;                    // sum of the costs of the behaviors entered
};

// Dijkstra's shortest path from "starting" to `goal`, "ending" appended (eq 65). Runs on the
// condensed graph whose states are post-result values, so a query costs O(V^2) in the number of
// distinct feature values, whatever the number of behaviors.
SequenceResult find_sequence(const BehaviorGraph& graph, const std::string& goal);

}  // namespace cogil
