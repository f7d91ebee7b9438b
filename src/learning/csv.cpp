#include "learning/csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/files.h"
#include "core/read_file.h"

namespace cogil {
namespace {

constexpr std::array<const char*, 5> kColumns = {"t", "x", "y", "z", "grip"};

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t\r");
  return std::string(s.substr(first, last - first + 1));
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(std::string_view(line).substr(start, comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

bool parse_number(const std::string& text, double* out) {
  if (text.empty()) return false;
  const char* begin = text.data() + (text[0] == '+' ? 1 : 0);
  const auto [end, error] = std::from_chars(begin, text.data() + text.size(), *out);
  return error == std::errc() && end == text.data() + text.size() && std::isfinite(*out);
}

std::string column_name(std::size_t c) {
  return "column " + std::to_string(c + 1) + " (" + kColumns[c] + ")";
}

}  // namespace

Demonstration parse_demonstration_csv(const std::string& csv_text, const std::string& where,
                                      const Json& meta, const std::string& meta_where) {
  if (!meta.is_object()) JsonField(meta, meta_where).fail("is not a demonstration object");
  if (meta.contains("samples"))
    throw_input_error(meta_where, "samples", "",
                      "must not be given: the samples come from " + where);
  Json samples = Json::array();
  std::istringstream in(csv_text);
  std::string line;
  double last_t = -INFINITY;
  bool first_line = true;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    const std::string at = where + ":" + std::to_string(number);
    const std::vector<std::string> f = fields(content);
    double probe;
    if (first_line && !parse_number(f[0], &probe)) {  // a header
      first_line = false;
      for (std::size_t c = 0; c < kColumns.size(); ++c) {
        std::string name = c < f.size() ? f[c] : "";
        std::transform(name.begin(), name.end(), name.begin(), ::tolower);
        if (name != kColumns[c])
          throw_input_error(at, "column " + std::to_string(c + 1), "'" + name + "'",
                            "is not the header 't,x,y,z,grip'");
      }
      if (f.size() != kColumns.size())
        throw_input_error(at, "header", std::to_string(f.size()) + " columns", "expected 5");
      continue;
    }
    first_line = false;
    if (f.size() != kColumns.size())
      throw_input_error(at, "", std::to_string(f.size()) + " columns", "expected 5 (t,x,y,z,grip)");
    std::array<double, 5> v{};
    for (std::size_t c = 0; c < kColumns.size(); ++c)
      if (!parse_number(f[c], &v[c]))
        throw_input_error(at, column_name(c), "'" + f[c] + "'", "is not a finite number");
    if (v[4] != 0 && v[4] != 1)
      throw_input_error(at, column_name(4), "'" + f[4] + "'", "is not 0 (open) or 1 (closed)");
    if (v[0] <= last_t)
      throw_input_error(at, column_name(0), "'" + f[0] + "'",
                        "is not after the previous sample's time (time must increase)");
    last_t = v[0];
    samples.push_back(
        {{"t", v[0]}, {"hand", {v[1], v[2], v[3]}}, {"grip", static_cast<int>(v[4])}});
  }
  if (samples.size() < 2)
    throw_input_error(where, "", std::to_string(samples.size()) + " samples", "are fewer than two");
  Json whole = meta;
  whole["samples"] = std::move(samples);
  return parse_demonstration(whole, meta_where);
}

Demonstration read_demonstration_csv(const std::string& csv_path, const std::string& meta_path) {
  std::string meta = meta_path;
  if (meta.empty()) {
    const auto dot = csv_path.rfind('.');
    const auto slash = csv_path.rfind('/');
    const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    meta = (has_ext ? csv_path.substr(0, dot) : csv_path) + ".json";
  }
  return parse_demonstration_csv(read_file_contents(csv_path), csv_path, read_json_file(meta),
                                 meta);
}

}  // namespace cogil
