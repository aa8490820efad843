// An editing session on a scene file: the editor plus the journal and the scene's files.
//
// Opening a scene whose journal holds commands replays them over the base scene (recovery after
// a crash or kill), after checking that the journal belongs to that base and that the scene
// file is one the journal passed through; anything else is refused with a message saying what
// to delete. Without journaled commands, the scene file is taken as it is and becomes the new
// base. A command is acknowledged only once it is durable: its files are staged first (a full
// disk stops it there, with nothing changed), then it is journaled (fsync), then the staged
// files replace the old ones.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "generate/editor.h"
#include "generate/generator.h"
#include "generate/journal.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct SessionOptions {
  EditorOptions editor;
  bool glb = true;       ///< Rewrite SCENE.glb beside the JSON after each command.
  bool preview = false;  ///< Rewrite the PNG preview after each command.
};

class EditSession {
 public:
  /// Opens `scene_path` (and replays its journal if it holds commands). `notes` receives what
  /// recovery did. Errors: unreadable scene, base or journal; a journal whose base is missing
  /// or is another scene; a scene file changed outside the session; a duplicated or missing
  /// journal step; a journaled command that no longer applies (the KB changed).
  static kb::Result<std::unique_ptr<EditSession>> open(const std::string& scene_path,
                                                       const kb::KnowledgeBase& kb,
                                                       const TextParser& parser,
                                                       const SessionOptions& options,
                                                       std::vector<std::string>* notes = nullptr);
  /// Applies a command; on success stages the files, journals it, then replaces the files. A
  /// command that fails (not understood, not valid UTF-8, a full disk) changes nothing, on disk
  /// or in memory.
  kb::Result<EditStep> apply(const std::string& command);
  /// Writes the current scene (JSON, and GLB/preview as configured) to another JSON path.
  /// Errors: the folder does not exist (it is not created), or the files cannot be written.
  kb::Result<std::vector<std::string>> saveAs(const std::string& path) const;
  /// Rewrites the session's own files.
  kb::Result<std::vector<std::string>> writeFiles() const;

  const Editor& editor() const { return *editor_; }
  const std::string& scenePath() const { return scene_path_; }

 private:
  EditSession(const kb::KnowledgeBase& kb, const TextParser& parser, SessionOptions options)
      : kb_(kb), parser_(parser), options_(options) {}
  kb::Status startFresh(Scene scene);
  kb::Status recover(const Journal& journal, std::vector<std::string>* notes);
  kb::Status checkSceneFile(const Journal& journal) const;
  OutputOptions outputOptions(const std::string& stem) const;
  kb::Result<std::vector<std::string>> stageFiles(StagedFiles& staged) const;

  const kb::KnowledgeBase& kb_;
  const TextParser& parser_;
  SessionOptions options_;
  std::string scene_path_;
  std::unique_ptr<Editor> editor_;
  long long journaled_ = 0;
};

}  // namespace generate
