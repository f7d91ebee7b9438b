#include "learning/dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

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

// A cell's value: one double, or two side by side for dtw_two (GCC's vector extension; each lane
// sees exactly the operations a double would).
typedef double Lanes __attribute__((vector_size(16)));

inline double lowest(double a, double b) {
  return std::min(a, b);
}
inline Lanes lowest(Lanes a, Lanes b) {
  return b < a ? b : a;
}  // std::min's choice, per lane

template <class T>
T splat(double v) {
  if constexpr (std::is_same_v<T, double>)
    return v;
  else
    return T{v, v};
}

// Squared distances from sample i of a to b's samples of band r (both held dimension by
// dimension, so that the loop is a plain stream the compiler can vectorize).
template <class T>
void row_costs(const T* a_by_dim, std::size_t n, std::size_t dims, std::size_t i, const T* b_by_dim,
               std::size_t m, Band r, T* out) {
  const std::size_t width = r.last - r.first + 1;
  if (dims == 3) {
    const T x = a_by_dim[i], y = a_by_dim[n + i], z = a_by_dim[2 * n + i];
    const T* bx = b_by_dim + r.first;
    const T* by = bx + m;
    const T* bz = by + m;
    for (std::size_t j = 0; j < width; ++j)
      out[j] = (bx[j] - x) * (bx[j] - x) + (by[j] - y) * (by[j] - y) + (bz[j] - z) * (bz[j] - z);
    return;
  }
  std::fill(out, out + width, T{});
  for (std::size_t k = 0; k < dims; ++k) {
    const T p = a_by_dim[k * n + i];
    const T* bk = b_by_dim + k * m + r.first;
    for (std::size_t j = 0; j < width; ++j) out[j] += (bk[j] - p) * (bk[j] - p);
  }
}

// One cell of the symmetric recurrence: diagonal steps weigh twice.
template <class T>
inline T step(T up, T diag, T left, T cost) {
  return lowest(lowest(up + cost, diag + splat<T>(2) * cost), left + cost);
}

// Rows are stored shifted by one: row[0] stands for column -1, so that the first column's
// diagonal predecessor needs no branch. Cells outside the band hold infinity. Each row's
// recurrence is a serial chain (left to right), so rows are computed two at a time, staggered by
// one column: two independent chains, and every cell still sees exactly the same operands.
template <class T>
struct Rows {
  const T* a_by_dim;
  std::size_t n, m, dims, window;
  const T* b_by_dim;
  T* cost0;
  T* cost1;
  const T inf = splat<T>(kInf);

  // Makes row[last + 2 .. next.last + 1] infinite: the columns the next row reads past this band.
  void close(T* row, Band r, Band next) const {
    for (std::size_t j = r.last + 2; j < next.last + 2; ++j) row[j] = inf;
  }

  void costs(std::size_t i, Band r, T* out) const {
    row_costs(a_by_dim, n, dims, i, b_by_dim, m, r, out);
  }

  void one(const T* prev, T* cur, std::size_t i, Band r) const {
    costs(i, r, cost0);
    cur[r.first] = inf;
    T left = inf;
    for (std::size_t j = r.first; j <= r.last; ++j)
      cur[j + 1] = left = step(prev[j + 1], prev[j], left, cost0[j - r.first]);
  }

