#include "learning/dtw.h"

#include <gtest/gtest.h>

#include "core/test/heap_counter.h"

#include <cmath>
#include <cstdlib>
#include <random>

// dtw() with a workspace allocates nothing (core/test/heap_counter.h counts program-wide).
namespace cogil {
namespace {

// A smooth 3-D curve (cm) sampled at `count` points of its parameter in [0, 1].
Sequence curve(std::size_t count, double phase = 0) {
  Sequence p(3, static_cast<Eigen::Index>(count));
  for (std::size_t i = 0; i < count; ++i) {
    const double s = count == 1 ? 0 : static_cast<double>(i) / (count - 1.0);
    p.col(static_cast<Eigen::Index>(i)) << 20 * std::cos(4 * s + phase), 20 * std::sin(4 * s),
        30 * s;
  }
  return p;
}

Sequence random_walk(std::size_t count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> step(0, 2);
  Sequence p = Sequence::Zero(3, static_cast<Eigen::Index>(count));
  for (Eigen::Index i = 1; i < p.cols(); ++i)
    p.col(i) = p.col(i - 1) + Eigen::Vector3d(step(rng), step(rng), step(rng));
  return p;
}

TEST(Dtw, ZeroOnItself) {
  const Sequence a = random_walk(80, 1);
  EXPECT_EQ(dtw(a, a), 0.0);
  EXPECT_EQ(dtw(a, a, 5), 0.0);
}

TEST(Dtw, SymmetricWithAndWithoutWindow) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Sequence a = random_walk(40 + seed * 7, seed), b = random_walk(90 - seed * 3, seed + 100);
    EXPECT_EQ(dtw(a, b), dtw(b, a));
    EXPECT_EQ(dtw(a, b, 6), dtw(b, a, 6));
  }
}

TEST(Dtw, ConstantOffsetIsTheMeanDistance) {
  Sequence a = Sequence::Zero(3, 50);
  for (Eigen::Index i = 0; i < a.cols(); ++i) a(0, i) = static_cast<double>(i);
  Sequence b = a;
  b.row(1).array() += 3.0;
  EXPECT_NEAR(dtw(a, b), 3.0, 1e-12);  // every matched pair is 3 cm apart
}

TEST(Dtw, InvariantToResamplingInTime) {
  const Sequence a = curve(100), b = curve(100, 0.5);
  const double reference = dtw(a, b);
  const double length = 85.0;  // cm: an 80 cm arc rising 30 cm
  for (std::size_t count : {37u, 64u, 250u, 400u}) {
    // The same curve sampled otherwise: only the discretization error of the coarser sampling,
    // about spacing / sqrt(12) (RMS of a uniform offset within half a spacing).
    const double spacing = length / (static_cast<double>(std::min<std::size_t>(count, 100)) - 1);
    EXPECT_LT(dtw(a, curve(count)), 0.35 * spacing) << count;
    EXPECT_LT(dtw(a, curve(count)), 0.2 * reference) << count;
    EXPECT_NEAR(dtw(curve(count), curve(2 * count + 3, 0.5)), reference, 0.05 * reference) << count;
  }
}

TEST(Dtw, WindowNeverBeatsTheUnconstrainedOptimum) {
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    const Sequence a = random_walk(60, seed), b = random_walk(75, seed + 50);
    const double free = dtw(a, b);
    double previous = std::numeric_limits<double>::infinity();
    for (std::size_t w : {1u, 3u, 10u, 30u, 100u}) {
      const double banded = dtw(a, b, w);
      EXPECT_GE(banded, free - 1e-12);
      EXPECT_LE(banded, previous + 1e-12);  // a wider band can only help
      previous = banded;
    }
    EXPECT_NEAR(previous, free, 1e-12);  // a band wider than the sequences is no band
  }
}

// The full-matrix recurrence, restricted to the band |i (m-1) - j (n-1)| <= w max(n-1, m-1).
double brute_force(const Sequence& a, const Sequence& b, long window) {
  const long n = a.cols(), m = b.cols();
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd g = Eigen::MatrixXd::Constant(n, m, inf);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < m; ++j) {
      if (window > 0 && std::abs(i * (m - 1) - j * (n - 1)) > window * std::max(n - 1, m - 1))
        continue;
      const double d = (a.col(i) - b.col(j)).squaredNorm();
      if (i == 0 && j == 0) {
        g(i, j) = 2 * d;
        continue;
      }
      double best = inf;
      if (i > 0) best = std::min(best, g(i - 1, j) + d);
      if (j > 0) best = std::min(best, g(i, j - 1) + d);
      if (i > 0 && j > 0) best = std::min(best, g(i - 1, j - 1) + 2 * d);
      g(i, j) = best;
    }
  return std::sqrt(g(n - 1, m - 1) / static_cast<double>(n + m));
}

