#include "primitives/lwr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace cogil {
namespace {

Vec3 smooth(double t) { return {std::sin(2 * t), std::exp(-t) * 10, t * t - 3 * t}; }

TEST(Lwr, FitsASmoothFunction) {
  std::vector<double> xs;
  std::vector<Vec3> ys;
  for (int k = 0; k <= 400; ++k) {
    xs.push_back(3.0 * k / 400);
    ys.push_back(smooth(xs.back()));
  }
  Lwr model = gaussian_basis(20, 0, 3);
  fit_lwr(model, xs, ys);
  double worst = 0;
  for (double x = 0; x <= 3; x += 0.01) worst = std::max(worst, (model(x) - smooth(x)).norm());
  EXPECT_LT(worst, 5e-3);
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
  for (std::size_t k = 0; k < xs.size(); ++k) EXPECT_LT((model(xs[k]) - ys[k]).norm(), 2e-2);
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
