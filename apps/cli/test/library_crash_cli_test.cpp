// The behavior library under SIGKILL and concurrent programs, on the real binary and real SQLite
// files: `cogil teach`, `cogil library --add/--remove` and `cogil calibrate` killed at random
// moments leave a library that opens, passes PRAGMA integrity_check and holds the old or the new
// record, never part of one; a reader during a teach sees one or the other; two writers at once
// both succeed (or one says "library busy").
#include <fcntl.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <thread>

#include "core/test/cli_run.h"
#include "core/test/paths.h"
#include "memory/library.h"

namespace cogil::test {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

// The program started with `args`, its output thrown away.
pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_RDWR);
    dup2(null, 0);
    dup2(null, 1);
    dup2(null, 2);
    std::vector<char*> argv;
    const std::string program = test::binary_dir() + "/cogil";
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// Waits for the program; its exit status, or -signal when a signal ended it.
int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

int run(const std::vector<std::string>& args) {
  return finish(spawn(args));
}

std::string integrity(const std::string& db) {
  sqlite3* handle = nullptr;
  std::string result = "cannot open";
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READWRITE, nullptr) == SQLITE_OK) {
    sqlite3_stmt* s = nullptr;
    sqlite3_prepare_v2(handle, "PRAGMA integrity_check", -1, &s, nullptr);
    result = sqlite3_step(s) == SQLITE_ROW
                 ? reinterpret_cast<const char*>(sqlite3_column_text(s, 0))
                 : sqlite3_errmsg(handle);
    sqlite3_finalize(s);
  }
  sqlite3_close(handle);
  return result;
}

std::vector<std::string> demo_files(const std::string& set, std::size_t count) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(demos(set)))
    names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  names.resize(std::min(count, names.size()));
  return names;
}

// What a record must equal, field by field, to be "the old" or "the new" one.
struct Record {
  int demonstrations = 0;
  std::string original_model;
  bool operator==(const Record&) const = default;
};

std::optional<Record> record(const std::string& db, const std::string& name) {
  const auto b = BehaviorLibrary(db).find(name);
  if (!b) return std::nullopt;
  return Record{b->demonstrations, b->original_model};
}

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Kills each run at a moment drawn uniformly from [0, 1.2 x its usual duration] (some finish);
// after every kill the library must open, be intact, and `check` must hold.
struct KillLoop {
  std::mt19937 random{17};
  int killed = 0, finished = 0;

  // Every 20th run is not killed: its duration becomes the usual one (the machine's load varies).
  template <class Check>
  void run(const std::vector<std::string>& args, double& usual_s, Check check) {
    std::uniform_real_distribution<double> moment(0, 1.2 * usual_s);
    const bool measure = (killed + finished) % 20 == 19;
    const auto start = Clock::now();
    const pid_t pid = spawn(args);
    bool was_running = false;
    if (!measure) {
      std::this_thread::sleep_for(std::chrono::duration<double>(moment(random)));
      was_running = kill(pid, SIGKILL) == 0;
    }
    const int status = finish(pid);
    if (measure) usual_s = seconds_since(start);
    if (status == -SIGKILL && was_running)
      ++killed;
    else
      ++finished;
    check(status);
  }
};

std::vector<std::string> teach_args(const std::string& db, const std::vector<std::string>& files) {
  std::vector<std::string> args = {"teach", "--library", db, "--behavior", "reaching"};
  args.insert(args.end(), files.begin(), files.end());
  return args;
}

