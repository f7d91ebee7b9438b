// experiments: Tables 21 and 22 of Experiment 3B (feasibility and the rehearsal's success per
// location and per obstacle size), beside the dissertation's.
#pragma once

#include <string>
#include <vector>

#include "experiments/table.h"

namespace cogil {

struct CaseOutcome {
  std::string id;  // "3B-6a-3"
  bool feasible = false;
  bool agrees = false;  // feasibility as the dissertation's checked outcome
};

std::vector<Table> tables_21_22(const std::vector<CaseOutcome>& outcomes);

}  // namespace cogil
