#include <cstdio>

#include "apps/cli/common.h"
#include "core/error.h"
#include "memory/behavior_report.h"
#include "memory/library.h"

namespace cogil::cli {

void add_library_command(CLI::App& app) {
  struct Options {
    std::string library, add, remove;
    int pre = 0, internal = 0, post = 0;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("library", "List the behavior library, add or remove one");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  auto* add = cmd->add_option("--add", options->add, "Store a behavior by hand (Experiment 2)");
  cmd->add_option("--pre", options->pre, "Pre-condition of Table 1 (0-4)")->needs(add);
  cmd->add_option("--internal", options->internal, "Internal constraint of Table 1 (0-3)")
      ->needs(add);
  cmd->add_option("--post", options->post, "Post-result of Table 1 (0-4)")->needs(add);
  cmd->add_option("--remove", options->remove, "Delete a behavior")->excludes(add);
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    BehaviorLibrary library(options->library);
    Json report;
    if (!options->add.empty()) {
      Behavior b;
      b.name = options->add;
      const std::string where = options->library + ": behavior '" + b.name + "'";
      b.pre = parse_condition(options->pre, where, "pre");
      b.internal = parse_internal(options->internal, where, "internal");
      b.post = parse_condition(options->post, where, "post");
      b.source = "manual";
      report["added"] = to_json(library.store(b));
    }
    if (!options->remove.empty()) {
      if (!library.remove(options->remove))
        throw_input_error(options->library, "--remove", "'" + options->remove + "'",
                          "is not in the library");
      report["removed"] = options->remove;
    }
    const auto behaviors = library.behaviors();
    report["library"] = options->library;
    report["behaviors"] = behaviors_json(behaviors);
    report["compensator"] = Json::array();
    for (Arm arm : kArms) {
      const Compensation c = library.compensation(arm);
      report["compensator"].push_back({{"arm", to_string(arm)},
                                       {"error", {c.error.x(), c.error.y(), c.error.z()}},
                                       {"threshold", c.threshold}});
    }
    if (options->json) return print_json(report);
    if (report.contains("added")) std::cout << "stored '" << options->add << "'\n";
    if (report.contains("removed")) std::cout << "removed '" << options->remove << "'\n";
    std::cout << behavior_table(behaviors);
    for (Arm arm : kArms) {
      const Compensation c = library.compensation(arm);
      std::printf("compensator, %s arm: error (%.2f, %.2f, %.2f) cm, threshold %.1f cm\n",
                  to_string(arm), c.error.x(), c.error.y(), c.error.z(), c.threshold);
    }
  });
}

}  // namespace cogil::cli
