// Editing sessions (see editor_session.h). A command is one transaction: applied in memory,
// its files staged (written and flushed beside their targets), then journaled (the commit
// point), then the staged files renamed over the old ones. A failure before the journal line
// is durable takes the command back exactly; after it, the command stands.
#include "generate/editor_session.h"

#include <filesystem>

#include "generate/journal.h"
#include "generate/scene_json.h"
#include "kb/utf8.h"

namespace generate {
namespace fs = std::filesystem;

namespace {

// The digest of a scene as the session writes it.
std::string digestOf(const Scene& scene) { return sceneDigest(sceneToJson(scene)); }

// What to tell a person who must choose between the scene file and the journal.
std::string startAfresh(const std::string& scene_path) {
  return "to edit " + scene_path + " as it is now, delete " + journalPath(scene_path) + " and " +
         journalBasePath(scene_path);
}

// A note for each model the scene names that this KB does not hold: they are drawn and laid
// out as boxes, and their ids are kept in the file.
void noteUnknownModels(const Scene& scene, const kb::KnowledgeBase& kb,
                       std::vector<std::string>* notes) {
  if (!notes) return;
  for (const SceneObject& o : scene.objects) {
    if (o.model_id.empty()) continue;
    auto m = kb.model(o.model_id);
    if (m && !m->has_value()) {
      notes->push_back("note: " + o.id + ": model '" + o.model_id + "' is not in " + kb.path() +
                       "; it is kept in the scene and drawn as a box");
    }
  }
}

}  // namespace

kb::Status EditSession::startFresh(Scene scene) {
  const std::string digest = digestOf(scene);
  if (kb::Status s = writeSceneFile(scene, journalBasePath(scene_path_)); !s) return s;
  if (kb::Status s = startJournal(journalPath(scene_path_), digest); !s) return s;
  editor_ = std::make_unique<Editor>(kb_, parser_, std::move(scene), options_.editor);
  return kb::ok();
}

// Checks that SCENE.json (when present) is a scene this journal passed through: the last
// step's (normal) or the one before (killed between the journal line and the rename).
kb::Status EditSession::checkSceneFile(const Journal& journal) const {
  std::error_code ec;
  if (!fs::exists(scene_path_, ec) || journal.entries.empty()) return kb::ok();
  const JournalEntry& last = journal.entries.back();
  if (last.scene_digest.empty()) return kb::ok();  // an old journal without digests
  auto on_disk = readSceneFile(scene_path_);
  if (!on_disk) return on_disk.error();
  const std::string digest = digestOf(*on_disk);
  const std::string before = journal.entries.size() > 1
                                 ? journal.entries[journal.entries.size() - 2].scene_digest
                                 : journal.base_digest;
  if (digest == last.scene_digest || digest == before) return kb::ok();
  return kb::fail(
      scene_path_ +
      " was changed outside this editing session: it is neither the scene of its "
      "journal's last step nor the one before, so replaying the journal would overwrite it; " +
      startAfresh(scene_path_) + ", or delete " + scene_path_ +
      " to recover the journaled session");
}

// Replays a journal over the base; the scene files are rewritten with the result.
kb::Status EditSession::recover(const Journal& journal, std::vector<std::string>* notes) {
  const std::string base = journalBasePath(scene_path_), journal_path = journalPath(scene_path_);
  auto scene = readSceneFile(base);
  if (!scene) return scene.error();
  if (journal.has_header && digestOf(*scene) != journal.base_digest) {
    return kb::fail(journal_path + " does not belong to " + base +
                    " (the base was replaced after the journal "
                    "was started); " +
                    startAfresh(scene_path_));
  }
  if (kb::Status s = checkSceneFile(journal); !s) return s;
  editor_ = std::make_unique<Editor>(kb_, parser_, std::move(scene).value(), options_.editor);
  for (const JournalEntry& e : journal.entries) {
    auto step = editor_->apply(e.command);
    if (!step) {
      return kb::fail(journal_path + ": step " + std::to_string(e.step) + " (\"" + e.command +
                      "\") no longer applies: " + step.error().message +
                      " (the KB or the editor changed); " + startAfresh(scene_path_));
    }
  }
  if (!journal.entries.back().scene_digest.empty() &&
      digestOf(editor_->scene()) != journal.entries.back().scene_digest) {
    if (notes)
      notes->push_back(
          "note: the replayed scene differs from the one journaled (the KB or the editor changed)");
  }
  if (journal.torn) {
    if (kb::Status s = cutJournal(journal_path, journal.good_bytes); !s) return s;
  }
  journaled_ = static_cast<long long>(journal.entries.size());
  if (notes)
    notes->push_back("recovered " + std::to_string(journal.entries.size()) + " journaled commands");
  auto written = writeFiles();
  if (!written) return written.error();
  return kb::ok();
}

kb::Result<std::unique_ptr<EditSession>> EditSession::open(const std::string& scene_path,
                                                           const kb::KnowledgeBase& kb,
                                                           const TextParser& parser,
                                                           const SessionOptions& options,
                                                           std::vector<std::string>* notes) {
  std::unique_ptr<EditSession> session(new EditSession(kb, parser, options));
  session->scene_path_ = scene_path;
  const std::string journal_path = journalPath(scene_path), base = journalBasePath(scene_path);
  std::error_code ec;
  const bool has_journal = fs::exists(journal_path, ec), has_base = fs::exists(base, ec);
  auto journal = has_journal ? readJournal(journal_path, notes) : kb::Result<Journal>(Journal{});
  if (!journal) return journal.error();
  if (!journal->entries.empty() && !has_base) {
    return kb::fail(
        journal_path + " holds " + std::to_string(journal->entries.size()) + " commands but " +
        base + ", the scene they start from, is missing, so they cannot be replayed; to edit " +
        scene_path + " as it is now, delete " + journal_path);
  }
  if (!journal->entries.empty()) {
    if (kb::Status s = session->recover(*journal, notes); !s) return s.error();
    noteUnknownModels(session->editor_->scene(), kb, notes);
    return session;
  }
  // No command journaled: the scene file is the truth, whatever base there was.
  auto scene = readSceneFile(scene_path);
  if (!scene) return scene.error();
  if (has_journal && journal->has_header && notes && digestOf(*scene) != journal->base_digest) {
    notes->push_back(journal_path + " holds no command and " + scene_path +
                     " changed since it was started; editing " + scene_path + " as it is");
  }
  if (kb::Status s = session->startFresh(std::move(scene).value()); !s) return s.error();
  noteUnknownModels(session->editor_->scene(), kb, notes);
  return session;
}

kb::Result<EditStep> EditSession::apply(const std::string& command) {
  if (kb::Status s = kb::checkUtf8(command, "the command"); !s) return s.error();
  auto step = editor_->apply(command);
  if (!step) return step;
  // Phase: stage the files; a full disk stops here with nothing changed.
  StagedFiles staged;
  auto targets = stageFiles(staged);
  if (!targets) {
    editor_->rollback();
    return kb::fail(targets.error().message + "; nothing changed");
  }
  // Phase: the journal line, the commit point.
  const JournalEntry entry{journaled_ + 1, command, digestOf(editor_->scene())};
  if (kb::Status s = appendJournal(journalPath(scene_path_), entry); !s) {
    editor_->rollback();
    return kb::fail(s.error().message + "; nothing changed");
  }
  ++journaled_;
  // Phase: replace the files. The command is durable now; a failed rename is repaired by the
  // next command or the next open, which rewrite them.
  if (kb::Status s = staged.commit(); !s) {
    step->messages.push_back(
        "note: the command is journaled, but " + s.error().message +
        "; the files are rewritten by the next command or when the scene is opened again");
  }
  return step;
}

kb::Result<std::vector<std::string>> EditSession::saveAs(const std::string& path) const {
  fs::path p(path);
  OutputOptions out = outputOptions(p.stem().string());
  out.create_dir = false;
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  return writeSceneOutputs(editor_->scene(), kb_, dir, out);
}

OutputOptions EditSession::outputOptions(const std::string& stem) const {
  OutputOptions out;
  out.glb = options_.glb;
  out.png = options_.preview;
  out.stem = stem;
  return out;
}

kb::Result<std::vector<std::string>> EditSession::stageFiles(StagedFiles& staged) const {
  fs::path p(scene_path_);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  return stageSceneOutputs(editor_->scene(), kb_, dir, outputOptions(p.stem().string()), staged);
}

kb::Result<std::vector<std::string>> EditSession::writeFiles() const {
  StagedFiles staged;
  auto targets = stageFiles(staged);
  if (!targets) return targets.error();
  if (kb::Status s = staged.commit(); !s) return s.error();
  return targets;
}

}  // namespace generate
