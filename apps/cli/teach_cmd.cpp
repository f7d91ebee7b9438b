#include <chrono>
#include <filesystem>

#include "apps/cli/common.h"
#include "memory/behavior.h"
#include "teaching/teach.h"

namespace cogil::cli {

namespace {
std::string numbers(const double* values, std::size_t n) {
  std::string s;
  char text[32];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(text, sizeof text, "%s%.4f", i ? " " : "", values[i]);
    s += text;
  }
  return s;
}
}  // namespace

void add_teach_command(CLI::App& app) {
  struct Options {
    std::string library, behavior;
    std::vector<std::string> files;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "teach", "Generalize demonstrations (JSON or CSV files) and store the behavior");
  cmd->add_option("--library", options->library, "The library file (SQLite)")->required();
  cmd->add_option("--behavior", options->behavior, "The behavior's name")->required();
  cmd->add_option("files", options->files, "Demonstration files")->required();
  cmd->add_flag("--json", options->json, "Print one JSON document");
  cmd->callback([options] {
    // Every file is read and validated before the library is opened: bad input writes nothing.
    std::vector<DemonstrationFile> files;
    for (const std::string& path : options->files) files.push_back(read_demonstration_file(path));
    const bool existed = std::filesystem::exists(options->library);
    Lesson lesson;
    double us = 0;  // learning and its one transaction
    try {
      BehaviorLibrary library(options->library);
      const auto start = std::chrono::steady_clock::now();
      lesson = teach(library, options->behavior, files);
      us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
               .count();
    } catch (...) {  // a library this command created is removed again: nothing was taught
      if (!existed) std::filesystem::remove(options->library);
      throw;
    }
    Json report = to_json(lesson, true);
    report["teach_us"] = us;
    if (options->json) return print_json(report);
    const Behavior& b = lesson.behavior;
    std::cout << "stored '" << b.name << "' " << lesson.features << " from " << lesson.files
              << " demonstration(s) (" << to_string(lesson.kind) << ": " << lesson.examples.size()
              << ")\n  pre-condition " << to_int(b.pre) << ": " << describe(b.pre)
              << "\n  internal " << to_int(b.internal) << ": " << describe(b.internal)
              << "\n  post-result " << to_int(b.post) << ": " << describe(b.post)
              << "\n  scores pre [" << numbers(lesson.scores.pre.data(), 4) << "] internal ["
              << numbers(lesson.scores.internal.data(), 3) << "] post ["
              << numbers(lesson.scores.post.data(), 4)
              << "]\n  generation: " << report["method"].get<std::string>() << "\n";
  });
}

}  // namespace cogil::cli
