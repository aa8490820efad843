// SQLite behind kb/sqlite_db.h. Every failure becomes an Error naming the database file.
#include "kb/sqlite_db.h"

#include <sqlite3.h>

#include <filesystem>

namespace kb {

namespace {
std::string describe(sqlite3* db, const std::string& path, const std::string& what) {
  return path + ": " + what + ": " + (db ? sqlite3_errmsg(db) : "out of memory");
}
}  // namespace

Statement::Statement(Statement&& other) noexcept : stmt_(other.stmt_), db_path_(other.db_path_) {
  other.stmt_ = nullptr;
}

Statement& Statement::operator=(Statement&& other) noexcept {
  if (this != &other) {
    sqlite3_finalize(stmt_);
    stmt_ = other.stmt_;
    db_path_ = other.db_path_;
    other.stmt_ = nullptr;
  }
  return *this;
}

Statement::~Statement() { sqlite3_finalize(stmt_); }

Statement& Statement::bind(int index, const std::string& value) {
  sqlite3_bind_text(stmt_, index, value.data(), static_cast<int>(value.size()), SQLITE_TRANSIENT);
  return *this;
}
Statement& Statement::bind(int index, double value) {
  sqlite3_bind_double(stmt_, index, value);
  return *this;
}
Statement& Statement::bind(int index, int64_t value) {
  sqlite3_bind_int64(stmt_, index, value);
  return *this;
}
Statement& Statement::bindNull(int index) {
  sqlite3_bind_null(stmt_, index);
  return *this;
}
Statement& Statement::bindOptional(int index, std::optional<double> value) {
  return value ? bind(index, *value) : bindNull(index);
}

Result<bool> Statement::step() {
  int rc = sqlite3_step(stmt_);
  if (rc == SQLITE_ROW) return true;
  if (rc == SQLITE_DONE) return false;
  sqlite3* db = sqlite3_db_handle(stmt_);
  return fail(describe(db, *db_path_, std::string("while running '") + sqlite3_sql(stmt_) + "'"));
}

Status Statement::run() {
  Result<bool> r = step();
  while (r.ok() && r.value()) r = step();
  reset();
  if (!r.ok()) return r.error();
  return ok();
}

void Statement::reset() {
  sqlite3_reset(stmt_);
  sqlite3_clear_bindings(stmt_);
}

std::string Statement::text(int column) const {
  const unsigned char* t = sqlite3_column_text(stmt_, column);
  if (!t) return {};
  return std::string(reinterpret_cast<const char*>(t),
                     static_cast<size_t>(sqlite3_column_bytes(stmt_, column)));
}
double Statement::real(int column) const { return sqlite3_column_double(stmt_, column); }
int64_t Statement::integer(int column) const { return sqlite3_column_int64(stmt_, column); }
bool Statement::isNull(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_NULL;
}

int Statement::columnCount() const { return sqlite3_column_count(stmt_); }

bool Statement::isReal(int column) const {
  return sqlite3_column_type(stmt_, column) == SQLITE_FLOAT;
}

Result<std::unique_ptr<Database>> Database::open(const std::string& path, Mode mode) {
  if (mode == Mode::ReadOnly && !std::filesystem::exists(path)) {
    return fail(path + ": no such KB file (build one with `kbuild models`, or pass --kb)");
  }
  sqlite3* db = nullptr;
  int flags = mode == Mode::ReadOnly ? SQLITE_OPEN_READONLY
                                     : (SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
  int rc = sqlite3_open_v2(path.c_str(), &db, flags | SQLITE_OPEN_NOMUTEX, nullptr);
  if (rc != SQLITE_OK) {
    std::string message = describe(db, path, "cannot open");
    sqlite3_close(db);
    return fail(message);
  }
  sqlite3_busy_timeout(db, 2000);
  return std::unique_ptr<Database>(new Database(db, path));
}

Database::~Database() { sqlite3_close(db_); }

Status Database::exec(const std::string& sql) {
  char* message = nullptr;
  int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  if (rc != SQLITE_OK) {
    std::string text = path_ + ": " + (message ? message : "error") + " (in SQL: " +
                       sql.substr(0, 80) + ")";
    sqlite3_free(message);
    return fail(text);
  }
  return ok();
}

Result<Statement> Database::prepare(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  int rc = sqlite3_prepare_v2(db_, sql.c_str(), static_cast<int>(sql.size()), &stmt, nullptr);
  if (rc != SQLITE_OK) {
    return fail(describe(db_, path_, "cannot prepare '" + sql.substr(0, 80) + "'"));
  }
  return Statement(stmt, &path_);
}

Result<int> Database::userVersion() {
  auto stmt = prepare("PRAGMA user_version");
  if (!stmt) return stmt.error();
  auto row = stmt->step();
  if (!row) return row.error();
  if (!row.value()) return fail(path_ + ": cannot read PRAGMA user_version");
  return static_cast<int>(stmt->integer(0));
}

}  // namespace kb
