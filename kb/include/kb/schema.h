// The KB schema version and text (schema/kb.sql, compiled in). A KB whose PRAGMA
// user_version differs from kSchemaVersion is refused with a message saying to rebuild it.
#pragma once

namespace kb {

/// Must equal the PRAGMA user_version in schema/kb.sql (a test checks it).
inline constexpr int kSchemaVersion = 3;

/// The full text of schema/kb.sql.
const char* schemaSql();

}  // namespace kb
