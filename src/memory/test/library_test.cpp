#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "core/error.h"
#include "memory/library.h"

namespace cogil {
namespace {

namespace fs = std::filesystem;

class LibraryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("cogil_lib_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "library.db").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
  std::string path_;
};

TEST_F(LibraryTest, NewLibraryHoldsStartingAndEnding) {
  BehaviorLibrary library(path_);
  ASSERT_TRUE(library.find("starting"));
  ASSERT_TRUE(library.find("ending"));
  EXPECT_EQ(library.find("ending")->pre, Condition::terminal);
  EXPECT_EQ(library.behaviors().size(), 2u);
  EXPECT_EQ(library.schema_version(), BehaviorLibrary::kSchemaVersion);
}

TEST_F(LibraryTest, SurvivesReopenWithEveryField) {
  Behavior grasp = manual_behavior("grasping", 1, 0, 3);
  grasp.prerequisite = "reaching";
  grasp.original_model = R"({"w":[1,2,3]})";
  grasp.latent_model = R"({"w":[4]})";
  grasp.projection_matrix = "[[1,0,0]]";
  grasp.demonstrations = 6;
  grasp.source = "observation";
  grasp.cost = 2.5;
  int id = 0;
  {
    BehaviorLibrary library(path_);
    id = library.store(grasp).id;
    library.set_compensation(Arm::left, {Vec3(1, -2, 3), 10});
  }
  BehaviorLibrary reopened(path_);
  const auto back = reopened.find("grasping");
  ASSERT_TRUE(back);
  EXPECT_EQ(back->id, id);
  EXPECT_EQ(back->pre, Condition::minimize_distance);
  EXPECT_EQ(back->post, Condition::object_in_hand);
  EXPECT_EQ(back->prerequisite, "reaching");
  EXPECT_EQ(back->original_model, grasp.original_model);
  EXPECT_EQ(back->latent_model, grasp.latent_model);
  EXPECT_EQ(back->projection_matrix, grasp.projection_matrix);
  EXPECT_EQ(back->demonstrations, 6);
  EXPECT_EQ(back->source, "observation");
  EXPECT_DOUBLE_EQ(back->cost, 2.5);
  EXPECT_FALSE(back->created.empty());
  EXPECT_EQ(reopened.compensation(Arm::left).error, Vec3(1, -2, 3));
  EXPECT_DOUBLE_EQ(reopened.compensation(Arm::left).threshold, 10);
  EXPECT_EQ(reopened.compensation(Arm::right).error, Vec3::Zero());
  EXPECT_DOUBLE_EQ(reopened.compensation(Arm::right).threshold, 12);
}

TEST_F(LibraryTest, StoringAgainReplacesAndKeepsId) {
  BehaviorLibrary library(path_);
  const int id = library.store(manual_behavior("reaching", 0, 0, 1)).id;
  const Behavior again = library.store(manual_behavior("reaching", 2, 1, 1));
  EXPECT_EQ(again.id, id);
  EXPECT_EQ(library.find("reaching")->pre, Condition::keep_distance);
  EXPECT_EQ(library.behaviors().size(), 3u);
}

TEST_F(LibraryTest, RemoveDeletesButTerminalsStay) {
  BehaviorLibrary library(path_);
  library.store(manual_behavior("lifting", 0, 0, 1));
  EXPECT_TRUE(library.remove("lifting"));
  EXPECT_FALSE(library.remove("lifting"));
  EXPECT_THROW(library.remove("starting"), InputError);
  EXPECT_THROW(library.remove("ending"), InputError);
  EXPECT_EQ(library.behaviors().size(), 2u);
}

TEST_F(LibraryTest, InvalidFeatureNumbersAreRejected) {
  BehaviorLibrary library(path_);
  EXPECT_THROW(library.store(manual_behavior("x", 7, 0, 1)), InputError);
  EXPECT_THROW(library.store(manual_behavior("x", 0, 4, 1)), InputError);
  EXPECT_THROW(library.store(manual_behavior("x", 0, 0, 999)), InputError);
  EXPECT_THROW(library.store(manual_behavior("", 0, 0, 1)), InputError);
  EXPECT_THROW(library.store(manual_behavior("starting", 0, 0, 1)), InputError);
  EXPECT_FALSE(library.find("x"));
}

// A write that fails midway leaves the file byte-identical, at every possible failure point.
TEST_F(LibraryTest, FailedWriteLeavesFileByteIdentical) {
  {
    BehaviorLibrary library(path_);
    library.store_all(table4_behaviors());
  }
  const std::string before = bytes(path_);
  const std::vector<Behavior> batch = {manual_behavior("a", 0, 0, 1), manual_behavior("b", 1, 0, 3),
                                       manual_behavior("c", 3, 0, 4)};
  for (int fail_at = 0; fail_at <= 3; ++fail_at) {
    {
      BehaviorLibrary library(path_);
      int step = 0;
      library.set_write_hook([&](const std::string&) {
        if (step++ == fail_at) throw std::runtime_error("injected failure");
      });
      EXPECT_THROW(library.store_all(batch), std::runtime_error);
      EXPECT_FALSE(library.find("a")) << "fail_at " << fail_at;
    }
    EXPECT_EQ(bytes(path_), before) << "fail_at " << fail_at;
    EXPECT_FALSE(fs::exists(path_ + "-journal"));
  }
  BehaviorLibrary library(path_);
  EXPECT_EQ(library.behaviors().size(), 12u);
}

// A library written by schema version 1 (no cost column) opens, migrates and keeps its data.
TEST_F(LibraryTest, MigratesVersionOneFile) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path_.c_str(), &db), SQLITE_OK);
  const char* v1 =
      "CREATE TABLE behaviors(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,"
      " pre INTEGER NOT NULL, post INTEGER NOT NULL, internal INTEGER NOT NULL, prerequisite TEXT,"
      " original_model TEXT NOT NULL DEFAULT '', latent_model TEXT NOT NULL DEFAULT '',"
      " projection_matrix TEXT NOT NULL DEFAULT '', demonstrations INTEGER NOT NULL DEFAULT 0,"
      " source TEXT NOT NULL DEFAULT 'manual', created TEXT NOT NULL DEFAULT '');"
      "CREATE TABLE compensator(arm TEXT PRIMARY KEY, error_x REAL NOT NULL, error_y REAL NOT "
      "NULL, error_z REAL NOT NULL, threshold REAL NOT NULL);"
      "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);"
      "INSERT INTO behaviors(name, pre, post, internal) "
      "VALUES('starting',0,0,0),('ending',999,0,0),"
      "('reaching',0,1,0);"
      "PRAGMA user_version = 1;";
  ASSERT_EQ(sqlite3_exec(db, v1, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  BehaviorLibrary library(path_);
  EXPECT_EQ(library.schema_version(), 2);
  const auto reaching = library.find("reaching");
  ASSERT_TRUE(reaching);
  EXPECT_EQ(reaching->post, Condition::minimize_distance);
  EXPECT_DOUBLE_EQ(reaching->cost, 1.0);
}

TEST_F(LibraryTest, RejectsFilesThatAreNotLibraries) {
  {
    std::ofstream out(path_);
    out << "this is not a database, just some text that is long enough to matter\n";
  }
  EXPECT_THROW(BehaviorLibrary{path_}, InputError);
  EXPECT_THROW(BehaviorLibrary{(dir_ / "no" / "such" / "dir.db").string()}, InputError);
  const std::string other = (dir_ / "other.db").string();
  sqlite3* db = nullptr;
  sqlite3_open(other.c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  EXPECT_THROW(BehaviorLibrary{other}, InputError);
}

}  // namespace
}  // namespace cogil
