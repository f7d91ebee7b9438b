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
  const auto rows = static_cast<long long>(n - 1), cols = static_cast<long long>(m - 1);
  const long long centre = static_cast<long long>(i) * cols;
  const long long half = static_cast<long long>(window) * std::max(rows, cols);
  const long long lo = centre - half <= 0 ? 0 : (centre - half + rows - 1) / rows;  // ceil
  const long long hi = (centre + half) / rows;                                      // floor
  return {static_cast<std::size_t>(lo), static_cast<std::size_t>(std::min(hi, cols))};
}

// Squared distances from sample i of a to b's samples of band r (b held dimension by dimension,
// so that the loop is a plain stream the compiler can vectorize).
void row_costs(const Eigen::Ref<const Sequence>& a, std::size_t i, const double* b_by_dim,
               std::size_t m, Band r, double* out) {
  const auto column = static_cast<Eigen::Index>(i);
  const std::size_t width = r.last - r.first + 1;
  if (a.rows() == 3) {
    const double x = a(0, column), y = a(1, column), z = a(2, column);
    const double* bx = b_by_dim + r.first;
    const double* by = bx + m;
    const double* bz = by + m;
    for (std::size_t j = 0; j < width; ++j)
      out[j] = (bx[j] - x) * (bx[j] - x) + (by[j] - y) * (by[j] - y) + (bz[j] - z) * (bz[j] - z);
    return;
  }
  std::fill(out, out + width, 0.0);
  for (Eigen::Index k = 0; k < a.rows(); ++k) {
    const double p = a(k, column);
    const double* bk = b_by_dim + static_cast<std::size_t>(k) * m + r.first;
    for (std::size_t j = 0; j < width; ++j) out[j] += (bk[j] - p) * (bk[j] - p);
  }
}

// One cell of the symmetric recurrence: diagonal steps weigh twice.
inline double step(double up, double diag, double left, double cost) {
  return std::min(std::min(up + cost, diag + 2 * cost), left + cost);
}

// Rows are stored shifted by one: row[0] stands for column -1, so that the first column's
// diagonal predecessor needs no branch. Cells outside the band hold infinity. Each row's
// recurrence is a serial chain (left to right), so rows are computed two at a time, staggered by
// one column: two independent chains, and every cell still sees exactly the same operands.
struct Rows {
  const Eigen::Ref<const Sequence>& a;
  std::size_t n, m, window;
  const double* b_by_dim;
  double* cost0;
  double* cost1;

  // Makes row[last + 2 .. next.last + 1] infinite: the columns the next row reads past this band.
  void close(double* row, Band r, Band next) const {
    for (std::size_t j = r.last + 2; j < next.last + 2; ++j) row[j] = kInf;
  }

  void one(const double* prev, double* cur, std::size_t i, Band r) const {
    row_costs(a, i, b_by_dim, m, r, cost0);
    cur[r.first] = kInf;
    double left = kInf;
    for (std::size_t j = r.first; j <= r.last; ++j)
      cur[j + 1] = left = step(prev[j + 1], prev[j], left, cost0[j - r.first]);
  }

  void two(const double* prev, double* r0, double* r1, std::size_t i, Band b0, Band b1) const {
    row_costs(a, i, b_by_dim, m, b0, cost0);
    row_costs(a, i + 1, b_by_dim, m, b1, cost1);
    r0[b0.first] = kInf;
    r1[b1.first] = kInf;
    double left0 = kInf, left1 = kInf;
    std::size_t j = b0.first;
    for (; j <= std::min(b1.first, b0.last); ++j)
      r0[j + 1] = left0 = step(prev[j + 1], prev[j], left0, cost0[j - b0.first]);
    std::size_t c = b1.first;  // next column of row i + 1
    for (; j <= b0.last; ++j, ++c) {
      r0[j + 1] = left0 = step(prev[j + 1], prev[j], left0, cost0[j - b0.first]);
      r1[c + 1] = left1 = step(r0[c + 1], r0[c], left1, cost1[c - b1.first]);
    }
    close(r0, b0, b1);
    for (; c <= b1.last; ++c)
      r1[c + 1] = left1 = step(r0[c + 1], r0[c], left1, cost1[c - b1.first]);
  }

  double run(double* prev, double* cur, double* spare) const {
    Band r = band(0, n, m, window);
    prev[0] = 0;  // virtual row -1: only the start cell (-1, -1) is reachable, at zero cost
    std::fill(prev + 1, prev + r.last + 2, kInf);
    std::size_t i = 0;
    for (; i + 1 < n; i += 2) {
      const Band r1 = band(i + 1, n, m, window);
      two(prev, cur, spare, i, r, r1);
      if (i + 2 == n) return spare[m];
      const Band next = band(i + 2, n, m, window);
      close(spare, r1, next);
      std::swap(prev, spare);
      r = next;
    }
    one(prev, cur, i, r);
    return cur[m];
  }
};

}  // namespace

double dtw(const Eigen::Ref<const Sequence>& a, const Eigen::Ref<const Sequence>& b,
           std::size_t window, DtwWorkspace* workspace) {
  if (a.rows() != b.rows())
    throw std::invalid_argument("dtw: dimensions differ: " + std::to_string(a.rows()) + " and " +
                                std::to_string(b.rows()));
  if (a.cols() == 0 || b.cols() == 0) throw std::invalid_argument("dtw: empty sequence");
  const auto n = static_cast<std::size_t>(a.cols());
  const auto m = static_cast<std::size_t>(b.cols());
  const auto dims = static_cast<std::size_t>(b.rows());
  DtwWorkspace local;
  DtwWorkspace& ws = workspace ? *workspace : local;
  if (ws.rows.size() < 3 * (m + 1)) ws.rows.resize(3 * (m + 1));
  if (ws.cost.size() < 2 * m) ws.cost.resize(2 * m);
  if (ws.b_by_dim.size() < dims * m) ws.b_by_dim.resize(dims * m);
  for (std::size_t j = 0; j < m; ++j)
    for (std::size_t k = 0; k < dims; ++k)
      ws.b_by_dim[k * m + j] = b(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));
  const Rows rows{a, n, m, window, ws.b_by_dim.data(), ws.cost.data(), ws.cost.data() + m};
  double* row = ws.rows.data();
  const double total = rows.run(row, row + (m + 1), row + 2 * (m + 1));
  return std::sqrt(total / static_cast<double>(n + m));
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