TEST(LibraryCrash, TeachKilledAtRandomMomentsLeavesTheOldOrTheNewBehavior) {
  TempDir dir("crash_teach");
  const std::string db = dir / "lib.db", reference = dir / "reference.db";
  const auto set_a = demo_files("reaching", 3), set_b = demo_files("reaching", 5);
  // Each set taught once, uninterrupted, gives the record a complete teach leaves.
  ASSERT_EQ(run(teach_args(reference, set_a)), 0);
  const Record a = *record(reference, "reaching");
  const auto start = Clock::now();
  ASSERT_EQ(run(teach_args(reference, set_b)), 0);
  double usual = seconds_since(start);
  const Record b = *record(reference, "reaching");
  ASSERT_NE(a, b);

  ASSERT_EQ(run(teach_args(db, set_a)), 0);
  Record current = a;
  KillLoop loop;
  int changed = 0;
  int killed_after_commit = 0;
  for (int i = 0; loop.killed < 200 && i < 400; ++i) {
    const Record& next = i % 2 == 0 ? b : a;
    loop.run(teach_args(db, i % 2 == 0 ? set_b : set_a), usual, [&](int status) {
      ASSERT_EQ(integrity(db), "ok") << "kill " << i;
      const auto now = record(db, "reaching");
      ASSERT_TRUE(now) << "kill " << i;
      ASSERT_TRUE(*now == current || *now == next) << "kill " << i << ": half a behavior";
      if (status == 0) {
        ASSERT_EQ(*now, next) << "a finished teach stored its behavior";
      }
      changed += !(*now == current);
      killed_after_commit += status == -SIGKILL && !(*now == current);
      current = *now;
      ASSERT_EQ(BehaviorLibrary(db).behaviors().size(), 3u);  // starting, ending, reaching
    });
    if (::testing::Test::HasFatalFailure()) return;
    if (i % 50 == 49) {  // and another program opens it too
      const CliRun list = run_cogil("library --library " + db + " --json");
      ASSERT_EQ(list.status, 0) << list.err;
    }
  }
  // The moments covered both sides of the commit.
  EXPECT_EQ(loop.killed, 200);
  EXPECT_GT(changed, 0) << loop.killed << " killed, " << loop.finished << " finished";
  std::cout << loop.killed << " teach runs killed (" << killed_after_commit
            << " after their commit), " << loop.finished << " finished\n";
}

