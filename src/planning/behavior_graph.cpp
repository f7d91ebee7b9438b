#include "planning/behavior_graph.h"

#include <algorithm>
#include <limits>
#include <queue>
#include <set>
#include <stdexcept>

namespace cogil {

BehaviorGraph::BehaviorGraph(const std::vector<Behavior>& behaviors) {
  nodes_.reserve(behaviors.size());
  for (const Behavior& b : behaviors) nodes_.push_back({b.name, b.pre, b.internal, b.post, b.cost});
  by_name_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) by_name_[i] = i;
  std::stable_sort(by_name_.begin(), by_name_.end(),
                   [&](std::size_t x, std::size_t y) { return nodes_[x].name < nodes_[y].name; });
  bool has_start = false, has_end = false;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const GraphNode& b = nodes_[i];
    if (b.name == kStarting) {
      starting_ = i;
      has_start = true;
      continue;
    }
    if (b.name == kEnding) {
      ending_ = i;
      has_end = true;
      continue;
    }
    by_pre_[b.pre].push_back(i);
    auto [it, inserted] = cheapest_.try_emplace({b.pre, b.post}, i);
    if (!inserted && b.cost < nodes_[it->second].cost) it->second = i;
  }
  if (!has_start || !has_end)
    throw std::invalid_argument("a behavior graph needs the 'starting' and 'ending' behaviors");
}

std::optional<std::size_t> BehaviorGraph::index_of(const std::string& name) const {
  // Of equal names, the last behavior (stable_sort keeps them in the library's order).
  const auto it =
      std::upper_bound(by_name_.begin(), by_name_.end(), name,
                       [&](const std::string& n, std::size_t i) { return n < nodes_[i].name; });
  if (it == by_name_.begin() || nodes_[*(it - 1)].name != name) return std::nullopt;
  return *(it - 1);
}

bool BehaviorGraph::has_edge(std::size_t from, std::size_t to) const {
  if (from == to || from == ending_ || to == starting_) return false;
  if (to == ending_) return true;
  return accepts(nodes_[from].post, nodes_[to].pre);
}

std::vector<std::size_t> BehaviorGraph::successors(std::size_t from) const {
  std::vector<std::size_t> out;
  if (from == ending_) return out;
  auto add = [&](Condition pre) {
    const auto it = by_pre_.find(pre);
    if (it == by_pre_.end()) return;
    for (std::size_t i : it->second)
      if (i != from) out.push_back(i);
  };
  add(Condition::unnecessary);
  if (nodes_[from].post != Condition::unnecessary) add(nodes_[from].post);
  out.push_back(ending_);
  return out;
}

std::vector<std::pair<std::size_t, std::size_t>> BehaviorGraph::edges() const {
  std::vector<std::pair<std::size_t, std::size_t>> all;
  for (std::size_t j = 0; j < nodes_.size(); ++j)
    for (std::size_t i : successors(j)) all.emplace_back(j, i);
  return all;
}

namespace {

// A pre-condition that nothing reachable provides, found by walking back from `value`.
std::optional<Condition> unprovided(const BehaviorGraph& graph, Condition value,
                                    const std::set<Condition>& reached,
                                    std::set<Condition>& visited) {
  if (!visited.insert(value).second) return std::nullopt;
  bool provided = false;
  for (const auto& [pre_post, index] : graph.cheapest()) {
    if (pre_post.second != value) continue;
    provided = true;
    const Condition pre = pre_post.first;
    if (pre == Condition::unnecessary || reached.count(pre)) continue;
    if (auto deeper = unprovided(graph, pre, reached, visited)) return deeper;
  }
  if (!provided) return value;
  return std::nullopt;
}

}  // namespace

SequenceResult find_sequence(const BehaviorGraph& graph, const std::string& goal) {
  SequenceResult result;
  const auto goal_index = graph.index_of(goal);
  if (!goal_index) {
    result.missing = {goal};
    result.reason = "the behavior '" + goal + "' is not in the library: it must be taught";
    return result;
  }
  const std::vector<GraphNode>& nodes = graph.nodes();
  if (*goal_index == graph.starting() || *goal_index == graph.ending()) {
    result.reason = "'" + goal + "' begins or ends every sequence and cannot be its goal";
    return result;
  }
  const GraphNode& target = nodes[*goal_index];

  // Dijkstra over post-result values: state v means "the last behavior provided v".
  struct Arrival {
    double cost = std::numeric_limits<double>::infinity();
    std::optional<Condition> from;  // previous state, none at the start
    std::size_t through = 0;        // the behavior entered to get here
  };
  std::map<Condition, Arrival> best;
  using Item = std::pair<double, Condition>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const Condition start = nodes[graph.starting()].post;
  best[start].cost = 0;
  open.push({0, start});
  std::set<Condition> done;
  std::optional<Condition> last;
  while (!open.empty()) {
    const auto [cost, state] = open.top();
    open.pop();
    if (!done.insert(state).second) continue;
    if (accepts(state, target.pre)) {
      last = state;
      break;
    }
    for (const auto& [pre_post, index] : graph.cheapest()) {
      if (!accepts(state, pre_post.first)) continue;
      const Condition next = pre_post.second;
      const double c = cost + nodes[index].cost;
      Arrival& a = best[next];
      if (c < a.cost) {
        a = {c, state, index};
        open.push({c, next});
      }
    }
  }
  if (!last) {
    std::set<Condition> visited;
    const auto value = unprovided(graph, target.pre, done, visited).value_or(target.pre);
    result.reason = "no behavior provides pre-condition " + std::to_string(to_int(value)) + " (" +
                    describe(value) + ") on the way to '" + goal + "'";
    return result;
  }
  std::vector<std::string> reversed = {kEnding, goal};
  for (Condition s = *last; best[s].from; s = *best[s].from)
    reversed.push_back(nodes[best[s].through].name);
  reversed.push_back(kStarting);
  result.sequence.assign(reversed.rbegin(), reversed.rend());
  result.cost = best[*last].cost + target.cost;
  return result;
}

}  // namespace cogil
