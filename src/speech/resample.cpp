#include "speech/resample.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

namespace cogil {
namespace {

constexpr int kZeroCrossings = 32;  // of the sinc, on each side
constexpr double kKaiserBeta = 8.0;
constexpr long kMaxPhases = 4096;  // rate pairs needing more phases round the output time

// The modified Bessel function I0 by its power series (30 terms: exact to double precision
// for the arguments a Kaiser window with beta 8 needs, and much faster than std::cyl_bessel_i).
double bessel_i0(double x) {
  double term = 1, sum = 1;
  for (int k = 1; k < 30; ++k) {
    term *= (x / (2 * k)) * (x / (2 * k));
    sum += term;
  }
  return sum;
}

// Kaiser-windowed sinc at u zero crossings from its centre.
double kernel(double u) {
  if (std::abs(u) >= kZeroCrossings) return 0.0;
  const double r = u / kZeroCrossings;
  static const double i0_beta = bessel_i0(kKaiserBeta);
  const double window = bessel_i0(kKaiserBeta * std::sqrt(1.0 - r * r)) / i0_beta;
  return u == 0.0 ? window : window * std::sin(std::numbers::pi * u) / (std::numbers::pi * u);
}

}  // namespace

std::vector<std::int16_t> resample(const std::vector<std::int16_t>& in, int from_hz, int to_hz) {
  if (from_hz == to_hz || in.empty()) return in;
  // Output sample n sits at input time n * from / to = n * step_num / phases (reduced ratio); its
  // fractional part takes one of `phases` values, each with its own precomputed filter.
  const long g = std::gcd(from_hz, to_hz);
  long phases = to_hz / g, step_num = from_hz / g;
  if (phases > kMaxPhases) {  // approximate the ratio to a nearby one with fewer phases
    step_num = std::lround(static_cast<double>(step_num) * kMaxPhases / phases);
    phases = kMaxPhases;
  }
  // Cutoff just under half the lower rate, in cycles per input sample.
  const double cutoff = 0.475 * std::min(1.0, static_cast<double>(to_hz) / from_hz);
  const double scale = 2.0 * cutoff;  // zero crossings per input sample
  const int half = static_cast<int>(std::ceil(kZeroCrossings / scale));
  const int taps = 2 * half;  // input samples floor(t) - half + 1 ... floor(t) + half
  // Each phase's filter is computed when an output sample first needs it: a short input at a rate
  // pair of many phases costs only the phases it uses (up to 4096 x 810 taps otherwise).
  std::vector<long> row_of(static_cast<std::size_t>(phases), -1);
  std::vector<float> bank;
  auto filter = [&](long p) -> const float* {
    long& row = row_of[static_cast<std::size_t>(p)];
    if (row < 0) {
      row = static_cast<long>(bank.size()) / taps;
      const double frac = static_cast<double>(p) / phases;
      for (int k = 0; k < taps; ++k)
        bank.push_back(static_cast<float>(scale * kernel((frac + half - 1 - k) * scale)));
    }
    return &bank[static_cast<std::size_t>(row * taps)];
  };
  const auto n_in = static_cast<long>(in.size());
  const auto n_out = static_cast<std::size_t>(n_in * phases / step_num);
  bank.reserve(std::min(n_out, static_cast<std::size_t>(phases)) * static_cast<std::size_t>(taps));
  std::vector<std::int16_t> out(n_out);
  for (std::size_t n = 0; n < n_out; ++n) {
    const long position = static_cast<long>(n) * step_num;
    const long base = position / phases - half + 1;
    const float* h = filter(position % phases);
    float sum = 0;
    if (base >= 0 && base + taps <= n_in) {
      for (int k = 0; k < taps; ++k) sum += h[k] * in[static_cast<std::size_t>(base + k)];
    } else {  // near the ends: samples outside the signal are zero
      for (int k = 0; k < taps; ++k)
        if (base + k >= 0 && base + k < n_in) sum += h[k] * in[static_cast<std::size_t>(base + k)];
    }
    out[n] = static_cast<std::int16_t>(std::clamp(std::lround(sum), -32768L, 32767L));
  }
  return out;
}

}  // namespace cogil
