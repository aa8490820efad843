// The session journal: every applied edit command, one JSON line each, appended and flushed to
// disk (fsync), so that a session killed at any moment loses nothing. Beside SCENE.json:
// SCENE.json.journal (the commands) and SCENE.json.base (the scene the journal starts from,
// written once, atomically, before the journal is started).
//
// The first line ties the journal to its base: {"journal":"sceneseer-edit","version":1,
// "base":D} with D the digest of the base scene. Each command line carries its step number
// (1, 2, 3, ... with no gap or repeat) and the digest of the scene after it:
// {"step":1,"command":"add a rug","scene":D1}. Digests are of the scene's JSON text as
// sceneToJson writes it, so recovery can tell whether SCENE.json is the journal's last scene,
// the one before (killed before the rewrite), or something else (changed outside the session).
// Journals written before the header existed (no first line, no digests) are still read.
//
// A torn last line (a kill mid-write) is ignored and reported: its command had not been
// acknowledged. A line that fails to append is cut off again, so the journal never keeps half
// a line in the middle.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"

namespace generate {

struct JournalEntry {
  long long step = 0;        ///< 1-based order in the session.
  std::string command;       ///< As typed ("undo" and "redo" included).
  std::string scene_digest;  ///< sceneDigest() of the scene after the step; empty in old journals.
};

struct Journal {
  std::string base_digest;  ///< From the header; empty for a journal without one.
  bool has_header = false;
  std::vector<JournalEntry> entries;
  bool torn = false;      ///< A torn last line was ignored.
  size_t good_bytes = 0;  ///< Length of the file up to the end of the last good line.
};

/// SCENE.json.journal and SCENE.json.base for a scene file path.
std::string journalPath(const std::string& scene_path);
std::string journalBasePath(const std::string& scene_path);

/// A short fixed-length digest (16 hex digits, FNV-1a 64) of a scene's JSON text. Not a
/// security measure: it tells files apart that should be equal.
std::string sceneDigest(std::string_view scene_json);

/// Cuts the journal back to `bytes` (Journal::good_bytes: a torn last line goes) and fsyncs it.
kb::Status cutJournal(const std::string& path, size_t bytes);

/// Replaces the journal with its header line alone, atomically. Errors: cannot write.
kb::Status startJournal(const std::string& path, const std::string& base_digest);

/// Appends one line and fsyncs it; on failure the journal is cut back to its previous length.
/// Errors: the file cannot be opened or written (the disk is full, say).
kb::Status appendJournal(const std::string& path, const JournalEntry& entry);

/// The journal at `path`; a missing or empty file gives no header and no entries. A malformed
/// last line is skipped with a note in `notes`. Errors, named with path:line: a malformed line
/// before the last, a step number that repeats the previous one (a duplicated line) or skips
/// one, a command that is not valid UTF-8.
kb::Result<Journal> readJournal(const std::string& path, std::vector<std::string>* notes = nullptr);

}  // namespace generate