  void two(const T* prev, T* r0, T* r1, std::size_t i, Band b0, Band b1) const {
    costs(i, b0, cost0);
    costs(i + 1, b1, cost1);
    r0[b0.first] = inf;
    r1[b1.first] = inf;
    T left0 = inf, left1 = inf;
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

  T run(T* prev, T* cur, T* spare) const {
    Band r = band(0, n, m, window);
    prev[0] = T{};  // virtual row -1: only the start cell (-1, -1) is reachable, at zero cost
    std::fill(prev + 1, prev + r.last + 2, inf);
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

void check_pair(const Eigen::Ref<const Sequence>& a, const Eigen::Ref<const Sequence>& b) {
  if (a.rows() != b.rows())
    throw std::invalid_argument("dtw: dimensions differ: " + std::to_string(a.rows()) + " and " +
                                std::to_string(b.rows()));
  if (a.cols() == 0 || b.cols() == 0) throw std::invalid_argument("dtw: empty sequence");
}

// A sequence dimension by dimension: out[k * cols + j] = lane values of sample j, dimension k.
template <class T, class Get>
void by_dimension(std::size_t dims, std::size_t cols, Get get, std::vector<T>& out) {
  if (out.size() < dims * cols) out.resize(dims * cols);
  for (std::size_t j = 0; j < cols; ++j)
    for (std::size_t k = 0; k < dims; ++k) out[k * cols + j] = get(k, j);
}

double total_to_distance(double total, std::size_t n, std::size_t m) {
  return std::sqrt(total / static_cast<double>(n + m));
}

}  // namespace

double dtw(const Eigen::Ref<const Sequence>& a, const Eigen::Ref<const Sequence>& b,
           std::size_t window, DtwWorkspace* workspace) {
  check_pair(a, b);
  const auto n = static_cast<std::size_t>(a.cols());
  const auto m = static_cast<std::size_t>(b.cols());
  const auto dims = static_cast<std::size_t>(b.rows());
  DtwWorkspace local;
  DtwWorkspace& ws = workspace ? *workspace : local;
  if (ws.rows.size() < 3 * (m + 1)) ws.rows.resize(3 * (m + 1));
  if (ws.cost.size() < 2 * m) ws.cost.resize(2 * m);
  const auto at = [](const Eigen::Ref<const Sequence>& x) {
    return [&x](std::size_t k, std::size_t j) {
      return x(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));
    };
  };
  by_dimension(dims, n, at(a), ws.a_by_dim);
  by_dimension(dims, m, at(b), ws.b_by_dim);
  const Rows<double> rows{
      ws.a_by_dim.data(), n, m, dims, window, ws.b_by_dim.data(), ws.cost.data(),
      ws.cost.data() + m};
  double* row = ws.rows.data();
  return total_to_distance(rows.run(row, row + (m + 1), row + 2 * (m + 1)), n, m);
}

std::array<double, 2> dtw_two(const Eigen::Ref<const Sequence>& a0,
                              const Eigen::Ref<const Sequence>& b0,
                              const Eigen::Ref<const Sequence>& a1,
                              const Eigen::Ref<const Sequence>& b1, std::size_t window) {
  check_pair(a0, b0);
  check_pair(a1, b1);
  if (a0.rows() != a1.rows() || a0.cols() != a1.cols() || b0.cols() != b1.cols())
    throw std::invalid_argument("dtw_two: the two pairs differ in shape");
  const auto n = static_cast<std::size_t>(a0.cols());
  const auto m = static_cast<std::size_t>(b0.cols());
  const auto dims = static_cast<std::size_t>(b0.rows());
  thread_local std::vector<Lanes> rows_buffer, cost, a_by_dim, b_by_dim;
  if (rows_buffer.size() < 3 * (m + 1)) rows_buffer.resize(3 * (m + 1));
  if (cost.size() < 2 * m) cost.resize(2 * m);
  const auto at = [](const Eigen::Ref<const Sequence>& x0, const Eigen::Ref<const Sequence>& x1) {
    return [&x0, &x1](std::size_t k, std::size_t j) {
      const auto r = static_cast<Eigen::Index>(k), c = static_cast<Eigen::Index>(j);
      return Lanes{x0(r, c), x1(r, c)};
    };
  };
  by_dimension(dims, n, at(a0, a1), a_by_dim);
  by_dimension(dims, m, at(b0, b1), b_by_dim);
  const Rows<Lanes> rows{a_by_dim.data(), n, m, dims, window, b_by_dim.data(), cost.data(),
                         cost.data() + m};
  Lanes* row = rows_buffer.data();
  const Lanes total = rows.run(row, row + (m + 1), row + 2 * (m + 1));
  return {total_to_distance(total[0], n, m), total_to_distance(total[1], n, m)};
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
