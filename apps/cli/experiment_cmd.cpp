#include <filesystem>

#include "apps/cli/common.h"
#include "experiments/experiments.h"
#include "experiments/learning_experiments.h"
#include "core/error.h"
#include "experiments/experiment_1c.h"

namespace cogil::cli {

void add_experiment_command(CLI::App& app) {
  struct Options {
    std::string id, out = "out/experiments";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("experiment", "Re-run an experiment of Chapter IV");
  cmd->add_option("id", options->id, "1a, 1b, 1c, 2, 3a or 3b")->required();
  cmd->add_option("--out", options->out, "Folder for the tables")->capture_default_str();
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    if (std::filesystem::exists(options->out) && !std::filesystem::is_directory(options->out))
      throw_input_error(options->out, "--out", "'" + options->out + "'", "is a file, not a folder");
    const RobotModel robot = read_robot_model(default_robot_urdf());
    ExperimentTable table;
    if (options->id == "1a") {
      table = experiment_1a(robot);
    } else if (options->id == "1b") {
      table = experiment_1b(robot);
    } else if (options->id == "2") {
      table = experiment_2(robot);
    } else if (options->id == "3a") {
      table = experiment_3a(robot);
    } else if (options->id == "3b") {
      table = experiment_3b(robot);
    } else if (options->id == "1c") {
      const CompensatorExperiment e = experiment_1c(robot);
      table.id = "1c";
      table.rows = to_json(e)["rows"];
      table.summary = {{"mean_without_cm", e.mean_without},
                       {"mean_with_cm", e.mean_with},
                       {"error_left", e.ratio()}};
      table.markdown =
          "# Experiment 1C: the compensator (eqs 29-30, Table 16)\n\n"
          "| case | arm | error without (cm) | error with (cm) | left |\n|---|---|---|---|---|\n";
      table.csv = "case,arm,error_without_cm,error_with_cm,ratio\n";
      for (const CompensatorCase& c : e.cases) {
        char line[200];
        std::snprintf(line, sizeof line, "| %s | %s | %.2f | %.2f | %.1f %% |\n", c.id.c_str(),
                      to_string(c.arm), c.error_without, c.error_with, 100 * c.ratio());
        table.markdown += line;
        std::snprintf(line, sizeof line, "%s,%s,%.4f,%.4f,%.4f\n", c.id.c_str(), to_string(c.arm),
                      c.error_without, c.error_with, c.ratio());
        table.csv += line;
      }
      char total[160];
      std::snprintf(total, sizeof total,
                    "\nMean error %.2f cm without, %.2f cm with the compensator: %.1f %% left "
                    "(the dissertation: 19.9 %%).\n",
                    e.mean_without, e.mean_with, 100 * e.ratio());
      table.markdown += total;
    } else {
      throw_input_error("experiment", "id", "'" + options->id + "'",
                        "is not an experiment this build re-runs (1a, 1b, 1c, 2, 3a, 3b)");
    }
    write_tables(table, options->out);
    if (options->json)
      return print_json(
          {{"experiment", options->id}, {"rows", table.rows}, {"summary", table.summary}});
    std::cout << table.markdown;
  });
}

}  // namespace cogil::cli
