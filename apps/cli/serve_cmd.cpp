// `cogil serve --library DB --scene FILE [--port 8080]`: the dashboard (apps/dashboard.h).
#include <atomic>
#include <chrono>
#include <thread>

#include "apps/cli/common.h"
#include "core/error.h"
#include "core/files.h"
#include "memory/library.h"
#include "server/dashboard.h"

namespace cogil::cli {

void add_serve_command(CLI::App& app) {
  struct Options {
    DashboardOptions dashboard;
    std::string host = "127.0.0.1";
    int port = 8080;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "serve", "The dashboard: status, behavior library, graph, rehearsal view (HTTP)");
  cmd->add_option("--library", options->dashboard.library, "The library file (SQLite)")->required();
  cmd->add_option("--scene", options->dashboard.scene, "The scene file (JSON)")->required();
  cmd->add_option("--robot", options->dashboard.robot,
                  "The robot: a URDF or a robot description (.json)");
  cmd->add_option("--figures", options->dashboard.figures,
                  "A folder of figures (PNG, SVG) to show, as `make figures` writes out/figures");
  cmd->add_option("--host", options->host, "Address to listen on (default 127.0.0.1)");
  cmd->add_option("--port", options->port, "Port (default 8080; 0: any free one)")
      ->check(CLI::Range(0, 65535));
  cmd->callback([options] {
    read_scene(options->dashboard.scene);  // bad files are bad input before serving
    BehaviorLibrary library(options->dashboard.library);
    std::atomic<int> port{0};
    std::atomic<bool> stop{false};
    std::thread announce([&] {
      while (port == 0 && !stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (port) std::cerr << "dashboard on http://" << options->host << ":" << port << "/\n";
    });
    const bool ok =
        serve_dashboard(options->dashboard, options->host, options->port, nullptr, &port);
    stop = true;
    announce.join();
    if (!ok)
      throw InputError("--port: " + options->host + ":" + std::to_string(options->port) +
                       " cannot be bound (in use?)");
  });
}

}  // namespace cogil::cli
