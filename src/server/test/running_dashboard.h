// A dashboard served on a loopback port for one test, over a real library and scene file
// (Experiment 3A's location 3: the right arm fails, the left pushes).
#pragma once

#include <atomic>
#include <chrono>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "core/test/cli_run.h"
#include "memory/library.h"
#include "server/dashboard.h"

namespace cogil::test {

class RunningDashboard {
 public:
  explicit RunningDashboard(const std::string& name, ServerLimits limits = {}) : dir_(name) {
    options_.library = dir_ / "lib.db";
    options_.scene = dir_ / "scene.json";
    options_.limits = limits;
    BehaviorLibrary library(options_.library);
    for (const Behavior& b : table4_behaviors())
      if (b.name == "reaching" || b.name == "pushing right") library.store(b);
    std::ofstream(options_.scene) << R"({"table_z": -46, "objects": [{"name": "box",)"
                                  << R"( "position": [40, 25, -46], "size": [18, 18, 12]}]})";
    server_ = std::thread([this] { serve_dashboard(options_, "127.0.0.1", 0, &stop_, &port_); });
    for (int i = 0; i < 500 && port_ == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (port_ == 0) throw std::runtime_error("the dashboard did not start");
  }
  ~RunningDashboard() {
    stop_ = true;
    server_.join();
  }
  int port() const { return port_; }
  const DashboardOptions& options() const { return options_; }

 private:
  TempDir dir_;
  DashboardOptions options_;
  std::atomic<bool> stop_{false};
  std::atomic<int> port_{0};
  std::thread server_;
};

}  // namespace cogil::test
