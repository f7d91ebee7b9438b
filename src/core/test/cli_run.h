// Runs the real cogil program and captures what it prints.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include "core/test/paths.h"

namespace cogil::test {

struct CliRun {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline CliRun run_cogil(const std::string& args) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string out = (dir / ("cogil_out_" + std::to_string(::getpid()))).string();
  const std::string err = out + ".err";
  const std::string command =
      test::binary_dir() + "/cogil " + args + " >" + out + " 2>" + err + " </dev/null";
  const int raw = std::system(command.c_str());
  CliRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return run;
}

// A fresh folder for one test, removed afterwards.
class TempDir {
 public:
  explicit TempDir(const std::string& name)
      : path_(std::filesystem::temp_directory_path() /
              ("cogil_" + name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string operator/(const std::string& file) const { return (path_ / file).string(); }

 private:
  std::filesystem::path path_;
};

// A bundled demonstration file or set folder: $COGIL_DATA/demos/<path>.
inline std::string demos(const std::string& path) {
  const char* data = std::getenv("COGIL_DATA");
  return std::string(data ? data : test::source_dir() + "/data") + "/demos/" + path;
}

// run_cogil() with `input_file` on stdin.
inline CliRun run_with_input(const std::string& args, const std::string& input_file) {
  const std::string out = input_file + ".out", err = input_file + ".err";
  const std::string command =
      test::binary_dir() + "/cogil " + args + " <" + input_file + " >" + out + " 2>" + err;
  const int raw = std::system(command.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// DIR/lib.db holding reaching and pushing right (Table 4), entered through `cogil library --add`.
inline std::string table4_library(const TempDir& dir) {
  const std::string db = dir / "lib.db";
  run_cogil("library --library " + db + " --add reaching --pre 0 --internal 0 --post 1");
  run_cogil("library --library " + db + " --add \"pushing right\" --pre 1 --internal 0 --post 1");
  return db;
}

inline void write_file(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

}  // namespace cogil::test
