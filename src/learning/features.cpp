#include "learning/features.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <ostream>
#include <utility>

#include "core/error.h"
#include "core/parallel.h"
#include "learning/dtw.h"

namespace cogil {

using namespace generalization;

namespace {

// Order-independent mean: the terms are summed in sorted order.
double sorted_mean(std::vector<double> terms, std::size_t count) {
  if (count == 0) return 0;
  std::sort(terms.begin(), terms.end());
  return std::accumulate(terms.begin(), terms.end(), 0.0) / static_cast<double>(count);
}

// What Table 2 looks at, at one end of a demonstration.
struct End {
  double distance = 0;  // to the target's box at that end
  bool closed = false;
  bool opened = false;  // the opened signal (see score())
};

Vec3 mean_hand(const std::vector<Sample>& samples, std::size_t first, std::size_t count) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = first; i < first + count; ++i) sum += samples[i].hand;
  return sum / static_cast<double>(count);
}

std::size_t end_count(std::size_t samples) {
  const auto k = static_cast<std::size_t>(std::lround(kEndFraction * static_cast<double>(samples)));
  return std::clamp<std::size_t>(k, 1, samples);
}

std::pair<End, End> ends(const Demonstration& demo) {
  const auto& s = demo.samples;
  const std::size_t k = end_count(s.size());
  End pre, post;
  pre.distance = distance_to_box(mean_hand(s, 0, k), demo.target.start, demo.target.size);
  post.distance = distance_to_box(mean_hand(s, s.size() - k, k), demo.target.end, demo.target.size);
  pre.closed = s.front().grip == 1;
  post.closed = s.back().grip == 1;
  for (std::size_t i = 1; i <= k && i < s.size(); ++i)
    if (s[i - 1].grip == 1 && s[i].grip == 0) pre.opened = true;
  const bool ever_closed = std::any_of(s.begin(), s.end(), [](const Sample& x) { return x.grip; });
  post.opened = !post.closed && ever_closed;
  return {pre, post};
}

std::array<double, 4> condition_scores(const std::vector<End>& ends) {
  const std::size_t n = ends.size();
  std::vector<double> f1, f2, f3, f4;
  for (const End& e : ends) {
    f1.push_back(std::exp(-e.distance * e.distance / kK1));  // eq 48, d0 = 0
    const double keep = e.distance - kKeepDistance;
    f2.push_back(std::exp(-keep * keep / kK2));  // eq 49
    f3.push_back(e.closed && e.distance < kNear ? 1.0 : 0.0);
    f4.push_back(e.opened ? 1.0 : 0.0);
  }
  return {sorted_mean(f1, n), sorted_mean(f2, n), sorted_mean(f3, n), sorted_mean(f4, n)};
}

// Least-squares non-decreasing fit (pool adjacent violators).
std::vector<double> isotonic(const std::vector<double>& y) {
  std::vector<double> level, weight;
  std::vector<std::size_t> size;
  for (double v : y) {
    level.push_back(v), weight.push_back(1), size.push_back(1);
    while (level.size() > 1 && level[level.size() - 2] > level.back()) {
      const std::size_t k = level.size() - 1;
      const double w = weight[k - 1] + weight[k];
      level[k - 1] = (level[k - 1] * weight[k - 1] + level[k] * weight[k]) / w;
      weight[k - 1] = w, size[k - 1] += size[k];
      level.pop_back(), weight.pop_back(), size.pop_back();
    }
  }
  std::vector<double> fit;
  for (std::size_t k = 0; k < level.size(); ++k) fit.insert(fit.end(), size[k], level[k]);
  return fit;
}

// What a point attractor from the start to the end (eqs 66-67) cannot reproduce: the trajectory
// minus its start, minus its best monotone progress along the straight line to its end (so the
// speed profile of a reach or push is no shape, but a yo-yo's return is). A cyclic motion, whose
// end is close to its start (chord below kCyclicChord of its extent), has no meaningful line: only
// the drift from start to end is removed, linearly in time. Divided by its RMS; empty when the
// RMS is below kShapeFloor (no dynamics beyond going to the goal).
Eigen::Matrix3Xd normalized_shape(const Eigen::Matrix3Xd& path) {
  const Eigen::Index n = path.cols();
  Eigen::Matrix3Xd shape = path.colwise() - path.col(0);
  const Vec3 chord = shape.col(n - 1);
  const double extent = shape.colwise().norm().maxCoeff();
  if (chord.norm() < kCyclicChord * extent) {
    for (Eigen::Index i = 0; i < n; ++i)
      shape.col(i) -=
          chord * (static_cast<double>(i) / static_cast<double>(std::max<Eigen::Index>(n - 1, 1)));
  } else {
    const Vec3 u = chord.normalized();
    std::vector<double> along(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) along[static_cast<std::size_t>(i)] = u.dot(shape.col(i));
    const std::vector<double> progress = isotonic(along);
    for (Eigen::Index i = 0; i < n; ++i) shape.col(i) -= progress[static_cast<std::size_t>(i)] * u;
  }
  const double rms = std::sqrt(shape.squaredNorm() / static_cast<double>(n));
  if (rms < kShapeFloor) return {};
  return shape / rms;
}

