// learning: dynamic time warping (DTW) between multi-dimensional sequences, and path helpers.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "core/types.h"

namespace cogil {

// A multi-dimensional sequence: one column per time sample (dimensions x samples).
using Sequence = Eigen::MatrixXd;

// Scratch rows for dtw(); reused across calls, it allocates only when a longer sequence arrives.
struct DtwWorkspace {
  std::vector<double> rows, cost, a_by_dim, b_by_dim;
};

inline constexpr std::size_t kNoWindow = 0;

// Time-normalized DTW of Sakoe and Chiba (1978), symmetric form: the local cost is the squared
// Euclidean distance between samples (as in the UCR suite: no square root per cell), diagonal
// steps count twice, and the accumulated cost is divided by n + m, the weight of every warping
// path. The result is the square root of that: the RMS distance between matched samples, in the
// samples' unit (cm for hand paths). Because each sample of both sequences weighs the same, it
// approximates a continuous-time integral: resampling either sequence in time (another sample
// count, the same curve) changes it only by the discretization error, and the feature scores
// remove even that by resampling every demonstration to one count first.
// `window` is a Sakoe-Chiba band half-width in samples of the longer sequence, measured around
// the diagonal joining (0,0) to (n-1,m-1); kNoWindow means unconstrained. Symmetric in a and b,
// zero for dtw(a, a). Two rolling rows; with a workspace, no heap allocation once it is grown.
// Throws std::invalid_argument when the dimensions differ or a sequence is empty.
double dtw(const Eigen::Ref<const Sequence>& a, const Eigen::Ref<const Sequence>& b,
           std::size_t window = kNoWindow, DtwWorkspace* workspace = nullptr);

// dtw() of two pairs at once, a0 with b0 and a1 with b1, where a1 has a0's shape and b1 b0's:
// the two lanes of one SSE2 register run the arithmetic dtw() runs for each, so each result is
// dtw()'s bit for bit, in about the time of one call. Its scratch is per thread (no heap
// allocation once grown). std::invalid_argument as dtw(), and when the pairs' shapes differ.
std::array<double, 2> dtw_two(const Eigen::Ref<const Sequence>& a0,
                              const Eigen::Ref<const Sequence>& b0,
                              const Eigen::Ref<const Sequence>& a1,
                              const Eigen::Ref<const Sequence>& b1, std::size_t window = kNoWindow);

// The hand path of a demonstration as a 3 x N sequence.
Eigen::Matrix3Xd hand_path(const Demonstration& demonstration);

// `count` samples uniform in time from t.front() to t.back(), by linear interpolation.
Eigen::Matrix3Xd resample(const std::vector<Sample>& samples, std::size_t count);

// `count` samples uniform in the sample index (for sequences without time stamps).
Sequence resample(const Eigen::Ref<const Sequence>& path, std::size_t count);

}  // namespace cogil
