#include "planning/behavior_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace cogil {

BehaviorGraph::BehaviorGraph(const std::vector<Behavior>& behaviors) {
  nodes_.reserve(behaviors.size());
  for (const Behavior& b : behaviors) nodes_.push_back({b.name, b.pre, b.internal, b.post, b.cost});
  by_name_.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) by_name_[i] = i;
  std::stable_sort(by_name_.begin(), by_name_.end(),
                   [&](std::size_t x, std::size_t y) { return nodes_[x].name < nodes_[y].name; });
  // Each node's pre-condition slot; npos for "starting" and "ending", which no sequence enters.
  std::vector<std::size_t> pre_slot(nodes_.size(), 0);
  bool has_start = false, has_end = false;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].name == kStarting) {
      starting_ = i;
      has_start = true;
      pre_slot[i] = npos;
    } else if (nodes_[i].name == kEnding) {
      ending_ = i;
      has_end = true;
      pre_slot[i] = npos;
    }
  }
  if (!has_start || !has_end)
    throw std::invalid_argument("a behavior graph needs the 'starting' and 'ending' behaviors");
  values_.reserve(8);                            // Table 1 has six
  const auto add_value = [&](Condition value) {  // values_ stays sorted; they are few
    const auto it = std::lower_bound(values_.begin(), values_.end(), value);
    if (it == values_.end() || *it != value) values_.insert(it, value);
  };
  add_value(nodes_[starting_].post);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (pre_slot[i] != npos) {
      add_value(nodes_[i].pre);
      add_value(nodes_[i].post);
    }
  const std::size_t v = values_.size();
  entering_begin_.assign(v + 1, 0);
  cheapest_.assign(v * v, npos);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (pre_slot[i] != npos) {
      pre_slot[i] = slot(nodes_[i].pre);
      ++entering_begin_[pre_slot[i] + 1];
      std::size_t& best = cheapest_[pre_slot[i] * v + slot(nodes_[i].post)];
      if (best == npos || nodes_[i].cost < nodes_[best].cost) best = i;
    }
  for (std::size_t k = 0; k < v; ++k) entering_begin_[k + 1] += entering_begin_[k];
  entering_.resize(entering_begin_[v]);
  // Placing each node moves its group's start on by one, to the next group's; shifted back after.
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (pre_slot[i] != npos) entering_[entering_begin_[pre_slot[i]]++] = i;
  for (std::size_t k = v; k > 0; --k) entering_begin_[k] = entering_begin_[k - 1];
  entering_begin_[0] = 0;
}

std::size_t BehaviorGraph::slot(Condition value) const {
  const auto it = std::lower_bound(values_.begin(), values_.end(), value);
  return it == values_.end() || *it != value ? npos
                                             : static_cast<std::size_t>(it - values_.begin());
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
    const std::size_t k = slot(pre);
    if (k == npos) return;
    for (std::size_t j = entering_begin_[k]; j < entering_begin_[k + 1]; ++j)
      if (entering_[j] != from) out.push_back(entering_[j]);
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

// A pre-condition that nothing reachable provides, found by walking back from `value`; `reached`
// and `visited` are indexed by the graph's value slots.
std::optional<Condition> unprovided(const BehaviorGraph& graph, Condition value,
                                    const std::vector<char>& reached, std::vector<char>& visited) {
  const std::size_t post = graph.slot(value);
  if (post == BehaviorGraph::npos) return value;
  if (visited[post]) return std::nullopt;
  visited[post] = 1;
  bool provided = false;
  for (std::size_t pre = 0; pre < graph.values().size(); ++pre) {
    if (graph.cheapest(pre, post) == BehaviorGraph::npos) continue;
    provided = true;
    const Condition before = graph.values()[pre];
    if (before == Condition::unnecessary || reached[pre]) continue;
    if (auto deeper = unprovided(graph, before, reached, visited)) return deeper;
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

  // Dijkstra over post-result values: state v means "the last behavior provided v". The states
  // are few (the distinct feature values), so the next one is found by a scan, the cheapest
  // first and of equal costs the lowest value.
  const std::vector<Condition>& values = graph.values();
  const std::size_t v = values.size();
  struct Arrival {
    double cost = std::numeric_limits<double>::infinity();
    std::size_t from = BehaviorGraph::npos;  // previous state, none at the start
    std::size_t through = 0;                 // the behavior entered to get here
  };
  std::vector<Arrival> best(v);
  std::vector<char> done(v, 0);
  best[graph.slot(nodes[graph.starting()].post)].cost = 0;
  std::size_t last = BehaviorGraph::npos;
  for (;;) {
    std::size_t state = BehaviorGraph::npos;
    for (std::size_t k = 0; k < v; ++k)
      if (!done[k] && std::isfinite(best[k].cost) &&
          (state == BehaviorGraph::npos || best[k].cost < best[state].cost))
        state = k;
    if (state == BehaviorGraph::npos) break;
    done[state] = 1;
    if (accepts(values[state], target.pre)) {
      last = state;
      break;
    }
    for (std::size_t pre = 0; pre < v; ++pre) {
      if (!accepts(values[state], values[pre])) continue;
      for (std::size_t post = 0; post < v; ++post) {
        const std::size_t index = graph.cheapest(pre, post);
        if (index == BehaviorGraph::npos) continue;
        const double c = best[state].cost + nodes[index].cost;
        if (c < best[post].cost) best[post] = {c, state, index};
      }
    }
  }
  if (last == BehaviorGraph::npos) {
    std::vector<char> visited(v, 0);
    const auto value = unprovided(graph, target.pre, done, visited).value_or(target.pre);
    result.reason = "no behavior provides pre-condition " + std::to_string(to_int(value)) + " (" +
                    describe(value) + ") on the way to '" + goal + "'";
    return result;
  }
  std::size_t hops = 3;
  for (std::size_t s = last; best[s].from != BehaviorGraph::npos; s = best[s].from) ++hops;
  result.sequence.resize(hops);
  result.sequence.front() = kStarting;
  result.sequence[hops - 2] = goal;
  result.sequence.back() = kEnding;
  std::size_t k = hops - 3;
  for (std::size_t s = last; best[s].from != BehaviorGraph::npos; s = best[s].from)
    result.sequence[k--] = nodes[best[s].through].name;
  result.cost = best[last].cost + target.cost;
  return result;
}

}  // namespace cogil