// Mean over all pairs of exp(-DTW^2 / kv) (eq 51); pairs with an empty sequence score zero.
// The pairs' DTWs are swept across the cores (core/parallel.h); the mean is of the sorted terms,
// so it does not depend on which thread computed which.
double pair_similarity(const std::vector<Eigen::Matrix3Xd>& paths, double kv) {
  const std::size_t n = paths.size();
  if (n < 2) return 0;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
  const auto term = [kv](double d) { return std::exp(-d * d / kv); };
  // Two pairs at a time in the two lanes of dtw_two (every path has kShapeSamples samples).
  const std::vector<std::array<double, 2>> twos =
      sweep((pairs.size() + 1) / 2, [&](std::size_t k) -> std::array<double, 2> {
        const auto [i0, j0] = pairs[2 * k];
        const auto [i1, j1] = pairs[std::min(2 * k + 1, pairs.size() - 1)];
        const bool same_shape =
            paths[i0].cols() == paths[i1].cols() && paths[j0].cols() == paths[j1].cols();
        if (paths[i0].cols() > 0 && paths[j0].cols() > 0 && same_shape) {
          const std::array<double, 2> d = dtw_two(paths[i0], paths[j0], paths[i1], paths[j1]);
          return {term(d[0]), term(d[1])};
        }
        const auto one = [&](std::size_t i, std::size_t j) {
          thread_local DtwWorkspace ws;
          return paths[i].cols() == 0 || paths[j].cols() == 0
                     ? 0.0
                     : term(dtw(paths[i], paths[j], kNoWindow, &ws));
        };
        return {one(i0, j0), one(i1, j1)};
      });
  std::vector<double> terms;
  terms.reserve(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) terms.push_back(twos[k / 2][k % 2]);
  return sorted_mean(terms, terms.size());
}

double clearance(const Vec3& p, const std::vector<Box>& obstacles) {
  double best = std::numeric_limits<double>::infinity();
  for (const Box& o : obstacles) best = std::min(best, distance_to_box(p, o.position, o.size));
  return best;
}

bool avoided_obstacle(const Demonstration& demo) {
  if (demo.obstacles.empty()) return false;
  double kept = std::numeric_limits<double>::infinity();
  for (const Sample& s : demo.samples) kept = std::min(kept, clearance(s.hand, demo.obstacles));
  const Vec3 a = demo.samples.front().hand, b = demo.samples.back().hand;
  double straight = std::numeric_limits<double>::infinity();
  constexpr int kSteps = 50;
  for (int i = 0; i <= kSteps; ++i)
    straight = std::min(straight, clearance(a + (b - a) * (i / double(kSteps)), demo.obstacles));
  return kept >= kObstacleMargin && straight < kObstacleMargin;
}

}  // namespace

double distance_to_box(const Vec3& point, const Vec3& position, const Vec3& size) {
  const Vec3 lo = position - Vec3(size.x() / 2, size.y() / 2, 0);
  const Vec3 hi = position + Vec3(size.x() / 2, size.y() / 2, size.z());
  return (point - point.cwiseMax(lo).cwiseMin(hi)).norm();
}

FeatureScores score(const std::vector<Demonstration>& demonstrations) {
  if (demonstrations.empty())
    throw_input_error("demonstrations", "", "", "is empty: there is nothing to generalize");
  std::vector<End> pre, post;
  std::vector<Eigen::Matrix3Xd> original, shapes;
  std::vector<double> avoided;
  for (std::size_t i = 0; i < demonstrations.size(); ++i) {
    const Demonstration& demo = demonstrations[i];
    if (demo.samples.size() < 2)
      throw_input_error("demonstrations", "[" + std::to_string(i) + "].samples",
                        std::to_string(demo.samples.size()), "are fewer than two samples");
    const auto [first, last] = ends(demo);
    pre.push_back(first);
    post.push_back(last);
    original.push_back(resample(demo.samples, kShapeSamples));
    shapes.push_back(normalized_shape(original.back()));
    avoided.push_back(avoided_obstacle(demo) ? 1.0 : 0.0);
  }
  FeatureScores scores;
  scores.pre = condition_scores(pre);
  scores.post = condition_scores(post);
  scores.internal = {pair_similarity(shapes, kKv1), pair_similarity(original, kKv2),
                     sorted_mean(avoided, avoided.size())};
  return scores;
}

namespace {
template <std::size_t N>
int argmax(const std::array<double, N>& scores, double threshold) {
  int best = -1;
  for (std::size_t k = 0; k < N; ++k)
    if (scores[k] >= threshold && (best < 0 || scores[k] >= scores[static_cast<std::size_t>(best)]))
      best = static_cast<int>(k);
  return best + 1;
}
}  // namespace

Features generalize(const FeatureScores& scores, double threshold) {
  return {static_cast<Condition>(argmax(scores.pre, threshold)),
          static_cast<InternalConstraint>(argmax(scores.internal, threshold)),
          static_cast<Condition>(argmax(scores.post, threshold))};
}

}  // namespace cogil
