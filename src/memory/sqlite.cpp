#include "memory/sqlite.h"

#include <sqlite3.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "core/error.h"

namespace cogil::sql {

namespace {
// How long a program waits for another one's write to end before it reports the library busy.
constexpr int kBusyTimeoutMs = 5000;

// A library another program kept locked for the whole busy timeout is reported like bad input
// (exit 2, nothing written: the command can be run again); any other SQLite failure is internal.
[[noreturn]] void fail(sqlite3* db, std::string_view what) {
  if ((sqlite3_errcode(db) & 0xff) == SQLITE_BUSY) {
    const char* file = sqlite3_db_filename(db, "main");
    throw_input_error(file ? file : "library", "", "",
                      "library busy: another program kept it locked for " +
                          std::to_string(kBusyTimeoutMs / 1000) +
                          " s; nothing was written, try again");
  }
  throw std::runtime_error(std::string(what) + ": " + sqlite3_errmsg(db));
}
}  // namespace

Statement::Statement(sqlite3* db, std::string_view text) : db_(db) {
  if (sqlite3_prepare_v2(db, text.data(), static_cast<int>(text.size()), &stmt_, nullptr) !=
      SQLITE_OK)
    fail(db, "prepare '" + std::string(text) + "'");
}

Statement::~Statement() {
  sqlite3_finalize(stmt_);
}

Statement& Statement::bind(int index, std::string_view text) {
  sqlite3_bind_text(stmt_, index, text.data(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
  return *this;
}

Statement& Statement::bind(int index, const std::optional<std::string>& text) {
  if (text) return bind(index, std::string_view(*text));
  sqlite3_bind_null(stmt_, index);
  return *this;
}

Statement& Statement::bind(int index, long long value) {
  sqlite3_bind_int64(stmt_, index, value);
  return *this;
}

Statement& Statement::bind(int index, double value) {
  sqlite3_bind_double(stmt_, index, value);
  return *this;
}

bool Statement::step() {
  const int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  fail(db_, "step");
}

void Statement::run() {
  while (step()) {
  }
}

long long Statement::integer(int column) const {
  return sqlite3_column_int64(stmt_, column);
}
double Statement::real(int column) const {
  return sqlite3_column_double(stmt_, column);
}

std::string Statement::text(int column) const {
  const auto* p = sqlite3_column_text(stmt_, column);
  return p ? reinterpret_cast<const char*>(p) : "";
}

std::optional<std::string> Statement::optional_text(int column) const {
  if (sqlite3_column_type(stmt_, column) == SQLITE_NULL) return std::nullopt;
  return text(column);
}

Database::Database(const std::string& path) : path_(path) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) !=
      SQLITE_OK) {
    const std::string why = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    throw_input_error(path, "", "", "cannot be opened as a behavior library (" + why + ")");
  }
  sqlite3_busy_timeout(db_, kBusyTimeoutMs);
  char* error = nullptr;
  if (sqlite3_exec(db_, "SELECT count(*) FROM sqlite_master", nullptr, nullptr, &error) !=
      SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    sqlite3_close(db_);
    throw_input_error(path, "", "", "is not a behavior library (" + why + ")");
  }
  // Write-ahead logging: a reader sees the last committed state while a writer writes, and a
  // writer killed at any moment leaves the last commit (the log is replayed or dropped on open).
  // Switching a new file to WAL takes an exclusive lock for which SQLite does not always call the
  // busy handler (two programs creating one library): retried here for the busy timeout.
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(kBusyTimeoutMs);
  int rc = SQLITE_OK;
  while (
      (rc = sqlite3_exec(db_, "PRAGMA journal_mode=WAL", nullptr, nullptr, nullptr)) != SQLITE_OK &&
      (sqlite3_errcode(db_) & 0xff) == SQLITE_BUSY && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  if (rc != SQLITE_OK) {
    try {
      fail(db_, "journal_mode=WAL");
    } catch (...) {
      sqlite3_close(db_);
      throw;
    }
  }
}

Database::~Database() {
  sqlite3_close(db_);
}

void Database::exec(std::string_view sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, std::string(sql).c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string why = error ? error : "unknown error";
    sqlite3_free(error);
    if ((sqlite3_errcode(db_) & 0xff) == SQLITE_BUSY) fail(db_, sql);
    throw std::runtime_error("sql '" + std::string(sql) + "': " + why);
  }
}

Transaction::Transaction(Database& db) : db_(db) {
  db_.exec("BEGIN IMMEDIATE");
}

Transaction::~Transaction() {
  if (!done_) sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr);
}

void Transaction::commit() {
  db_.exec("COMMIT");
  done_ = true;
}

}  // namespace cogil::sql

namespace cogil::sql {
int changes(const Database& db) {
  return sqlite3_changes(db.handle());
}
}  // namespace cogil::sql