TEST(Dtw, MatchesABruteForceMatrixWithAndWithoutBand) {
  const std::size_t sizes[][2] = {{23, 31}, {31, 23}, {40, 40}, {41, 41}, {1, 7}, {2, 2}, {50, 9}};
  std::uint64_t seed = 7;
  for (const auto& size : sizes) {
    const Sequence a = random_walk(size[0], seed++), b = random_walk(size[1], seed++);
    for (long w : {0L, 1L, 2L, 5L, 60L})
      EXPECT_NEAR(dtw(a, b, static_cast<std::size_t>(w)), brute_force(a, b, w), 1e-9)
          << size[0] << "x" << size[1] << " window " << w;
  }
}

TEST(Dtw, WorkspaceIsReusedAcrossSizes) {
  DtwWorkspace ws;
  const Sequence a = random_walk(50, 3), b = random_walk(70, 4), c = random_walk(20, 5);
  EXPECT_EQ(dtw(a, b, kNoWindow, &ws), dtw(a, b));
  EXPECT_EQ(dtw(c, a, 4, &ws), dtw(c, a, 4));
  EXPECT_EQ(dtw(a, b, kNoWindow, &ws), dtw(a, b));
}

TEST(Dtw, NoHeapAllocationWithAGrownWorkspace) {
  const Sequence a = random_walk(100, 1), b = random_walk(100, 2);
  const Eigen::Matrix3Xd c = random_walk(90, 3);
  DtwWorkspace ws;
  dtw(a, b, kNoWindow, &ws);  // grows the workspace
  const long before = test::heap_allocations();
  double sum = 0;
  for (int i = 0; i < 10; ++i) sum += dtw(a, b, 10, &ws) + dtw(c, a, kNoWindow, &ws);
  EXPECT_EQ(test::heap_allocations(), before);
  EXPECT_GT(sum, 0);
  dtw(a, b);  // without a workspace: its own rows (the counter does count)
  EXPECT_GT(test::heap_allocations(), before);
}

// dtw_two's lanes are dtw() bit for bit: any sizes, bands and dimensions, each lane with its own
// data.
TEST(Dtw, TwoAtOnceIsEachPairsDtwBitForBit) {
  const std::size_t sizes[][2] = {{100, 100}, {23, 31}, {31, 23}, {1, 7}, {7, 1}, {2, 2}, {50, 9}};
  std::uint64_t seed = 11;
  for (const auto& size : sizes)
    for (long w : {0L, 1L, 3L, 60L}) {
      const auto window = static_cast<std::size_t>(w);
      const Sequence a0 = random_walk(size[0], seed++), b0 = random_walk(size[1], seed++);
      const Sequence a1 = random_walk(size[0], seed++), b1 = random_walk(size[1], seed++);
      const std::array<double, 2> both = dtw_two(a0, b0, a1, b1, window);
      EXPECT_EQ(both[0], dtw(a0, b0, window)) << size[0] << "x" << size[1] << " window " << w;
      EXPECT_EQ(both[1], dtw(a1, b1, window)) << size[0] << "x" << size[1] << " window " << w;
      const std::array<double, 2> self = dtw_two(a0, a0, a1, a1, window);
      EXPECT_EQ(self[0], 0.0);  // DTW(a, a) = 0 in either lane
      EXPECT_EQ(self[1], 0.0);
    }
  // Other dimensions than three (the general cost loop).
  Sequence a0 = Sequence::Random(5, 30), b0 = Sequence::Random(5, 40);
  Sequence a1 = Sequence::Random(5, 30), b1 = Sequence::Random(5, 40);
  const std::array<double, 2> both = dtw_two(a0, b0, a1, b1);
  EXPECT_EQ(both[0], dtw(a0, b0));
  EXPECT_EQ(both[1], dtw(a1, b1));
  EXPECT_THROW(dtw_two(a0, b0, Sequence::Random(5, 31), b1), std::invalid_argument);
  EXPECT_THROW(dtw_two(a0, b0, a1, Sequence::Random(4, 40)), std::invalid_argument);
}

TEST(Dtw, RejectsMismatchedInput) {
  EXPECT_THROW(dtw(Sequence(3, 4), Sequence(2, 4)), std::invalid_argument);
  EXPECT_THROW(dtw(Sequence(3, 0), Sequence(3, 4)), std::invalid_argument);
}

TEST(Dtw, OneSampleSequences) {
  Sequence a(3, 1), b(3, 5);
  a << 0, 0, 0;
  b.setZero();
  b.row(0).setConstant(4);
  EXPECT_NEAR(dtw(a, b), 4.0, 1e-12);
}

TEST(Resample, UniformInTime) {
  std::vector<Sample> samples = {
      {0.0, Vec3(0, 0, 0), 0}, {1.0, Vec3(10, 0, 0), 0}, {3.0, Vec3(10, 20, 0), 0}};
  const Eigen::Matrix3Xd p = resample(samples, 4);
  EXPECT_TRUE(p.col(0).isApprox(Vec3(0, 0, 0)));
  EXPECT_TRUE(p.col(1).isApprox(Vec3(10, 0, 0)));
  EXPECT_TRUE(p.col(2).isApprox(Vec3(10, 10, 0)));
  EXPECT_TRUE(p.col(3).isApprox(Vec3(10, 20, 0)));
}

}  // namespace
}  // namespace cogil
