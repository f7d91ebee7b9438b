#include "primitives/lwr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/error.h"

namespace cogil {
namespace {

Vec3 smooth(double t) {
  return {std::sin(2 * t), std::exp(-t) * 10, t * t - 3 * t};
}

double worst_fit_error(LwrFit::Solver solver, int basis_count, bool slopes) {
  std::vector<double> xs;
  std::vector<Vec3> ys;
  for (int k = 0; k <= 400; ++k) {
    xs.push_back(3.0 * k / 400);
    ys.push_back(smooth(xs.back()));
  }
  Lwr model = gaussian_basis(basis_count, 0, 3);
  fit_lwr(model, xs, ys, {}, {solver, slopes, 1e-6});
  double worst = 0;
  for (double x = 0; x <= 3; x += 0.01) worst = std::max(worst, (model(x) - smooth(x)).norm());
  return worst;
}

TEST(Lwr, FitsASmoothFunction) {
  using S = LwrFit::Solver;
  // Eq 70 over local linear models: accurate up to the ends of the data.
  EXPECT_LT(worst_fit_error(S::batch, 10, true), 5e-3);
  EXPECT_LT(worst_fit_error(S::batch, 20, true), 2e-3);
  // Eq 68 exactly (constant models): flattens at the ends, improves with more basis functions.
  EXPECT_LT(worst_fit_error(S::batch, 40, false), 0.05);
  EXPECT_LT(worst_fit_error(S::batch, 40, false), worst_fit_error(S::batch, 10, false) / 4);
  // Per-field fits carry the f'' h^2 / 2 bias of local regression, shrinking with narrow fields.
  EXPECT_LT(worst_fit_error(S::per_field, 40, true), 0.05);
  EXPECT_LT(worst_fit_error(S::per_field, 40, true), worst_fit_error(S::per_field, 10, true) / 4);
}

TEST(Lwr, WithoutSlopesItIsEquation68) {
  Lwr model = gaussian_basis(5, 0, 1);
  model.offsets.col(0) << 1, 2, 3, 4, 5;
  const double x = 0.3;
  double num = 0, den = 0;
  for (int j = 0; j < 5; ++j) {
    const double h = model.widths[j], c = model.centers[j];
    const double psi = std::exp(-(x - c) * (x - c) / (2 * h * h));  // eq 69
    num += psi * model.offsets(j, 0);
    den += psi;
  }
  EXPECT_NEAR(model(x).x(), num / den, 1e-12);
}

TEST(Lwr, DerivativeMatchesFiniteDifferences) {
  for (BasisKind kind : {BasisKind::gaussian, BasisKind::von_mises}) {
    Lwr model = kind == BasisKind::gaussian ? gaussian_basis(8, 0, 2) : von_mises_basis(8);
    for (int j = 0; j < 8; ++j) {
      model.offsets.row(j) = Vec3(j, std::sin(j), -0.5 * j).transpose();
      model.slopes.row(j) = Vec3(0.3 * j, 1, -j).transpose();
    }
    for (double x : {0.1, 0.77, 1.5, 5.0}) {
      Vec3 value, derivative;
      model.evaluate(x, value, derivative);
      const double h = 1e-6;
      EXPECT_LT((derivative - (model(x + h) - model(x - h)) / (2 * h)).norm(), 1e-5)
          << to_string(kind) << " x " << x;
    }
  }
}

// n Gaussians evenly spaced on [0, 1] with random weights.
Lwr random_gaussian_model(int n, std::mt19937& rng) {
  std::normal_distribution<double> weight(0, 100);
  Lwr model = gaussian_basis(n, 0, 1);
  for (int j = 0; j < n; ++j)
    model.offsets.row(j) = Vec3(weight(rng), weight(rng), weight(rng)).transpose();
  return model;
}

TEST(Lwr, RecurrenceAgreesWithDirectEvaluation) {
  std::mt19937 rng(5);
  for (int n : {2, 10, 31}) {
    Lwr model = random_gaussian_model(n, rng);
    const LwrEvaluator fast(model);
    ASSERT_TRUE(fast.uses_recurrence());
    for (double x = -0.5; x <= 3.0; x += 0.0173) {
      const Vec3 direct = model(x);
      EXPECT_LT((fast(x) - direct).norm(), 1e-10 * (1 + direct.norm())) << n << " " << x;
    }
    model.slopes(0, 0) = 1;  // local slopes: the direct path
    EXPECT_FALSE(LwrEvaluator(model).uses_recurrence());
    EXPECT_EQ(LwrEvaluator(model)(0.3), model(0.3));
  }
  Lwr uneven = basis_with_centers(BasisKind::gaussian, Eigen::Vector3d(0, 0.1, 0.5));
  EXPECT_FALSE(LwrEvaluator(uneven).uses_recurrence());
}

// The recurrence's sums run as one four-lane operation per basis function (LwrEvaluator::sum, on
// AVX2 where the machine has it, else as two SSE2 halves): each lane is the scalar arithmetic of
// eq 68 in the same order, so the result is the bits plain doubles give. This tests the clone that
// this machine runs; the other does the same lanes' operations.
TEST(Lwr, TheRecurrenceIsTheScalarArithmeticBitForBit) {
  std::mt19937 rng(9);
  for (int n : {2, 10, 31}) {
    const Lwr model = random_gaussian_model(n, rng);
    const LwrEvaluator fast(model);
    const double c0 = model.centers[0], spacing = (model.centers[n - 1] - c0) / (n - 1);
    const double a = 0.5 / (model.widths[0] * model.widths[0]);
    const double q = std::exp(-2 * a * spacing * spacing);
    for (double x = -0.5; x <= 1.5; x += 0.0173) {
      const double v = (x - c0) / spacing;
      const int near = v <= 0 ? 0 : v >= n - 1 ? n - 1 : static_cast<int>(v + 0.5);
      const double up = std::exp(a * spacing * (2 * (x - (c0 + near * spacing)) - spacing));
      double sums[4] = {1, model.offsets(near, 0), model.offsets(near, 1), model.offsets(near, 2)};
      const auto add = [&](int j, double psi) {
        sums[0] += psi * 1.0;
        for (int i = 0; i < 3; ++i) sums[i + 1] += psi * model.offsets(j, i);
      };
      double psi = 1, r = up;
      for (int j = near + 1; j < n; ++j, r *= q) add(j, psi *= r);
      psi = 1;
      r = q / up;
      for (int j = near - 1; j >= 0; --j, r *= q) add(j, psi *= r);
      const Vec3 expected(sums[1] / sums[0], sums[2] / sums[0], sums[3] / sums[0]);
      EXPECT_EQ(fast(x), expected) << n << " " << x;
    }
  }
}

// A DMP's steps: the walk from x0 by dx gives what the evaluator gives at each point, also with
// steps wider than the spacing (the nearest centre jumps), from far before the first centre (its
// ratio underflows) and on past the last, and on the direct path of a model with slopes.
TEST(Lwr, WalkAgreesWithTheEvaluatorAtEveryPoint) {
  std::mt19937 rng(7);
  for (int n : {2, 10, 31}) {
    Lwr model = random_gaussian_model(n, rng);
    const LwrEvaluator evaluator(model);
    for (const auto& [x0, dx] : std::vector<std::pair<double, double>>{
             {0.03, 0.01}, {-0.2, 0.0031}, {0.0, 0.3}, {-30.0, 0.05}}) {
      LwrWalk walk(evaluator, x0, dx);
      double x = x0;
      for (int k = 0; k < 800; ++k, x += dx) {
        const Vec3 at = evaluator(x);
        ASSERT_LT((walk.next(evaluator) - at).norm(), 1e-11 * (1 + at.norm()))
            << n << " " << x0 << " " << dx << " " << k;
      }
    }
    model.slopes(0, 0) = 1;
    const LwrEvaluator direct(model);
    LwrWalk walk(direct, 0.1, 0.01);
    EXPECT_EQ(walk.next(direct), model(0.1));
  }
}

TEST(Lwr, StaysFiniteFarFromTheCentres) {
  Lwr model = gaussian_basis(10, 0, 1);
  model.offsets.setOnes();
  EXPECT_TRUE(model(1e3).allFinite());
  EXPECT_NEAR(model(-1e3).x(), 1.0, 1e-12);
  EXPECT_TRUE(Lwr{}(0.5).isZero());  // no basis functions: zero
}

TEST(Lwr, VonMisesFitIsPeriodic) {
  std::vector<double> xs;
  std::vector<Vec3> ys;
  for (int k = 0; k < 200; ++k) {
    const double phi = 2 * std::numbers::pi * k / 200;
    xs.push_back(phi);
    ys.push_back(Vec3(std::cos(phi), std::sin(3 * phi), 2 + std::cos(2 * phi)));
  }
  Lwr model = von_mises_basis(25);
  fit_lwr(model, xs, ys);
  for (std::size_t k = 0; k < xs.size(); ++k) EXPECT_LT((model(xs[k]) - ys[k]).norm(), 1e-3);
  EXPECT_LT((model(0.4) - model(0.4 + 2 * std::numbers::pi)).norm(), 1e-9);
}

TEST(Lwr, RejectsMismatchedSamplesAndBadWidths) {
  Lwr model = gaussian_basis(4, 0, 1);
  const std::vector<double> xs = {0, 1};
  const std::vector<Vec3> ys = {Vec3::Zero()};
  EXPECT_THROW(fit_lwr(model, xs, ys), InputError);
  model.widths[2] = 0;
  EXPECT_THROW(model.validate("model"), InputError);
  EXPECT_THROW(gaussian_basis(0, 0, 1), InputError);
}

}  // namespace
}  // namespace cogil
