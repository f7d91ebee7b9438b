// experiments: Experiments 3A and 3B (Chapter IV) re-run from the settings in data/experiments/.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/files.h"
#include "core/json_field.h"
#include "executive/executive.h"

namespace cogil {

// The library of Experiment 3: Table 4's behaviors with "starting" and "ending".
std::vector<Behavior> experiment_behaviors();

struct ExperimentTable {
  std::string id;
  Json rows = Json::array();
  std::string markdown;
  std::string csv;
  std::map<std::string, std::string> more_csv;  // tables of their own shape: <id>_<key>.csv
  Json summary;
};

ExperimentTable experiment_3a(const RobotModel& robot);
ExperimentTable experiment_3b(const RobotModel& robot);

// Writes <dir>/<id>.md, <dir>/<id>.csv and <dir>/<id>_<key>.csv for each of more_csv.
void write_tables(const ExperimentTable& table, const std::string& dir);

}  // namespace cogil
