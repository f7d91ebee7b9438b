#include "learning/dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace cogil {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Columns of row i inside the band |i (m-1) - j (n-1)| <= w max(n-1, m-1), as [first, last].
struct Band {
  std::size_t first, last;
};

Band band(std::size_t i, std::size_t n, std::size_t m, std::size_t window) {
  if (window == kNoWindow || n == 1 || m == 1) return {0, m - 1};
  const double scale = static_cast<double>(std::max(n, m) - 1);
  const double centre = static_cast<double>(i) * static_cast<double>(m - 1);
  const double half = static_cast<double>(window) * scale;
  const double lo = std::ceil((centre - half) / static_cast<double>(n - 1));
  const double hi = std::floor((centre + half) / static_cast<double>(n - 1));
  return {static_cast<std::size_t>(std::max(lo, 0.0)),
          static_cast<std::size_t>(std::min(hi, static_cast<double>(m - 1)))};
}

double distance(const double* p, const double* q, Eigen::Index dims) {
  double sum = 0;
  for (Eigen::Index k = 0; k < dims; ++k) sum += (p[k] - q[k]) * (p[k] - q[k]);
  return std::sqrt(sum);
}

}  // namespace

double dtw(const Eigen::Ref<const Sequence>& a, const Eigen::Ref<const Sequence>& b,
           std::size_t window, DtwWorkspace* workspace) {
  if (a.rows() != b.rows())
    throw std::invalid_argument("dtw: dimensions differ: " + std::to_string(a.rows()) + " and " +
                                std::to_string(b.rows()));
  if (a.cols() == 0 || b.cols() == 0) throw std::invalid_argument("dtw: empty sequence");
  const auto n = static_cast<std::size_t>(a.cols());
  const auto m = static_cast<std::size_t>(b.cols());
  const Eigen::Index dims = a.rows();
  DtwWorkspace local;
  DtwWorkspace& ws = workspace ? *workspace : local;
  if (ws.previous.size() < m) ws.previous.resize(m);
  if (ws.current.size() < m) ws.current.resize(m);
  double* prev = ws.previous.data();
  double* cur = ws.current.data();
  const double* bdata = b.data();
  const Eigen::Index bstride = b.outerStride();

  Band last_band{0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const Band r = band(i, n, m, window);
    const double* p = a.data() + static_cast<Eigen::Index>(i) * a.outerStride();
    // Cells outside the band are infinite; only the neighbours of this band need resetting.
    if (r.first > 0) cur[r.first - 1] = kInf;
    double left = kInf;  // cur[j - 1]
    for (std::size_t j = r.first; j <= r.last; ++j) {
      const double d = distance(p, bdata + static_cast<Eigen::Index>(j) * bstride, dims);
      double best;
      if (i == 0) {
        best = j == 0 ? 2 * d : left + d;
      } else {
        const bool up_in = j >= last_band.first && j <= last_band.last;
        const bool diag_in = j >= 1 && j - 1 >= last_band.first && j - 1 <= last_band.last;
        const double up = up_in ? prev[j] + d : kInf;
        const double diag = diag_in ? prev[j - 1] + 2 * d : kInf;
        best = std::min({up, diag, left + d});
      }
      cur[j] = best;
      left = best;
    }
    last_band = r;
    std::swap(prev, cur);
  }
  return prev[m - 1] / static_cast<double>(n + m);
}

Eigen::Matrix3Xd hand_path(const Demonstration& demonstration) {
  Eigen::Matrix3Xd path(3, static_cast<Eigen::Index>(demonstration.samples.size()));
  for (std::size_t i = 0; i < demonstration.samples.size(); ++i)
    path.col(static_cast<Eigen::Index>(i)) = demonstration.samples[i].hand;
  return path;
}

Eigen::Matrix3Xd resample(const std::vector<Sample>& samples, std::size_t count) {
  if (samples.empty() || count == 0) throw std::invalid_argument("resample: empty input");
  Eigen::Matrix3Xd out(3, static_cast<Eigen::Index>(count));
  const double t0 = samples.front().t, t1 = samples.back().t;
  std::size_t k = 0;
  for (std::size_t s = 0; s < count; ++s) {
    const double t = count == 1 ? t0 : t0 + (t1 - t0) * static_cast<double>(s) / (count - 1.0);
    while (k + 2 < samples.size() && samples[k + 1].t < t) ++k;
    if (samples.size() == 1) {
      out.col(static_cast<Eigen::Index>(s)) = samples[0].hand;
      continue;
    }
    const Sample& p = samples[k];
    const Sample& q = samples[k + 1];
    const double u = std::clamp((t - p.t) / (q.t - p.t), 0.0, 1.0);
    out.col(static_cast<Eigen::Index>(s)) = p.hand + u * (q.hand - p.hand);
  }
  return out;
}

Sequence resample(const Eigen::Ref<const Sequence>& path, std::size_t count) {
  if (path.cols() == 0 || count == 0) throw std::invalid_argument("resample: empty input");
  Sequence out(path.rows(), static_cast<Eigen::Index>(count));
  const double last = static_cast<double>(path.cols() - 1);
  for (std::size_t s = 0; s < count; ++s) {
    const double x = count == 1 ? 0 : last * static_cast<double>(s) / (count - 1.0);
    const auto k = std::min(static_cast<Eigen::Index>(x), path.cols() - 1);
    const auto k1 = std::min(k + 1, path.cols() - 1);
    const double u = x - static_cast<double>(k);
    out.col(static_cast<Eigen::Index>(s)) = (1 - u) * path.col(k) + u * path.col(k1);
  }
  return out;
}

}  // namespace cogil
