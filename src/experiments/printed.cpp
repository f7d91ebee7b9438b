#include "experiments/printed.h"

#include "core/files.h"
#include "core/json_field.h"

namespace cogil {

namespace {

std::vector<double> numbers(const JsonField& f) {
  std::vector<double> out;
  for (std::size_t i = 0; i < f.size(); ++i) out.push_back(f.at(i).number());
  return out;
}

template <std::size_t N>
std::array<double, N> fixed(const JsonField& f) {
  if (f.size() != N) f.fail("does not hold " + std::to_string(N) + " numbers");
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = f.at(i).number();
  return out;
}

}  // namespace

PrintedNumbers read_printed(const std::string& file) {
  const Json json = read_json_file(file);
  const JsonField root(json, file);
  PrintedNumbers p;
  const JsonField scores = root.at("tables25_26");
  for (std::size_t i = 0; i < scores.size(); ++i) {
    const JsonField s = scores.at(i);
    p.tables25_26.push_back({s.at("source").string(), s.at("set").string(), s.at("arm").string(),
                             s.at("label").string(), numbers(s.at("pre")),
                             numbers(s.at("internal")), numbers(s.at("post"))});
  }
  const JsonField t15 = root.at("table15");
  t15.at("source").string();
  for (const auto& [id, row] : t15.at("pushes").json().items())
    p.table15[id] = fixed<4>(t15.at("pushes").at(id));
  p.table15_average = fixed<4>(t15.at("average"));
  const JsonField fig64 = root.at("fig64");
  fig64.at("source").string();
  const std::array<double, 2> mean = fixed<2>(fig64.at("mean_xz_cm"));
  const std::array<double, 2> centre = fixed<2>(fig64.at("box_centre_xz_cm"));
  p.fig64_offset_xz = {mean[0] - centre[0], mean[1] - centre[1]};
  p.fig64_covariance = fixed<3>(fig64.at("covariance_xx_xz_zz_cm2"));
  const JsonField t16 = root.at("table16");
  t16.at("source").string();
  p.table16_ratio = t16.at("average_ratio").non_negative();
  const JsonField t17 = root.at("table17");
  t17.at("source").string();
  p.table17_criterion = t17.at("criterion").non_negative();
  p.table17_goal = t17.at("goal").non_negative();
  p.table17_ratios = numbers(t17.at("ratios"));
  const JsonField t18 = root.at("table18");
  t18.at("source").string();
  p.table18_ratios = numbers(t18.at("ratios"));
  return p;
}

const PrintedNumbers& printed() {
  static const PrintedNumbers numbers = read_printed(data_path("experiments/printed.json"));
  return numbers;
}

}  // namespace cogil
