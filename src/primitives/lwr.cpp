#include "primitives/lwr.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace cogil {

const char* to_string(BasisKind kind) {
  return kind == BasisKind::gaussian ? "gaussian" : "von_mises";
}

namespace {

// Exponent e_j(x) of psi_j, its derivative, and the local input d_j(x) with its derivative.
struct Local {
  double e, de, d, dd;
};

inline Local local(BasisKind kind, double x, double c, double width) {
  if (kind == BasisKind::gaussian) {
    const double u = x - c;
    const double inv = 1.0 / (width * width);
    return {-0.5 * u * u * inv, -u * inv, u, 1.0};
  }
  const double s = std::sin(x - c);
  const double co = std::cos(x - c);
  return {width * (co - 1.0), -width * s, s, co};
}

}  // namespace

void Lwr::evaluate(double x, Vec3& value, Vec3& derivative) const {
  value.setZero();
  derivative.setZero();
  const int n = size();
  if (n == 0) return;
  // Subtracting the largest exponent keeps the normalised sum finite far outside the centres.
  double e_max = -std::numeric_limits<double>::infinity();
  for (int j = 0; j < n; ++j) e_max = std::max(e_max, local(kind, x, centers[j], widths[j]).e);
  double sum = 0, dsum = 0;
  Vec3 num = Vec3::Zero(), dnum = Vec3::Zero();
  for (int j = 0; j < n; ++j) {
    const Local l = local(kind, x, centers[j], widths[j]);
    const double psi = std::exp(l.e - e_max);
    const Vec3 w = offsets.row(j).transpose();
    const Vec3 a = slopes.row(j).transpose();
    const Vec3 m = w + l.d * a;
    sum += psi;
    dsum += psi * l.de;
    num += psi * m;
    dnum += psi * (l.de * m + l.dd * a);
  }
  value = num / sum;
  derivative = (dnum - value * dsum) / sum;
}

Vec3 Lwr::operator()(double x) const {
  Vec3 value, derivative;
  evaluate(x, value, derivative);
  return value;
}

LwrEvaluator::LwrEvaluator(const Lwr& model) : model_(&model) {
  const int n = model.size();
  if (model.kind != BasisKind::gaussian || n < 2 || n > kMaxRecurrence || !model.slopes.isZero(0))
    return;
  c0_ = model.centers[0];
  spacing_ = (model.centers[n - 1] - c0_) / (n - 1);
  const double h = model.widths[0];
  for (int j = 0; j < n; ++j)
    if (std::abs(model.centers[j] - c0_ - j * spacing_) > 1e-12 * std::abs(spacing_) ||
        std::abs(model.widths[j] - h) > 1e-12 * h)
      return;
  uniform_ = spacing_ > 0;
  a_ = 0.5 / (h * h);
  q_ = std::exp(-2 * a_ * spacing_ * spacing_);
  terms_.reserve(n);
  for (int j = 0; j < n; ++j)
    terms_.push_back({Lanes{1.0, model.offsets(j, 0), model.offsets(j, 1), model.offsets(j, 2)}});
}

int LwrEvaluator::nearest(double x) const {
  const int n = static_cast<int>(terms_.size());
  const double v = (x - c0_) / spacing_;
  return v <= 0 ? 0 : v >= n - 1 ? n - 1 : static_cast<int>(v + 0.5);
}

double LwrEvaluator::up(double x, int nearest) const {
  return std::exp(a_ * spacing_ * (2 * (x - (c0_ + nearest * spacing_)) - spacing_));
}

