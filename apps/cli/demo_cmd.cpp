// `cogil demo`: the guided demonstration (demo/guided_demo.h).
#include "apps/cli/common.h"
#include "demo/guided_demo.h"

namespace cogil::cli {

void add_demo_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>("out/demo");
  CLI::App* cmd = app.add_subcommand("demo", "The guided demonstration of the whole system");
  cmd->add_option("--dir", *dir, "Where the demo writes its library and files")
      ->capture_default_str();
  cmd->callback([dir] { run_guided_demo(*dir); });
}

}  // namespace cogil::cli
