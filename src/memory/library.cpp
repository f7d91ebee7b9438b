#include "memory/library.h"

#include <chrono>
#include <ctime>

#include "core/error.h"
#include "memory/sqlite.h"

namespace cogil {
namespace {

// Each entry upgrades the schema from version i to i + 1.
const char* const kMigrations[] = {
    // 0 -> 1: the original schema.
    "CREATE TABLE behaviors(id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE,"
    " pre INTEGER NOT NULL, post INTEGER NOT NULL, internal INTEGER NOT NULL, prerequisite TEXT,"
    " original_model TEXT NOT NULL DEFAULT '', latent_model TEXT NOT NULL DEFAULT '',"
    " projection_matrix TEXT NOT NULL DEFAULT '', demonstrations INTEGER NOT NULL DEFAULT 0,"
    " source TEXT NOT NULL DEFAULT 'manual', created TEXT NOT NULL DEFAULT '');"
    "CREATE TABLE compensator(arm TEXT PRIMARY KEY, error_x REAL NOT NULL, error_y REAL NOT NULL,"
    " error_z REAL NOT NULL, threshold REAL NOT NULL);"
    "CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT);",
    // 1 -> 2: weighted behavior graphs.
    "ALTER TABLE behaviors ADD COLUMN cost REAL NOT NULL DEFAULT 1.0;",
};
static_assert(std::size(kMigrations) == BehaviorLibrary::kSchemaVersion);

constexpr const char* kColumns =
    "id, name, pre, post, internal, prerequisite, original_model, latent_model, projection_matrix,"
    " demonstrations, source, created, cost";

Behavior read_row(const sql::Statement& s) {
  Behavior b;
  b.id = static_cast<int>(s.integer(0));
  b.name = s.text(1);
  const std::string where = "behavior '" + b.name + "'";
  b.pre = parse_condition(static_cast<int>(s.integer(2)), where, "pre");
  b.post = parse_condition(static_cast<int>(s.integer(3)), where, "post");
  b.internal = parse_internal(static_cast<int>(s.integer(4)), where, "internal");
  b.prerequisite = s.optional_text(5);
  b.original_model = s.text(6);
  b.latent_model = s.text(7);
  b.projection_matrix = s.text(8);
  b.models = parse_learned_models(b.original_model, where);
  b.demonstrations = static_cast<int>(s.integer(9));
  b.source = s.text(10);
  b.created = s.text(11);
  b.cost = s.real(12);
  return b;
}

std::string now_utc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

void validate(const Behavior& b, const std::string& where) {
  if (b.name.empty()) throw_input_error(where, "name", "''", "is empty");
  parse_condition(to_int(b.pre), where, "pre");
  parse_internal(to_int(b.internal), where, "internal");
  if (parse_condition(to_int(b.post), where, "post") == Condition::terminal)
    throw_input_error(where, "post", std::to_string(to_int(b.post)),
                      "is not a post-result of Table 1 (0-4)");
  if (!(b.cost > 0)) throw_input_error(where, "cost", std::to_string(b.cost), "is not positive");
}

Behavior terminal(const char* name, Condition pre) {
  Behavior b;
  b.name = name;
  b.pre = pre;
  b.source = "builtin";
  return b;
}

}  // namespace

BehaviorLibrary::BehaviorLibrary(const std::string& path)
    : db_(std::make_unique<sql::Database>(path)) {
  migrate();
  ensure_terminals();
}

BehaviorLibrary::~BehaviorLibrary() = default;
BehaviorLibrary::BehaviorLibrary(BehaviorLibrary&&) noexcept = default;
BehaviorLibrary& BehaviorLibrary::operator=(BehaviorLibrary&&) noexcept = default;

const std::string& BehaviorLibrary::path() const {
  return db_->path();
}

int BehaviorLibrary::schema_version() const {
  sql::Statement s(db_->handle(), "PRAGMA user_version");
  s.step();
  return static_cast<int>(s.integer(0));
}

void BehaviorLibrary::migrate() {
  if (schema_version() == kSchemaVersion) return;
  // Read again inside the write lock: another program may have created or migrated the file
  // since.
  sql::Transaction transaction(*db_);
  const int version = schema_version();
  if (version == kSchemaVersion) return;
  if (version > kSchemaVersion)
    throw_input_error(path(), "schema version", std::to_string(version),
                      "is newer than this program's " + std::to_string(kSchemaVersion));
  if (version == 0) {
    sql::Statement tables(db_->handle(), "SELECT count(*) FROM sqlite_master");
    tables.step();
    if (tables.integer(0) != 0)
      throw_input_error(path(), "", "", "is an SQLite file but not a behavior library");
  }
  for (int v = version; v < kSchemaVersion; ++v) db_->exec(kMigrations[v]);
  db_->exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
  transaction.commit();
}

void BehaviorLibrary::ensure_terminals() {
  if (find(kStarting) && find(kEnding)) return;
  sql::Transaction transaction(*db_);
  for (Behavior b :
       {terminal(kStarting, Condition::unnecessary), terminal(kEnding, Condition::terminal)})
    if (!find(b.name)) write_behavior(b);
  transaction.commit();
}

std::vector<Behavior> BehaviorLibrary::behaviors() const {
  std::vector<Behavior> all;
  sql::Statement s(db_->handle(),
                   std::string("SELECT ") + kColumns + " FROM behaviors ORDER BY id");
  while (s.step()) all.push_back(read_row(s));
  return all;
}

std::optional<Behavior> BehaviorLibrary::find(const std::string& name) const {
  sql::Statement s(db_->handle(),
                   std::string("SELECT ") + kColumns + " FROM behaviors WHERE name = ?");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return read_row(s);
}

void BehaviorLibrary::before_write(const std::string& step) {
  if (hook_) hook_(step);
}

void BehaviorLibrary::write_behavior(Behavior& b) {
  if (b.created.empty()) b.created = now_utc();
  before_write("store " + b.name);
  sql::Statement s(db_->handle(),
                   "INSERT INTO behaviors(name, pre, post, internal, prerequisite, original_model,"
                   " latent_model, projection_matrix, demonstrations, source, created, cost)"
                   " VALUES(?,?,?,?,?,?,?,?,?,?,?,?)"
                   " ON CONFLICT(name) DO UPDATE SET pre=excluded.pre, post=excluded.post,"
                   " internal=excluded.internal, prerequisite=excluded.prerequisite,"
                   " original_model=excluded.original_model, latent_model=excluded.latent_model,"
                   " projection_matrix=excluded.projection_matrix,"
                   " demonstrations=excluded.demonstrations, source=excluded.source,"
                   " created=excluded.created, cost=excluded.cost");
  s.bind(1, b.name).bind(2, to_int(b.pre)).bind(3, to_int(b.post)).bind(4, to_int(b.internal));
  s.bind(5, b.prerequisite);
  s.bind(6, b.original_model).bind(7, b.latent_model).bind(8, b.projection_matrix);
  s.bind(9, b.demonstrations).bind(10, b.source).bind(11, b.created).bind(12, b.cost);
  s.run();
  sql::Statement id(db_->handle(), "SELECT id FROM behaviors WHERE name = ?");
  id.bind(1, b.name);
  id.step();
  b.id = static_cast<int>(id.integer(0));
}

std::vector<Behavior> BehaviorLibrary::store_all(const std::vector<Behavior>& behaviors) {
  for (const Behavior& b : behaviors) {
    validate(b, path() + ": behavior '" + b.name + "'");
    if (b.is_terminal())
      throw_input_error(path(), "name", "'" + b.name + "'", "is built in and cannot be replaced");
  }
  std::vector<Behavior> stored = behaviors;
  sql::Transaction transaction(*db_);
  for (Behavior& b : stored) write_behavior(b);
  before_write("commit");
  transaction.commit();
  return stored;
}

Behavior BehaviorLibrary::store(const Behavior& behavior) {
  return store_all({behavior}).front();
}

bool BehaviorLibrary::remove(const std::string& name) {
  if (name == kStarting || name == kEnding)
    throw_input_error(path(), "--remove", "'" + name + "'", "is built in and cannot be removed");
  sql::Transaction transaction(*db_);
  before_write("remove " + name);
  sql::Statement s(db_->handle(), "DELETE FROM behaviors WHERE name = ?");
  s.bind(1, name);
  s.run();
  const bool removed = sql::changes(*db_) > 0;
  transaction.commit();
  return removed;
}

Compensation BehaviorLibrary::compensation(Arm arm) const {
  sql::Statement s(db_->handle(),
                   "SELECT error_x, error_y, error_z, threshold FROM compensator WHERE arm = ?");
  s.bind(1, std::string_view(to_string(arm)));
  Compensation c;
  if (s.step()) {
    c.error = Vec3(s.real(0), s.real(1), s.real(2));
    c.threshold = s.real(3);
  }
  return c;
}

void BehaviorLibrary::set_compensation(Arm arm, const Compensation& c) {
  set_compensations({{arm, c}});
}

void BehaviorLibrary::set_compensations(
    const std::vector<std::pair<Arm, Compensation>>& compensations) {
  for (const auto& [arm, c] : compensations)
    if (!c.error.allFinite() || !(c.threshold >= 0))
      throw_input_error(path(), "compensator", to_string(arm),
                        "has a non-finite error or threshold");
  sql::Transaction transaction(*db_);
  for (const auto& [arm, c] : compensations) {
    before_write(std::string("compensator ") + to_string(arm));
    sql::Statement s(db_->handle(),
                     "INSERT OR REPLACE INTO compensator(arm, error_x, error_y, error_z, threshold)"
                     " VALUES(?,?,?,?,?)");
    s.bind(1, std::string_view(to_string(arm)));
    s.bind(2, c.error.x()).bind(3, c.error.y()).bind(4, c.error.z()).bind(5, c.threshold);
    s.run();
  }
  before_write("commit");
  transaction.commit();
}

void BehaviorLibrary::set_write_hook(std::function<void(const std::string&)> hook) {
  hook_ = std::move(hook);
}

std::vector<Behavior> table4_behaviors() {
  struct Row {
    const char* name;
    int pre, post, internal;
    const char* model;  // what the behavior does beyond its features (LearnedModels)
  };
  // Table 4 gives lifting and dropping the features of reaching ({0, 0, 1}); how far they move
  // the hand is this project's choice, as if demonstrated: up 15 cm, down 10 cm.
  const Row rows[] = {
      {"reaching", 0, 1, 0, ""},
      {"pushing left", 1, 1, 0, ""},
      {"pushing right", 1, 1, 0, ""},
      {"pushing forward", 1, 1, 0, ""},
      {"moving", 0, 1, 0, ""},
      {"lifting", 0, 1, 0, R"({"displacement": [0, 0, 15]})"},
      {"dropping", 0, 1, 0, R"({"displacement": [0, 0, -10]})"},
      {"releasing", 3, 4, 0, ""},
      {"grasping", 1, 3, 0, ""},
      {"yo-yo motion", 3, 0, 1, ""},
  };
  std::vector<Behavior> behaviors;
  for (const Row& r : rows) {
    Behavior b = manual_behavior(r.name, r.pre, r.internal, r.post);
    b.original_model = r.model;
    b.models = parse_learned_models(b.original_model, "Table 4");
    behaviors.push_back(std::move(b));
  }
  return behaviors;
}

std::vector<Behavior> table4_library() {
  std::vector<Behavior> all{terminal(kStarting, Condition::unnecessary),
                            terminal(kEnding, Condition::terminal)};
  for (Behavior& b : table4_behaviors()) all.push_back(std::move(b));
  return all;
}

}  // namespace cogil
