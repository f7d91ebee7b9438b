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

// Rows are stored shifted by one: row[0] stands for column -1, so that the first column's
// diagonal predecessor needs no branch. Cells outside the band hold infinity. The distances of a
// row are computed first, vectorized over b's samples held dimension by dimension, in single
// precision (1e-7 relative, far below a depth camera's millimetres; four square roots per SSE
// instruction); the recurrence then adds them in double precision.
double dtw_rows(const Eigen::Ref<const Sequence>& a, std::size_t m, std::size_t window,
                const float* b_by_dim, float* dist, double* prev, double* cur) {
  using Row = Eigen::Map<Eigen::ArrayXf>;
  using ConstRow = Eigen::Map<const Eigen::ArrayXf>;
  const auto n = static_cast<std::size_t>(a.cols());
  const Eigen::Index dims = a.rows();

  Band r = band(0, n, m, window);
  prev[0] = 0;  // virtual row -1: only the start cell (-1, -1) is reachable, at zero cost
  std::fill(prev + 1, prev + r.last + 2, kInf);
  for (std::size_t i = 0; i < n; ++i) {
    const auto width = static_cast<Eigen::Index>(r.last - r.first + 1);
    Row d(dist, width);
    d.setZero();
    for (Eigen::Index k = 0; k < dims; ++k)
      d += (ConstRow(b_by_dim + k * m + r.first, width) -
            static_cast<float>(a(k, static_cast<Eigen::Index>(i))))
               .square();
    d = d.sqrt();
    cur[r.first] = kInf;  // column first - 1 (or the sentinel)
    double left = kInf;
    for (std::size_t j = r.first; j <= r.last; ++j) {
      const double dj = static_cast<double>(dist[j - r.first]);
      left = std::min(std::min(prev[j + 1] + dj, prev[j] + 2 * dj), left + dj);
      cur[j + 1] = left;
    }
    if (i + 1 == n) return cur[m] / static_cast<double>(n + m);
    const Band next = band(i + 1, n, m, window);
    std::fill(cur + r.last + 2, cur + next.last + 2, kInf);  // columns the next row reads
    std::swap(prev, cur);
    r = next;
  }
  return kInf;  // unreachable: n > 0
}

}  // namespace

double dtw(const Eigen::Ref<const Sequence>& a, const Eigen::Ref<const Sequence>& b,
           std::size_t window, DtwWorkspace* workspace) {
  if (a.rows() != b.rows())
    throw std::invalid_argument("dtw: dimensions differ: " + std::to_string(a.rows()) + " and " +
                                std::to_string(b.rows()));
  if (a.cols() == 0 || b.cols() == 0) throw std::invalid_argument("dtw: empty sequence");
  const auto m = static_cast<std::size_t>(b.cols());
  const auto dims = static_cast<std::size_t>(b.rows());
  DtwWorkspace local;
  DtwWorkspace& ws = workspace ? *workspace : local;
  if (ws.previous.size() < m + 1) ws.previous.resize(m + 1);
  if (ws.current.size() < m + 1) ws.current.resize(m + 1);
  if (ws.distance.size() < m) ws.distance.resize(m);
  if (ws.b_by_dim.size() < dims * m) ws.b_by_dim.resize(dims * m);
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t k = 0; k < dims; ++k)
      ws.b_by_dim[k * m + j] =
          static_cast<float>(b(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)));
  return dtw_rows(a, m, window, ws.b_by_dim.data(), ws.distance.data(), ws.previous.data(),
                  ws.current.data());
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
