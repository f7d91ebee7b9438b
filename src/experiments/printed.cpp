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

// A table's or figure's entry, which must name its `source`.
JsonField entry(const JsonField& parent, const std::string& key) {
  const JsonField e = parent.at(key);
  e.at("source").string();
  return e;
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
  const JsonField t15 = entry(root, "table15");
  const JsonField pushes = t15.at("pushes");
  for (const auto& item : pushes.json().items())
    p.table15[item.key()] = fixed<4>(pushes.at(item.key()));
  p.table15_average = fixed<4>(t15.at("average"));
  const JsonField fig64 = entry(root, "fig64");
  const std::array<double, 2> mean = fixed<2>(fig64.at("mean_xz_cm"));
  const std::array<double, 2> centre = fixed<2>(fig64.at("box_centre_xz_cm"));
  p.fig64_offset_xz = {mean[0] - centre[0], mean[1] - centre[1]};
  p.fig64_covariance = fixed<3>(fig64.at("covariance_xx_xz_zz_cm2"));
  const JsonField t16 = entry(root, "table16");
  p.table16_ratio = t16.at("average_ratio").non_negative();
  const JsonField t17 = entry(root, "table17");
  p.table17_criterion = t17.at("criterion").non_negative();
  p.table17_goal = t17.at("goal").non_negative();
  p.table17_ratios = numbers(t17.at("ratios"));
  const JsonField t18 = entry(root, "table18");
  p.table18_ratios = numbers(t18.at("ratios"));
  return p;
}

const PrintedNumbers& printed() {
  static const PrintedNumbers numbers = read_printed(data_path("experiments/printed.json"));
  return numbers;
}

}  // namespace cogil
