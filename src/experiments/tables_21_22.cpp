// Tables 21 and 22: Experiment 3B's feasibility and the rehearsal's success per box location and
// per obstacle size, ours beside the dissertation's as printed (data/experiments/table24.json).
#include "experiments/tables_21_22.h"

#include <map>

#include "core/files.h"

namespace cogil {
namespace {

struct Rates {
  int cases = 0, feasible = 0, right = 0;
  double feasibility() const { return cases ? 100.0 * feasible / cases : 0; }
  double irs() const { return cases ? 100.0 * right / cases : 0; }
};

// The printed row whose label starts with `label`: {feasibility, IRS success} in percent.
std::pair<std::string, std::string> printed(const Json& table, const std::string& label) {
  for (const Json& row : table.at("rows"))
    if (row.at("label").get<std::string>().rfind(label, 0) == 0)
      return {row.at("values").at(0).get<std::string>(), row.at("values").at(1).get<std::string>()};
  return {"", ""};
}

Table rates_table(const std::string& id, const std::string& title, const std::string& what,
                  const std::map<int, Rates>& groups, const Json& source,
                  const std::string& label_prefix) {
  Table t(id, title,
          {what, "cases", "feasibility %", "IRS success %", "dissertation feasibility",
           "dissertation IRS success"});
  for (const auto& [key, r] : groups) {
    const auto [feasibility, irs] = printed(source, label_prefix + std::to_string(key));
    t.add({std::to_string(key), r.cases, Cell(r.feasibility(), 2), Cell(r.irs(), 2), feasibility,
           irs});
  }
  t.notes = {
      "IRS success: the share of cases whose feasibility agrees with the dissertation's "
      "checked outcome (Appendix C's Correct/Wrong), as Table 21 counts it."};
  return t;
}

}  // namespace

std::vector<Table> tables_21_22(const std::vector<CaseOutcome>& outcomes) {
  std::map<int, Rates> by_location, by_size;
  for (const CaseOutcome& o : outcomes) {
    // "3B-6a-3": location 6, obstacle position a, size 3.
    const int location = o.id.at(3) - '0', size = o.id.back() - '0';
    for (Rates* r : {&by_location[location], &by_size[size]}) {
      ++r->cases;
      r->feasible += o.feasible;
      r->right += o.agrees;
    }
  }
  const Json printed_tables = read_json_file(data_path("experiments/table24.json"));
  return {rates_table("3b_table21", "Table 21: per box location", "location", by_location,
                      printed_tables.at("table21"), "Experiment 3B-"),
          rates_table("3b_table22", "Table 22: per obstacle size", "obstacle size", by_size,
                      printed_tables.at("table22"), "Obstacle ")};
}

}  // namespace cogil
