#include "learning/cycles.h"

#include <Eigen/Eigenvalues>
#include <algorithm>

#include "core/error.h"
#include "learning/dtw.h"
#include "learning/segmentation.h"

namespace cogil {

using namespace cycles;

namespace {

// Positions along the principal axis, smoothed like the hand speed, oriented so that the
// demonstration starts on the high side.
std::vector<double> principal_projection(const Demonstration& demo, Vec3* axis) {
  const Eigen::Matrix3Xd p = hand_path(demo);
  const Vec3 mean = p.rowwise().mean();
  const Eigen::Matrix3Xd centred = p.colwise() - mean;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(centred * centred.transpose());
  *axis = eig.eigenvectors().col(2);  // largest eigenvalue last
  std::vector<double> raw(static_cast<std::size_t>(p.cols()));
  for (Eigen::Index i = 0; i < p.cols(); ++i)
    raw[static_cast<std::size_t>(i)] = axis->dot(centred.col(i));
  const auto& s = demo.samples;
  std::vector<double> x(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) {
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < raw.size(); ++k)
      if (std::abs(s[k].t - s[i].t) <= segmentation::kSmoothing) sum += raw[k], ++count;
    x[i] = sum / static_cast<double>(count);
  }
  const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
  if (x.front() < (*lo + *hi) / 2) {
    for (double& v : x) v = -v;
    *axis = -*axis;
  }
  return x;
}

}  // namespace

Expected<std::vector<Cycle>> split_cycles(const Demonstration& cyclic) {
  Vec3 axis;
  const std::vector<double> x = principal_projection(cyclic, &axis);
  const auto [lo_it, hi_it] = std::minmax_element(x.begin(), x.end());
  const double lo = *lo_it, range = *hi_it - *lo_it;
  const double high = lo + (1 - kBand) * range, low = lo + kBand * range;
  // Hysteresis: "top" from above `high` until below `low`; a turning point per top episode.
  std::vector<std::size_t> turns;
  bool top = true;
  std::size_t best = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (top) {
      if (x[i] > x[best]) best = i;
      if (x[i] < low) turns.push_back(best), top = false;
    } else if (x[i] > high) {
      top = true, best = i;
    }
  }
  if (top) turns.push_back(best);
  if (turns.size() < 2 || range <= 0)
    return Unexpected{input_error_text("cyclic demonstration", "samples",
                                       std::to_string(turns.size()) + " turning points",
                                       "show no repeated motion to split into cycles")};
  std::vector<Cycle> out;
  for (std::size_t k = 0; k + 1 < turns.size(); ++k) {
    Cycle c;
    c.begin = turns[k];
    c.end = turns[k + 1];
    c.demonstration = extract(cyclic, c.begin, c.end);
    double a = 0, b = 0;
    for (std::size_t i = c.begin; i <= c.end; ++i)
      a = std::min(a, x[i] - x[c.begin]), b = std::max(b, x[i] - x[c.begin]);
    const double amplitude = std::max(b - a, 1e-9);
    const Eigen::Matrix3Xd r = resample(c.demonstration.samples, kCycleSamples);
    c.normalized = (r.colwise() - r.col(0)) / amplitude;
    out.push_back(std::move(c));
  }
  return out;
}

Eigen::Matrix3Xd mean_cycle(const std::vector<Cycle>& cycles) {
  if (cycles.empty()) throw_input_error("cycles", "", "", "is empty");
  Eigen::Matrix3Xd sum = Eigen::Matrix3Xd::Zero(3, static_cast<Eigen::Index>(kCycleSamples));
  for (const Cycle& c : cycles) sum += c.normalized;
  return sum / static_cast<double>(cycles.size());
}

}  // namespace cogil
