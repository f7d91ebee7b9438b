#include "speech/mllr.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace cogil {

namespace {

double number(std::istringstream& in, const char* what) {
  double v = 0;
  if (!(in >> v) || !std::isfinite(v))
    throw std::runtime_error(std::string("MLLR transform: no ") + what);
  return v;
}

// A count: a whole number in [lo, hi].
int count(std::istringstream& in, const char* what, int lo, int hi) {
  const double v = number(in, what);
  if (v != std::floor(v) || v < lo || v > hi)
    throw std::runtime_error(std::string("MLLR transform: bad ") + what);
  return static_cast<int>(v);
}

}  // namespace

MllrTransform parse_mllr(const std::string& text) {
  std::istringstream in(text);
  if (count(in, "class count", 1, 64) != 1)
    throw std::runtime_error("MLLR transform: not one regression class");
  const int streams = count(in, "stream count", 1, 8);
  MllrTransform t;
  for (int s = 0; s < streams; ++s) {
    const Eigen::Index n = count(in, "stream length", 1, 128);
    MllrStream m{Eigen::MatrixXd(n, n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (Eigen::Index r = 0; r < n; ++r)
      for (Eigen::Index c = 0; c < n; ++c) m.a(r, c) = number(in, "matrix entry");
    for (Eigen::Index r = 0; r < n; ++r) m.b[r] = number(in, "shift");
    for (Eigen::Index r = 0; r < n; ++r) m.variance[r] = number(in, "variance scale");
    t.streams.push_back(std::move(m));
  }
  std::string rest;
  if (in >> rest) throw std::runtime_error("MLLR transform: more after its last stream");
  return t;
}

std::string to_text(const MllrTransform& t) {
  std::string out = "1\n" + std::to_string(t.streams.size()) + "\n";
  char buf[32];
  const auto row = [&](auto&& values) {
    for (Eigen::Index i = 0; i < values.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%.9g ", values[i]);
      out += buf;
    }
    out += "\n";
  };
  for (const MllrStream& s : t.streams) {
    out += std::to_string(s.b.size()) + "\n";
    for (Eigen::Index r = 0; r < s.a.rows(); ++r) row(s.a.row(r));
    row(s.b);
    row(s.variance);
  }
  return out;
}

MllrTransform compose(const MllrTransform& outer, const MllrTransform& inner) {
  if (outer.streams.size() != inner.streams.size())
    throw std::runtime_error("MLLR transforms of different stream counts");
  MllrTransform t;
  for (std::size_t s = 0; s < outer.streams.size(); ++s) {
    const MllrStream &o = outer.streams[s], &i = inner.streams[s];
    if (o.b.size() != i.b.size()) throw std::runtime_error("MLLR streams of different lengths");
    t.streams.push_back({o.a * i.a, o.a * i.b + o.b, o.variance.cwiseProduct(i.variance)});
  }
  return t;
}

const MllrTransform& calibration_voices_shift() {
  static const MllrTransform shift = [] {
    constexpr std::array<std::array<double, 13>, 3> b = {{
        {-4.268059, -0.642430, 0.375602, -0.981214, 4.902908, 0.104146, -0.807144, 3.133783,
         -0.747741, 2.826568, -2.408601, 1.137354, 1.239552},
        {0.518969, 0.079812, 0.272297, -0.162999, -0.085493, -0.297586, 0.416517, 0.650853,
         0.238226, -0.268742, -0.814914, -0.420282, -0.288243},
        {-0.008866, 0.007817, -0.099782, -0.019960, -0.274835, -0.064458, 0.300344, -0.185072,
         -0.009776, -0.040690, 0.203525, 0.184594, -0.161528},
    }};
    MllrTransform t;
    for (const auto& stream : b)
      t.streams.push_back({Eigen::MatrixXd::Identity(13, 13),
                           Eigen::Map<const Eigen::VectorXd>(stream.data(), 13),
                           Eigen::VectorXd::Ones(13)});
    return t;
  }();
  return shift;
}

const std::string& calibration_voices_mllr() {
  static const std::string text = to_text(calibration_voices_shift());
  return text;
}

}  // namespace cogil