TEST(LibraryCrash, LibraryAddAndRemoveKilledLeaveAWholeRecordOrNone) {
  TempDir dir("crash_add");
  const std::string db = dir / "lib.db";
  ASSERT_EQ(run({"library", "--library", db, "--add", "reaching", "--pre", "0", "--internal", "0",
                 "--post", "1"}),
            0);
  const auto start = Clock::now();
  ASSERT_EQ(run({"library", "--library", db, "--add", "grasping", "--pre", "1", "--internal", "0",
                 "--post", "3"}),
            0);
  double usual = seconds_since(start);
  KillLoop loop;
  bool present = true;
  int changed = 0;
  for (int i = 0; i < 40; ++i) {
    const bool add = !present;
    std::vector<std::string> args = {"library", "--library", db};
    if (add)
      args.insert(args.end(),
                  {"--add", "grasping", "--pre", "1", "--internal", "0", "--post", "3"});
    else
      args.insert(args.end(), {"--remove", "grasping"});
    loop.run(args, usual, [&](int) {
      ASSERT_EQ(integrity(db), "ok") << "kill " << i;
      BehaviorLibrary library(db);
      const auto g = library.find("grasping");
      if (g) {
        EXPECT_EQ(to_int(g->pre), 1);
        EXPECT_EQ(to_int(g->internal), 0);
        EXPECT_EQ(to_int(g->post), 3);
      }
      changed += g.has_value() != present;
      present = g.has_value();
      EXPECT_TRUE(library.find("reaching"));
    });
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(changed, 0);
}

TEST(LibraryCrash, CalibrateKilledStoresBothArmsOrNeither) {
  TempDir dir("crash_calibrate");
  const std::string db = dir / "lib.db";
  const auto start = Clock::now();
  ASSERT_EQ(run({"calibrate", "--library", db, "--body-error", "isac"}), 0);
  double usual = seconds_since(start);
  const Compensation right = BehaviorLibrary(db).compensation(Arm::right);
  const Compensation left = BehaviorLibrary(db).compensation(Arm::left);
  ASSERT_GT(right.error.norm(), 0.1);
  ASSERT_GT(left.error.norm(), 0.1);
  KillLoop loop;
  for (int i = 0; i < 5; ++i) {
    {
      BehaviorLibrary library(db);  // back to an uncalibrated library
      library.set_compensations({{Arm::right, {}}, {Arm::left, {}}});
    }
    loop.run({"calibrate", "--library", db, "--body-error", "isac"}, usual, [&](int) {
      ASSERT_EQ(integrity(db), "ok") << "kill " << i;
      BehaviorLibrary library(db);
      const bool r = library.compensation(Arm::right).error.norm() > 0;
      const bool l = library.compensation(Arm::left).error.norm() > 0;
      EXPECT_EQ(r, l) << "kill " << i << ": one arm calibrated, not the other";
      if (r) {
        EXPECT_TRUE(library.compensation(Arm::right).error.isApprox(right.error, 1e-9));
      }
    });
  }
}

// A reader (another program, and this one) while teach after teach writes: every read succeeds and
// sees one whole record.
TEST(LibraryConcurrencyCli, ReadersDuringTeachSeeTheOldOrTheNew) {
  TempDir dir("crash_readers");
  const std::string db = dir / "lib.db", reference = dir / "reference.db";
  const auto set_a = demo_files("reaching", 3), set_b = demo_files("reaching", 5);
  ASSERT_EQ(run(teach_args(reference, set_a)), 0);
  const Record a = *record(reference, "reaching");
  ASSERT_EQ(run(teach_args(reference, set_b)), 0);
  const Record b = *record(reference, "reaching");
  ASSERT_EQ(run(teach_args(db, set_a)), 0);
  int reads = 0, cli_reads = 0;
  for (int i = 0; i < 6; ++i) {
    const pid_t writer = spawn(teach_args(db, i % 2 == 0 ? set_b : set_a));
    while (waitpid(writer, nullptr, WNOHANG) == 0) {
      const auto now = record(db, "reaching");
      ASSERT_TRUE(now);
      ASSERT_TRUE(*now == a || *now == b);
      ++reads;
      if (reads % 20 == 0) {
        const CliRun list = run_cogil("library --library " + db + " --json");
        ASSERT_EQ(list.status, 0) << list.err;
        const json j = json::parse(list.out);
        bool found = false;
        for (const json& behavior : j["behaviors"])
          if (behavior["name"] == "reaching") {
            found = true;
            const int n = behavior["demonstrations"];
            EXPECT_TRUE(n == a.demonstrations || n == b.demonstrations) << n;
          }
        EXPECT_TRUE(found);
        ++cli_reads;
      }
    }
  }
  EXPECT_GT(reads, 20);
}

// Two writers at once: both succeed (the second waits for the first), or one exits 2 saying the
// library is busy; whatever succeeded is stored whole.
TEST(LibraryConcurrencyCli, TwoWritersAtOnceBothSucceedOrOneIsBusy) {
  TempDir dir("crash_writers");
  const std::string db = dir / "lib.db";
  ASSERT_EQ(run({"library", "--library", db}), 0);
  const auto reach = demo_files("reaching", 3), push = demo_files("pushing_right", 3);
  for (int round = 0; round < 5; ++round) {
    std::vector<std::string> first = teach_args(db, reach);
    std::vector<std::string> second = {"teach", "--library", db, "--behavior", "pushing right"};
    second.insert(second.end(), push.begin(), push.end());
    const pid_t p1 = spawn(first), p2 = spawn(second);
    const int s1 = finish(p1), s2 = finish(p2);
    EXPECT_TRUE(s1 == 0 || s1 == 2) << s1;
    EXPECT_TRUE(s2 == 0 || s2 == 2) << s2;
    EXPECT_TRUE(s1 == 0 || s2 == 0);
    BehaviorLibrary library(db);
    if (s1 == 0) {
      EXPECT_TRUE(library.find("reaching"));
    }
    if (s2 == 0) {
      EXPECT_TRUE(library.find("pushing right"));
    }
    EXPECT_EQ(integrity(db), "ok");
  }
}

// A writer kept out past the busy timeout (this test holds the write lock): exit 2, one line
// naming the library and saying it is busy, nothing written.
TEST(LibraryConcurrencyCli, AWriterLockedOutSaysLibraryBusy) {
  TempDir dir("crash_busy");
  const std::string db = dir / "lib.db";
  ASSERT_EQ(run({"library", "--library", db}), 0);
  sqlite3* holder = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &holder), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(holder, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr), SQLITE_OK);
  const CliRun r =
      run_cogil("library --library " + db + " --add grasping --pre 1 --internal 0 --post 3");
  sqlite3_exec(holder, "ROLLBACK", nullptr, nullptr, nullptr);
  sqlite3_close(holder);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("library busy"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(db), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_FALSE(BehaviorLibrary(db).find("grasping"));
}

}  // namespace
}  // namespace cogil::test
