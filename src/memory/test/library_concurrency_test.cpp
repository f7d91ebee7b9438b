// The library under concurrent use: a reader while a writer writes sees the old or the new
// behavior, a second writer waits for the first, and one kept waiting past the busy timeout gets
// one clear "library busy" InputError with nothing written. Real SQLite files, one connection per
// thread, as separate programs would have.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

#include "core/error.h"
#include "memory/library.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class LibraryConcurrency : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cogil_libc_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "library.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path dir_;
  std::string path_;
};

Behavior reaching(int demonstrations) {
  Behavior b = manual_behavior("reaching", 0, 0, 1);
  b.demonstrations = demonstrations;
  b.original_model = R"({"displacement": [0, 0, )" + std::to_string(demonstrations) + "]}";
  return b;
}

// A writer that stops inside its transaction until released, on its own thread and connection.
struct HeldWriter {
  std::promise<void> inside, release;
  std::future<void> done;
  HeldWriter(const std::string& path, std::vector<Behavior> batch) {
    auto released = release.get_future().share();
    done = std::async(std::launch::async, [this, path, batch, released] {
      BehaviorLibrary library(path);
      bool signalled = false;
      library.set_write_hook([&](const std::string& step) {
        if (step != "commit" || signalled) return;
        signalled = true;
        inside.set_value();
        released.wait();
      });
      library.store_all(batch);
    });
    if (inside.get_future().wait_for(10s) != std::future_status::ready) done.get();
  }
};

TEST_F(LibraryConcurrency, ReaderDuringAWriteSeesTheOldBehaviorThenTheNew) {
  BehaviorLibrary(path_).store(reaching(8));
  HeldWriter writer(path_, {reaching(16), manual_behavior("grasping", 1, 0, 3)});
  // The writer has written both rows and not committed: a reader sees neither.
  for (int i = 0; i < 20; ++i) {
    BehaviorLibrary reader(path_);
    const auto r = reader.find("reaching");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->demonstrations, 8);
    EXPECT_EQ(r->models.displacement->z(), 8);
    EXPECT_FALSE(reader.find("grasping"));
  }
  writer.release.set_value();
  writer.done.get();
  BehaviorLibrary reader(path_);
  EXPECT_EQ(reader.find("reaching")->demonstrations, 16);
  EXPECT_EQ(reader.find("reaching")->models.displacement->z(), 16);
  EXPECT_TRUE(reader.find("grasping"));
}

TEST_F(LibraryConcurrency, ASecondWriterWaitsForTheFirstAndBothSucceed) {
  BehaviorLibrary(path_).store(reaching(8));
  HeldWriter writer(path_, {reaching(16)});
  auto second = std::async(std::launch::async, [this] {
    BehaviorLibrary library(path_);
    library.store(manual_behavior("grasping", 1, 0, 3));
  });
  EXPECT_EQ(second.wait_for(300ms), std::future_status::timeout);  // waiting for the lock
  writer.release.set_value();
  writer.done.get();
  second.get();
  BehaviorLibrary reader(path_);
  EXPECT_EQ(reader.find("reaching")->demonstrations, 16);
  EXPECT_TRUE(reader.find("grasping"));
}

TEST_F(LibraryConcurrency, AWriterKeptWaitingPastTheTimeoutGetsLibraryBusy) {
  BehaviorLibrary(path_).store(reaching(8));
  HeldWriter writer(path_, {reaching(16)});
  std::string message;
  try {
    BehaviorLibrary(path_).store(manual_behavior("grasping", 1, 0, 3));
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("library busy"), std::string::npos) << message;
  EXPECT_NE(message.find(path_), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
  writer.release.set_value();
  writer.done.get();
  BehaviorLibrary reader(path_);
  EXPECT_FALSE(reader.find("grasping"));  // the busy writer wrote nothing
  EXPECT_EQ(reader.find("reaching")->demonstrations, 16);
}

// Two programs creating the same new library at once: both open it, one schema.
TEST_F(LibraryConcurrency, TwoProgramsCreatingOneLibraryBothOpenIt) {
  for (int round = 0; round < 10; ++round) {
    fs::remove(path_);
    fs::remove(path_ + "-wal");
    fs::remove(path_ + "-shm");
    std::atomic<int> go{0};
    auto open = [&] {
      go.fetch_add(1);
      while (go.load() < 2) std::this_thread::yield();
      return BehaviorLibrary(path_).behaviors().size();
    };
    auto a = std::async(std::launch::async, open);
    auto b = std::async(std::launch::async, open);
    EXPECT_EQ(a.get(), 2u) << round;
    EXPECT_EQ(b.get(), 2u) << round;
  }
}

}  // namespace
}  // namespace cogil
