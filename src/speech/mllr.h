// speech: MLLR transforms of the acoustic model's Gaussian means (mu' = A mu + b per feature
// stream; Leggetter and Woodland 1995) as a value: read from and written as PocketSphinx's -mllr
// text, composed, and the shift estimated on the calibration voices that every recogniser applies
// unless told not to (README "Speech").
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace cogil {

struct MllrStream {
  Eigen::MatrixXd a;         // n x n
  Eigen::VectorXd b;         // n
  Eigen::VectorXd variance;  // n scales of the variances; PocketSphinx reads and ignores them
};

// One regression class (PocketSphinx applies one), one entry per feature stream.
struct MllrTransform {
  std::vector<MllrStream> streams;
};

// PocketSphinx's -mllr text: classes (1), streams, then per stream its length n, the n rows of A,
// b and the variance scales. Throws std::runtime_error naming what is wrong.
MllrTransform parse_mllr(const std::string& text);
std::string to_text(const MllrTransform& t);

// `outer` after `inner`: A = A_o A_i, b = A_o b_i + b_o (the variance scales multiply). The
// streams must agree in number and length (std::runtime_error otherwise).
MllrTransform compose(const MllrTransform& outer, const MllrTransform& inner);

// The shift (A = I) of the en-us model's means that estimate_mllr finds on the calibration voices'
// clean commands, three of every four covering sentences (test_set.h; re-estimated and compared by
// Generalize.TheCalibrationVoicesShiftIsWhatTheirCommandsGive). Synthesized speech sits off the
// model's means in its spectral tilt (c0, c4 and c7 move by 3-5).
const MllrTransform& calibration_voices_shift();
// Its -mllr text: RecognizerOptions' default transform.
const std::string& calibration_voices_mllr();

}  // namespace cogil