// A first DMP rollout spends a third of its instructions here: where the machine has AVX2, its
// clone takes the four lanes in one operation (without FMA, so the same bits as the baseline's).
__attribute__((target_clones("avx2", "default"))) Vec3 LwrEvaluator::sum(int nearest,
                                                                         double up) const {
  const int n = static_cast<int>(terms_.size());
  // psi relative to the nearest centre's (a common factor cancels in eq 68).
  Lanes sums = terms_[nearest].lanes;
  double psi = 1.0, r = up;  // r = psi_{j+1} / psi_j
  for (int j = nearest + 1; j < n; ++j, r *= q_) sums += (psi *= r) * terms_[j].lanes;
  psi = 1.0;
  r = q_ / up;  // psi_{j-1} / psi_j: the two first ratios multiply to q
  for (int j = nearest - 1; j >= 0; --j, r *= q_) sums += (psi *= r) * terms_[j].lanes;
  return Vec3(sums[1] / sums[0], sums[2] / sums[0], sums[3] / sums[0]);
}

Vec3 LwrEvaluator::operator()(double x) const {
  if (!uniform_) return (*model_)(x);
  const int j = nearest(x);
  return sum(j, up(x, j));
}

LwrWalk::LwrWalk(const LwrEvaluator& evaluator, double x0, double dx) : x_(x0), dx_(dx) {
  if (evaluator.uniform_) growth_ = std::exp(2 * evaluator.a_ * evaluator.spacing_ * dx);
}

Vec3 LwrWalk::next(const LwrEvaluator& e) {
  const double x = x_;
  x_ += dx_;
  if (!e.uniform_) return (*e.model_)(x);
  const int j = e.nearest(x);
  if (j == nearest_ && ++carried_ < kAnchorEvery) {
    up_ *= growth_;
  } else {  // taken afresh: the rounding of the products stays bounded, an underflow recovers
    nearest_ = j;
    carried_ = 0;
    up_ = e.up(x, j);
  }
  return e.sum(j, up_);
}

void Lwr::validate(const std::string& where, std::string_view part) const {
  const auto n = static_cast<Eigen::Index>(centers.size());
  const auto fail = [&](const std::string& field, const std::string& value,
                        const std::string& why) {
    throw_input_error(part.empty() ? where : where + ": " + std::string(part), field, value, why);
  };
  const auto wrong_count = [&](const char* field, Eigen::Index count) {
    fail(field, std::to_string(count), "entries, expected " + std::to_string(n));
  };
  if (widths.size() != n) wrong_count("widths", widths.size());
  if (offsets.rows() != n) wrong_count("offsets", offsets.rows());
  if (slopes.rows() != n) wrong_count("slopes", slopes.rows());
  for (Eigen::Index j = 0; j < n; ++j)
    if (!(widths[j] > 0) || !std::isfinite(widths[j]))
      fail("widths[" + std::to_string(j) + "]", std::to_string(widths[j]),
           "is not a positive width");
  if (!centers.allFinite() || !offsets.allFinite() || !slopes.allFinite())
    fail("centers/offsets/slopes", "", "are not all finite");
}

Lwr basis_with_centers(BasisKind kind, const Eigen::VectorXd& centers, double overlap) {
  if (!(overlap > 0 && overlap < 1))
    throw_input_error("basis", "overlap", std::to_string(overlap), "is not in (0, 1)");
  Lwr model;
  model.kind = kind;
  model.centers = centers;
  const auto n = centers.size();
  model.widths.resize(n);
  model.offsets = BasisWeights::Zero(n, 3);
  model.slopes = BasisWeights::Zero(n, 3);
  for (Eigen::Index j = 0; j < n; ++j) {
    double gap = n == 1 ? 1.0 : std::abs(centers[j + (j + 1 < n ? 1 : -1)] - centers[j]);
    if (kind == BasisKind::von_mises && n == 1) gap = std::numbers::pi;
    if (!(gap > 0)) throw_input_error("basis", "centers", "", "are not distinct");
    // psi_j(c_j + gap) = overlap.
    model.widths[j] = kind == BasisKind::gaussian ? gap / std::sqrt(-2.0 * std::log(overlap))
                                                  : std::log(overlap) / (std::cos(gap) - 1.0);
  }
  return model;
}

