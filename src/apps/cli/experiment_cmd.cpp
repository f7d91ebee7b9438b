#include "apps/cli/common.h"
#include "apps/experiments.h"
#include "core/error.h"

namespace cogil::cli {

void add_experiment_command(CLI::App& app) {
  struct Options {
    std::string id, out = "out/experiments";
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("experiment", "Re-run an experiment of Chapter IV");
  cmd->add_option("id", options->id, "3a or 3b")->required();
  cmd->add_option("--out", options->out, "Folder for the tables")->capture_default_str();
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    const RobotModel robot = read_robot_model(default_robot_urdf());
    ExperimentTable table;
    if (options->id == "3a") {
      table = experiment_3a(robot);
    } else if (options->id == "3b") {
      table = experiment_3b(robot);
    } else {
      throw_input_error("experiment", "id", "'" + options->id + "'",
                        "is not an experiment this build re-runs (3a, 3b)");
    }
    write_tables(table, options->out);
    if (options->json)
      return print_json({{"experiment", options->id}, {"rows", table.rows}, {"summary", table.summary}});
    std::cout << table.markdown;
  });
}

}  // namespace cogil::cli
