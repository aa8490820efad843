// The session journal: every applied edit command, one JSON line each, appended and flushed to
// disk (fsync) before the scene file is rewritten, so that a session killed at any moment
// loses nothing. Beside SCENE.json: SCENE.json.journal (the commands) and SCENE.json.base (the
// scene the journal starts from, written once, atomically, before the first line).
//
// Recovery replays the journal over the base; because the editor seeds each step by its
// number, the replay reproduces the scene exactly. A torn last line (a kill mid-write) is
// ignored and reported: its command had not been acknowledged.
#pragma once
#include <string>
#include <vector>

#include "kb/result.h"

namespace generate {

struct JournalEntry {
  long long step = 0;   ///< 1-based order in the session.
  std::string command;  ///< As typed ("undo" and "redo" included).
};

/// SCENE.json.journal and SCENE.json.base for a scene file path.
std::string journalPath(const std::string& scene_path);
std::string journalBasePath(const std::string& scene_path);

/// Appends one line and fsyncs it. Errors: the file cannot be opened or written.
kb::Status appendJournal(const std::string& path, const JournalEntry& entry);

/// The entries of a journal, in order; a missing file gives none. A malformed last line is
/// skipped with a note in `notes`; a malformed line before the last is an error (named with
/// its line number).
kb::Result<std::vector<JournalEntry>> readJournal(const std::string& path,
                                                  std::vector<std::string>* notes = nullptr);

}  // namespace generate
