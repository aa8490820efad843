// A thin SQLite wrapper: the only code in the project that includes sqlite3.h.
//
// Both the readers (kb) and the writer (kbuild) go through it. Errors come back as values
// naming the database file and the SQL that failed; nothing throws. A Database owns its
// connection; a Statement owns a prepared statement and must not outlive its Database.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "kb/result.h"

struct sqlite3;
struct sqlite3_stmt;

namespace kb {

class Statement {
 public:
  Statement(Statement&& other) noexcept;
  Statement& operator=(Statement&& other) noexcept;
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;
  ~Statement();

  /// Binders take 1-based parameter indices and return *this for chaining.
  Statement& bind(int index, const std::string& value);
  Statement& bind(int index, double value);
  Statement& bind(int index, int64_t value);
  Statement& bind(int index, int value) { return bind(index, static_cast<int64_t>(value)); }
  Statement& bindNull(int index);
  Statement& bindOptional(int index, std::optional<double> value);

  /// Advances: true when a row is ready, false when done, an Error on failure.
  Result<bool> step();
  /// Runs a statement that returns no rows (or ignores them) and resets it for reuse.
  Status run();
  /// Clears bindings and rewinds.
  void reset();

  /// Column readers, 0-based; text of NULL is "".
  std::string text(int column) const;
  double real(int column) const;
  int64_t integer(int column) const;
  bool isNull(int column) const;
  /// Columns in the result rows.
  int columnCount() const;
  /// True when the column's value in this row is stored as a floating-point number.
  bool isReal(int column) const;

 private:
  friend class Database;
  Statement(sqlite3_stmt* stmt, const std::string* db_path) : stmt_(stmt), db_path_(db_path) {}
  sqlite3_stmt* stmt_ = nullptr;
  const std::string* db_path_ = nullptr;
};

class Database {
 public:
  enum class Mode { ReadOnly, Create };

  /// Opens a database file. ReadOnly fails when the file does not exist; Create makes it.
  static Result<std::unique_ptr<Database>> open(const std::string& path, Mode mode);
  ~Database();
  Database(const Database&) = delete;
  Database& operator=(const Database&) = delete;

  /// Executes one or more statements separated by semicolons.
  Status exec(const std::string& sql);
  Result<Statement> prepare(const std::string& sql);
  /// PRAGMA user_version.
  Result<int> userVersion();
  const std::string& path() const { return path_; }

 private:
  Database(sqlite3* db, std::string path) : db_(db), path_(std::move(path)) {}
  sqlite3* db_ = nullptr;
  std::string path_;
};

}  // namespace kb
