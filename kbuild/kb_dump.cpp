// The canonical dump of a KB (kb_dump.h): table names from sqlite_master, rows as text.
#include "kbuild/kb_dump.h"

#include <algorithm>
#include <cstdio>
#include <vector>

#include "kb/sqlite_db.h"

namespace kbuild {

namespace {

std::string value(const kb::Statement& st, int column) {
  if (st.isNull(column)) return "NULL";
  if (st.isReal(column)) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", st.real(column));
    return text;
  }
  return st.text(column);
}

}  // namespace

kb::Result<std::string> canonicalDump(const std::string& kb_path) {
  auto db = kb::Database::open(kb_path, kb::Database::Mode::ReadOnly);
  if (!db) return db.error();
  std::vector<std::string> tables;
  {
    auto st = (*db)->prepare(
        "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE 'sqlite_%' "
        "AND name NOT LIKE 'model_search%' AND name != 'corpus_state' ORDER BY name");
    if (!st) return st.error();
    for (auto row = st->step();; row = st->step()) {
      if (!row) return row.error();
      if (!row.value()) break;
      tables.push_back(st->text(0));
    }
  }
  std::vector<std::string> lines;
  for (const std::string& table : tables) {
    auto st = (*db)->prepare("SELECT * FROM \"" + table + "\"");
    if (!st) return st.error();
    for (auto row = st->step();; row = st->step()) {
      if (!row) return row.error();
      if (!row.value()) break;
      std::string line = table;
      for (int c = 0; c < st->columnCount(); ++c) line += "|" + value(*st, c);
      if (table == "meta" && line.rfind("meta|built_at|", 0) == 0) continue;
      lines.push_back(std::move(line));
    }
  }
  std::sort(lines.begin(), lines.end());
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

}  // namespace kbuild
