// An editing session on a scene file: the editor plus the journal and the scene's files.
//
// Opening a scene with a journal beside it replays the journal over the base scene (recovery
// after a crash or kill); without one, the scene is copied to the base first. Each applied
// command is journaled (fsync) before the scene's files are rewritten, each atomically.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "generate/editor.h"
#include "generate/generator.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct SessionOptions {
  EditorOptions editor;
  /// Rewrite SCENE.json after each command. The journal alone makes a command durable (recovery
  /// replays it over the base), so a server that serves the scene from memory may turn this off
  /// and call writeFiles() when it lets the session go.
  bool json = true;
  bool glb = true;       ///< Rewrite SCENE.glb beside the JSON after each command.
  bool preview = false;  ///< Rewrite the PNG preview after each command.
};

class EditSession {
 public:
  /// Opens `scene_path` (and replays its journal if there is one). `notes` receives what
  /// recovery did. Errors: unreadable scene, base or journal; a journaled command that no
  /// longer applies (the KB changed).
  static kb::Result<std::unique_ptr<EditSession>> open(const std::string& scene_path,
                                                       const kb::KnowledgeBase& kb,
                                                       const TextParser& parser,
                                                       const SessionOptions& options,
                                                       std::vector<std::string>* notes = nullptr);
  /// Applies a command; on success journals it, then rewrites the files. A command that fails
  /// changes nothing, on disk or in memory.
  kb::Result<EditStep> apply(const std::string& command);
  /// Writes the current scene (JSON, and GLB/preview as configured) to another JSON path.
  kb::Result<std::vector<std::string>> saveAs(const std::string& path) const;
  /// Rewrites the session's own files (the JSON always, GLB and preview as configured).
  kb::Result<std::vector<std::string>> writeFiles() const;

  const Editor& editor() const { return *editor_; }
  const std::string& scenePath() const { return scene_path_; }

 private:
  EditSession(const kb::KnowledgeBase& kb, SessionOptions options) : kb_(kb), options_(options) {}
  kb::Result<std::vector<std::string>> writeOutputs(const std::string& path, bool json) const;
  const kb::KnowledgeBase& kb_;
  SessionOptions options_;
  std::string scene_path_;
  std::unique_ptr<Editor> editor_;
  long long journaled_ = 0;
};

}  // namespace generate
