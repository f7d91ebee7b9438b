// The dashboard's tests: a real SQLite library, Experiment 3A's location 3 as the scene file, and
// the dashboard served on a free loopback port for the test's lifetime.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <random>
#include <thread>

#include "core/test/cli_run.h"
#include "core/test/paths.h"
#include "memory/library.h"
#include "server/dashboard.h"

namespace cogil::test {

struct Files {
  enum class Library { reaching_and_pushing, pushing_only, large };
  TempDir dir{"dashboard"};
  DashboardOptions options;
  explicit Files(Library kind = Library::reaching_and_pushing, const std::string& robot = "") {
    options.library = dir / "lib.db";
    options.scene = dir / "scene.json";
    options.robot = robot;
    BehaviorLibrary library(options.library);
    for (const Behavior& b : table4_behaviors())
      if ((b.name == "reaching" && kind != Library::pushing_only) || b.name == "pushing right")
        library.store(b);
    if (kind == Library::large) {  // Table 4's two and 998 by hand over Table 1's values
      std::mt19937 random(7);
      std::vector<Behavior> more;
      for (int i = 0; i < 998; ++i) {
        Behavior b;
        b.name = "behavior " + std::to_string(i);
        b.pre = static_cast<Condition>(1 + random() % 4);
        b.internal = static_cast<InternalConstraint>(random() % 4);
        b.post = static_cast<Condition>(1 + random() % 4);
        b.source = "manual";
        more.push_back(b);
      }
      library.store_all(more);
    }
    std::ofstream(options.scene)
        << R"({"table_z": -46, "objects": [{"name": "box",)"
        << R"( "position": [40, 25, -46], "size": [18, 18, 12], "color": "yellow"}],)"
        << R"( "obstacles": [{"name": "post", "position": [75, -60, -46], "size": [6, 6, 30]}]})";
  }
};

struct Served {
  using Library = Files::Library;
  Files files;
  std::atomic<bool> stop{false};
  std::atomic<int> port{0};
  std::thread server;
  explicit Served(Library kind = Library::reaching_and_pushing, const std::string& robot = "")
      : files(kind, robot) {
    server = std::thread([this] { serve_dashboard(files.options, "127.0.0.1", 0, &stop, &port); });
    for (int i = 0; i < 500 && port == 0; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    EXPECT_NE(port, 0);
  }
  ~Served() {
    stop = true;
    server.join();
  }
  std::string url(const std::string& path = "/") const {
    return "http://127.0.0.1:" + std::to_string(port) + path;
  }
};

// Opens `url` in headless Chromium (browser.mjs) once the page is ready (its first plan, the 3-D
// view and, with ?execute=1, the execution answered), evaluates `evaluate` there and takes a
// screenshot to the build folder as `name`.png. Returns browser.mjs's {"result", "waited_ms"}.
inline Json browse(const std::string& url, const std::string& evaluate, const std::string& name) {
  const std::string base = test::binary_dir() + "/" + name;
  std::ofstream(base + ".wait.js") << "document.body.dataset.ready === '1'";
  std::ofstream(base + ".eval.js") << evaluate;
  const std::string out = base + ".json";
  const std::string command = "node " + test::source_dir() + "/src/server/test/browser.mjs '" +
                              url + "' @" + base + ".wait.js @" + base + ".eval.js " + base +
                              ".png 90000 >" + out;
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << command;
  const std::string text = slurp(out);
  return text.empty() ? Json() : Json::parse(text);
}

}  // namespace cogil::test
