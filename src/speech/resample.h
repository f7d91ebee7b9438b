// speech: sample-rate conversion for the recogniser's 16 kHz input.
#pragma once

#include <cstdint>
#include <vector>

namespace cogil {

// Band-limited resampling by a Kaiser-windowed sinc (cutoff 0.46 of the lower rate, about 80 dB
// stop band), evaluated from a finely tabulated kernel so any pair of rates works.
std::vector<std::int16_t> resample(const std::vector<std::int16_t>& in, int from_hz, int to_hz);

}  // namespace cogil