Lwr gaussian_basis(int count, double lo, double hi, double overlap) {
  if (count < 1) throw_input_error("basis", "count", std::to_string(count), "is below 1");
  if (!(hi > lo)) throw_input_error("basis", "range", std::to_string(hi - lo), "is not positive");
  Eigen::VectorXd c = Eigen::VectorXd::LinSpaced(count, lo, hi);
  if (count == 1) c[0] = 0.5 * (lo + hi);
  Lwr model = basis_with_centers(BasisKind::gaussian, c, overlap);
  if (count == 1) model.widths[0] = hi - lo;
  return model;
}

Lwr von_mises_basis(int count, double overlap) {
  if (count < 1) throw_input_error("basis", "count", std::to_string(count), "is below 1");
  Eigen::VectorXd c(count);
  for (int j = 0; j < count; ++j) c[j] = 2.0 * std::numbers::pi * j / count;
  return basis_with_centers(BasisKind::von_mises, c, overlap);
}

namespace {

constexpr double kNoSupport = 1e-12;

void fit_batch(Lwr& model, std::span<const double> inputs, std::span<const Vec3> targets,
               std::span<const Vec3> scales, double regularization, bool slopes) {
  const int n = model.size();
  const int unknowns = slopes ? 2 * n : n;
  // Row k of the design matrix: psi_j / sum psi and psi_j d_j / sum psi for every j.
  Eigen::MatrixXd design(static_cast<Eigen::Index>(inputs.size()), unknowns);
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    const auto row = static_cast<Eigen::Index>(k);
    double e_max = -std::numeric_limits<double>::infinity();
    for (int j = 0; j < n; ++j)
      e_max = std::max(e_max, local(model.kind, inputs[k], model.centers[j], model.widths[j]).e);
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      const Local l = local(model.kind, inputs[k], model.centers[j], model.widths[j]);
      const double psi = std::exp(l.e - e_max);
      design(row, j) = psi;
      if (slopes) design(row, n + j) = psi * l.d;
      sum += psi;
    }
    design.row(row) /= sum;
  }
  for (int i = 0; i < 3; ++i) {
    Eigen::MatrixXd scaled = design;
    Eigen::VectorXd y(design.rows());
    for (Eigen::Index k = 0; k < design.rows(); ++k) {
      const double s = scales.empty() ? 1.0 : scales[static_cast<std::size_t>(k)][i];
      scaled.row(k) *= s;
      y[k] = targets[static_cast<std::size_t>(k)][i];
    }
    Eigen::MatrixXd normal = scaled.transpose() * scaled;
    const double mean_diagonal = normal.diagonal().mean();
    normal.diagonal() = normal.diagonal() * (1 + regularization) +
                        Eigen::VectorXd::Constant(unknowns, kNoSupport * mean_diagonal + 1e-300);
    const Eigen::VectorXd theta = normal.ldlt().solve(scaled.transpose() * y);
    model.offsets.col(i) = theta.head(n);
    if (slopes) model.slopes.col(i) = theta.tail(n);
  }
}

