// primitives: receptive-field weighted regression (RFWR / LWR, eqs 68-70) over a scalar input
// (time, DMP phase or rhythmic phase) with 3-D outputs.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>

#include "core/json_field.h"
#include "core/types.h"

namespace cogil {

enum class BasisKind {
  gaussian,   // psi = exp(-(x - c)^2 / (2 h^2)), eq 69; width = bandwidth h
  von_mises,  // psi = exp(kappa (cos(x - c) - 1)), the smooth periodic form of eq 22; width = kappa
};
const char* to_string(BasisKind kind);

using BasisWeights = Eigen::Matrix<double, Eigen::Dynamic, 3>;

// Eq 68 with RFWR's local linear models: y(x) = sum_j psi_j(x) (w_j + a_j d_j(x)) / sum_j psi_j(x),
// with d_j = x - c_j (Gaussian) or sin(x - c_j) (von Mises). With all slopes a_j = 0 this is eq 68
// exactly; the slopes remove the bias of a kernel smoother at the ends of the data.
struct Lwr {
  BasisKind kind = BasisKind::gaussian;
  Eigen::VectorXd centers;  // c_j
  Eigen::VectorXd widths;   // h_j (Gaussian) or kappa_j (von Mises), > 0
  BasisWeights offsets;     // w_j, one column per axis
  BasisWeights slopes;      // a_j

  int size() const { return static_cast<int>(centers.size()); }
  // Value at x (zero without basis functions). Never allocates.
  Vec3 operator()(double x) const;
  // Value and its derivative with respect to x. Never allocates.
  void evaluate(double x, Vec3& value, Vec3& derivative) const;
  // InputError naming `where` and the field unless sizes agree and widths are positive.
  void validate(const std::string& where) const;
};

// `count` centres evenly spaced on [lo, hi]; neighbouring basis functions cross at `overlap`.
Lwr gaussian_basis(int count, double lo, double hi, double overlap = 0.5);
// `count` centres 2 pi j / count on the circle, neighbours crossing at `overlap`.
Lwr von_mises_basis(int count, double overlap = 0.5);
// Given centres (sorted either way), widths from the spacing so that neighbours cross at `overlap`.
Lwr basis_with_centers(BasisKind kind, const Eigen::VectorXd& centers, double overlap = 0.5);

// Weighted least squares per receptive field (the locally weighted form of eq 70):
// for every j and axis, minimise sum_k psi_j(x_k) (y_k - s_k (w_j + a_j d_j(x_k)))^2, with a
// relative ridge `regularization` on the 2x2 normal equations. `scales` s_k default to 1 (the DMP
// passes its phase scaling). Keeps the basis, overwrites offsets and slopes.
void fit_lwr(Lwr& model, std::span<const double> inputs, std::span<const Vec3> targets,
             std::span<const Vec3> scales = {}, double regularization = 1e-6);

Json to_json(const Lwr& model);
Lwr parse_lwr(const JsonField& field);

}  // namespace cogil
