// Editing sessions: journal first, then the atomic rewrite (see editor_session.h).
#include "generate/editor_session.h"

#include <filesystem>

#include "generate/journal.h"
#include "generate/scene_json.h"

namespace generate {
namespace fs = std::filesystem;

kb::Result<std::unique_ptr<EditSession>> EditSession::open(const std::string& scene_path,
                                                           const kb::KnowledgeBase& kb,
                                                           const TextParser& parser,
                                                           const SessionOptions& options,
                                                           std::vector<std::string>* notes) {
  std::unique_ptr<EditSession> session(new EditSession(kb, options));
  session->scene_path_ = scene_path;
  const std::string journal = journalPath(scene_path), base = journalBasePath(scene_path);
  std::error_code ec;
  const bool recovering = fs::exists(journal, ec) && fs::exists(base, ec);
  auto scene = readSceneFile(recovering ? base : scene_path);
  if (!scene) return scene.error();
  if (!recovering) {
    if (kb::Status s = writeSceneFile(*scene, base); !s) return s.error();
  }
  session->editor_ = std::make_unique<Editor>(kb, parser, std::move(scene).value(), options.editor);
  if (recovering) {
    auto entries = readJournal(journal, notes);
    if (!entries) return entries.error();
    for (const JournalEntry& e : *entries) {
      auto step = session->editor_->apply(e.command);
      if (!step)
        return kb::fail(journal + ": step " + std::to_string(e.step) + " (\"" + e.command +
                        "\") no longer applies: " + step.error().message);
    }
    session->journaled_ = static_cast<long long>(entries->size());
    if (notes)
      notes->push_back("recovered " + std::to_string(entries->size()) + " journaled commands");
    auto written = session->writeFiles();
    if (!written) return written.error();
  }
  return session;
}

kb::Result<EditStep> EditSession::apply(const std::string& command) {
  auto step = editor_->apply(command);
  if (!step) return step;
  if (kb::Status s = appendJournal(journalPath(scene_path_), {journaled_ + 1, command}); !s) {
    // Not journaled: take it back so that memory and disk agree.
    (void)editor_->undo();
    return s.error();
  }
  ++journaled_;
  if (options_.json || options_.glb || options_.preview) {
    auto written = writeOutputs(scene_path_, options_.json);
    if (!written) return written.error();
  }
  return step;
}

kb::Result<std::vector<std::string>> EditSession::saveAs(const std::string& path) const {
  return writeOutputs(path, true);
}

kb::Result<std::vector<std::string>> EditSession::writeOutputs(const std::string& path, bool json) const {
  fs::path p(path);
  OutputOptions out;
  out.json = json;
  out.glb = options_.glb;
  out.png = options_.preview;
  out.stem = p.stem().string();
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  return writeSceneOutputs(editor_->scene(), kb_, dir, out);
}

kb::Result<std::vector<std::string>> EditSession::writeFiles() const { return saveAs(scene_path_); }

}  // namespace generate