void fit_per_field(Lwr& model, std::span<const double> inputs, std::span<const Vec3> targets,
                   std::span<const Vec3> scales, double regularization, bool slopes) {
  const int n = model.size();
  for (int j = 0; j < n; ++j) {
    // Normal equations [A00 A01; A01 A11] [w; a] = [b0; b1] per axis.
    Vec3 a00 = Vec3::Zero(), a01 = Vec3::Zero(), a11 = Vec3::Zero();
    Vec3 b0 = Vec3::Zero(), b1 = Vec3::Zero();
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const Local l = local(model.kind, inputs[k], model.centers[j], model.widths[j]);
      const double psi = std::exp(l.e);
      const Vec3 s = scales.empty() ? Vec3::Ones() : scales[k];
      const Vec3 ps2 = psi * s.cwiseProduct(s);
      a00 += ps2;
      a01 += l.d * ps2;
      a11 += l.d * l.d * ps2;
      const Vec3 psy = psi * s.cwiseProduct(targets[k]);
      b0 += psy;
      b1 += l.d * psy;
    }
    for (int i = 0; i < 3; ++i) {
      if (a00[i] < kNoSupport) continue;  // no data under this field: leave it at zero
      const double m00 = a00[i] * (1 + regularization);
      const double m11 = a11[i] * (1 + regularization);
      const double det = m00 * m11 - a01[i] * a01[i];
      if (!slopes || det <= 1e-12 * m00 * m11 || m11 <= 0) {
        model.offsets(j, i) = b0[i] / m00;  // one input value only: constant model
        continue;
      }
      model.offsets(j, i) = (m11 * b0[i] - a01[i] * b1[i]) / det;
      model.slopes(j, i) = (m00 * b1[i] - a01[i] * b0[i]) / det;
    }
  }
}

}  // namespace

void fit_lwr(Lwr& model, std::span<const double> inputs, std::span<const Vec3> targets,
             std::span<const Vec3> scales, const LwrFit& fit) {
  if (inputs.size() != targets.size() || (!scales.empty() && scales.size() != inputs.size()))
    throw_input_error("fit_lwr", "samples", std::to_string(targets.size()),
                      "targets do not match " + std::to_string(inputs.size()) + " inputs");
  if (!(fit.regularization >= 0))
    throw_input_error("fit_lwr", "regularization", std::to_string(fit.regularization),
                      "is negative");
  model.offsets = BasisWeights::Zero(model.size(), 3);
  model.slopes = BasisWeights::Zero(model.size(), 3);
  if (inputs.empty() || model.size() == 0) return;
  if (fit.solver == LwrFit::Solver::batch)
    fit_batch(model, inputs, targets, scales, fit.regularization, fit.slopes);
  else
    fit_per_field(model, inputs, targets, scales, fit.regularization, fit.slopes);
}

namespace {
Json weights_json(const BasisWeights& w) {
  Json rows = Json::array();
  for (Eigen::Index j = 0; j < w.rows(); ++j) rows.push_back({w(j, 0), w(j, 1), w(j, 2)});
  return rows;
}
BasisWeights parse_weights(const JsonField& field) {
  BasisWeights w(static_cast<Eigen::Index>(field.size()), 3);
  for (std::size_t j = 0; j < field.size(); ++j)
    w.row(static_cast<Eigen::Index>(j)) = field.at(j).vec3().transpose();
  return w;
}
Eigen::VectorXd parse_vector(const JsonField& field) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(field.size()));
  for (std::size_t j = 0; j < field.size(); ++j)
    v[static_cast<Eigen::Index>(j)] = field.at(j).number();
  return v;
}
}  // namespace

Json to_json(const Lwr& model) {
  return {{"kind", to_string(model.kind)},
          {"centers", std::vector<double>(model.centers.begin(), model.centers.end())},
          {"widths", std::vector<double>(model.widths.begin(), model.widths.end())},
          {"offsets", weights_json(model.offsets)},
          {"slopes", weights_json(model.slopes)}};
}

Lwr parse_lwr(const JsonField& field) {
  Lwr model;
  const JsonField kind = field.at("kind");
  const std::string name = kind.string();
  if (name == "gaussian")
    model.kind = BasisKind::gaussian;
  else if (name == "von_mises")
    model.kind = BasisKind::von_mises;
  else
    kind.fail("is not gaussian or von_mises");
  model.centers = parse_vector(field.at("centers"));
  model.widths = parse_vector(field.at("widths"));
  model.offsets = parse_weights(field.at("offsets"));
  model.slopes = parse_weights(field.at("slopes"));
  model.validate(field.file() + (field.path().empty() ? "" : ": " + field.path()));
  return model;
}

}  // namespace cogil
