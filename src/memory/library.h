// memory: the long-term memory's behavior library (Table 4, the 3B record) on an SQLite file.
//
// Schema (version 2; PRAGMA user_version):
//   behaviors(id INTEGER PRIMARY KEY, name TEXT UNIQUE, pre, post, internal INTEGER, prerequisite
//             TEXT NULL, original_model, latent_model, projection_matrix TEXT, demonstrations
//             INTEGER, source TEXT, created TEXT, cost REAL)          -- cost added in version 2
//   compensator(arm TEXT PRIMARY KEY, error_x, error_y, error_z, threshold REAL)   -- eqs 29-30
//   meta(key TEXT PRIMARY KEY, value TEXT)
// Every change runs in one transaction: a failed or interrupted write leaves the file as it was.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/types.h"
#include "memory/behavior.h"

namespace cogil {

namespace sql {
class Database;
}

// The compensator's stored error (eq 29) and the error threshold (12 cm in the seed) of one arm.
struct Compensation {
  Vec3 error = Vec3::Zero();
  double threshold = 12.0;
};

class BehaviorLibrary {
 public:
  static constexpr int kSchemaVersion = 2;

  // Opens or creates the library, migrates an older schema, and makes sure "starting" and
  // "ending" exist. Throws InputError when the file cannot be used.
  explicit BehaviorLibrary(const std::string& path);
  ~BehaviorLibrary();
  BehaviorLibrary(BehaviorLibrary&&) noexcept;
  BehaviorLibrary& operator=(BehaviorLibrary&&) noexcept;

  const std::string& path() const;
  int schema_version() const;

  std::vector<Behavior> behaviors() const;  // ordered by id
  std::optional<Behavior> find(const std::string& name) const;

  // Inserts, or replaces the behavior of the same name (keeping its id). Validates the feature
  // numbers (InputError). Returns the stored record.
  Behavior store(const Behavior& behavior);
  // Stores several behaviors in one transaction: all or none.
  std::vector<Behavior> store_all(const std::vector<Behavior>& behaviors);
  // Removes a behavior; false when there is none of that name. "starting"/"ending" cannot go.
  bool remove(const std::string& name);

  Compensation compensation(Arm arm) const;
  void set_compensation(Arm arm, const Compensation& compensation);
  // Several arms in one transaction: all or none (a calibration of both arms).
  void set_compensations(const std::vector<std::pair<Arm, Compensation>>& compensations);

  // Test hook: called with a step name before each write statement inside a transaction, so a
  // test can make a write fail midway by throwing.
  void set_write_hook(std::function<void(const std::string&)> hook);

 private:
  void migrate();
  void ensure_terminals();
  void write_behavior(Behavior& behavior);
  void before_write(const std::string& step);

  std::unique_ptr<sql::Database> db_;
  std::function<void(const std::string&)> hook_;
};

// Table 4 of the dissertation, with yo-yo motion's internal constraint read as 1 (keep similar
// dynamics), as the text and Experiment 2 say (DESIGN.md), instead of the table's 2.
std::vector<Behavior> table4_behaviors();
// The library of Experiment 3: "starting", "ending" and Table 4's behaviors, as a fresh library
// holds them after Table 4 was entered.
std::vector<Behavior> table4_library();

}  // namespace cogil
