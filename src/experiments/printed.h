// experiments: the numbers Chapter IV prints (data/experiments/printed.json), beside which the
// experiments put their own.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

namespace cogil {

// A column of Table 25 or 26: the scores of one demonstration set.
struct PrintedScores {
  std::string source;  // "Table 25"
  std::string set;     // data/demos/<set>
  std::string arm;     // "" = both
  std::string label;
  std::vector<double> pre, internal, post;
};

struct PrintedNumbers {
  std::vector<PrintedScores> tables25_26;
  std::map<std::string, std::array<double, 4>>
      table15;  // "1-L1": reaching, pushing, encoder, Kinect
  std::array<double, 4> table15_average{};
  std::array<double, 2> fig64_offset_xz{};   // the mean from the box's centre, cm
  std::array<double, 3> fig64_covariance{};  // cm^2: xx, xz, zz
  double table16_ratio = 0;                  // error with / without the compensator
  double table17_criterion = 0;              // the similarity criterion
  double table17_goal = 0;                   // what the dissertation reaches
  std::vector<double> table17_ratios, table18_ratios;
};

// Reads and validates `file`; a missing or malformed entry is an InputError naming the file and
// the key.
PrintedNumbers read_printed(const std::string& file);

// data_path("experiments/printed.json"), read once.
const PrintedNumbers& printed();

}  // namespace cogil
