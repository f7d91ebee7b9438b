// primitives: receptive-field weighted regression (RFWR / LWR, eqs 68-70) over a scalar input
// (time, DMP phase or rhythmic phase) with 3-D outputs.
#pragma once

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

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
// with d_j = x - c_j (Gaussian) or sin(x - c_j) (von Mises). With all slopes a_j = 0 (the DMP
// forcing terms) this is eq 68 exactly; the reproduction model fits slopes, which keep the fit
// accurate up to the ends of the data.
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
  // InputError naming `where` (and `part` of it, "where: part") and the field unless sizes agree
  // and widths are positive. Builds no string unless it throws.
  void validate(const std::string& where, std::string_view part = {}) const;
};

// The value of a model like Lwr::operator(); for Gaussians with evenly spaced centres and one
// width (the DMP's basis) by the Gaussian recurrence psi_{j+1} = psi_j r_j, r_{j+1} = r_j q: one
// exp() per call instead of one per basis function. Slopes must be zero there (eq 68 exactly);
// otherwise, or beyond kMaxRecurrence basis functions, it calls Lwr::operator(). `model` must
// outlive it and keep its basis and weights.
class LwrEvaluator {
 public:
  explicit LwrEvaluator(const Lwr& model);
  Vec3 operator()(double x) const;  // never allocates
  bool uses_recurrence() const { return uniform_; }
  static constexpr int kMaxRecurrence = 256;

 private:
  friend class LwrWalk;
  int nearest(double x) const;
  double up(double x, int nearest) const;  // psi_{nearest+1} / psi_nearest at x
  Vec3 sum(int nearest, double up) const;

  const Lwr* model_;
  bool uniform_ = false;
  double c0_ = 0, a_ = 0, spacing_ = 0, q_ = 0;  // a = 1 / (2 h^2), q = exp(-2 a spacing^2)
  // (1, w_j): sum psi and sum psi w together, as the four lanes of one vector (GCC's vector
  // extension: two SSE2 operations on the baseline, one AVX operation where sum() runs as its
  // AVX2 clone; the same IEEE operations in each lane either way, so the same bits).
  // Aligned to a double only (the baseline caps a vector's alignment at 16 bytes, the AVX2 clone
  // would assume 32; unaligned loads cost nothing here), in a struct that keeps that attribute.
  using Lanes = double __attribute__((vector_size(32), aligned(8)));
  struct Term {
    Lanes lanes;
  };
  std::vector<Term> terms_;
};

// The evaluator at x0, x0 + dx, x0 + 2 dx, ... (a DMP's steps): between changes of the nearest
// centre the ratio psi_{j+1} / psi_j at x grows by the constant factor exp(2 a spacing dx), so the
// exp() of operator() is taken only where the nearest centre changes (once every spacing / dx
// points) and every kAnchorEvery points. The same values to a few ulps. Every call takes the
// evaluator it was made with (so that a copy of its owner stays valid).
class LwrWalk {
 public:
  LwrWalk() = default;
  LwrWalk(const LwrEvaluator& evaluator, double x0, double dx);
  // The value at the current point, then one step on; never allocates.
  Vec3 next(const LwrEvaluator& evaluator);

 private:
  static constexpr int kAnchorEvery = 32;  // points between two exp()s at most
  double x_ = 0, dx_ = 0, growth_ = 1, up_ = 0;
  int nearest_ = -1, carried_ = 0;
};

// `count` centres evenly spaced on [lo, hi]; neighbouring basis functions cross at `overlap`.
Lwr gaussian_basis(int count, double lo, double hi, double overlap = 0.5);
// `count` centres 2 pi j / count on the circle, neighbours crossing at `overlap`.
Lwr von_mises_basis(int count, double overlap = 0.5);
// Given centres (sorted either way), widths from the spacing so that neighbours cross at `overlap`.
Lwr basis_with_centers(BasisKind kind, const Eigen::VectorXd& centers, double overlap = 0.5);

struct LwrFit {
  enum class Solver {
    // Eq 70 as printed: one least-squares problem over all normalised basis functions (and their
    // slopes), w = (Psi^T Psi + ridge)^-1 Psi^T t, solved by LDLT. The most accurate.
    batch,
    // RFWR / LWR proper: each receptive field j fits its own weighted problem
    // min sum_k psi_j(x_k) (y_k - s_k (w_j + a_j d_j(x_k)))^2, a 2x2 solve per field; local
    // and robust, but biased by about f'' h^2 / 2 where the target curves.
    per_field,
  };
  Solver solver = Solver::batch;
  // Fit the local slopes a_j too (RFWR's local linear models); off, the model is eq 68 exactly.
  // Slopes sharpen a fit inside the data but extrapolate poorly beyond it.
  bool slopes = false;
  // Relative ridge: every diagonal entry of the normal equations grows by this fraction.
  double regularization = 1e-6;
};

// Fits targets y_k ~ s_k .* model(x_k) per axis; `scales` s_k default to 1 (the DMP passes its
// phase scaling). Keeps the basis, overwrites offsets and slopes.
void fit_lwr(Lwr& model, std::span<const double> inputs, std::span<const Vec3> targets,
             std::span<const Vec3> scales = {}, const LwrFit& fit = {});

Json to_json(const Lwr& model);
Lwr parse_lwr(const JsonField& field);

}  // namespace cogil
