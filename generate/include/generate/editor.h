// The scene editor: SceneSeer's interactive editing. The state Z = (scene, selection, camera);
// one command (text) is parsed into operations that are applied in order, each mapping Z to
// Z'. A command either applies whole or changes nothing and says why.
//
// Design: every step keeps the whole previous state (scenes are small), so undo and redo of
// any depth are a swap of states. Each applied step draws its random numbers from a generator
// seeded by (seed, step number), so replaying the same commands (a journal, journal.h) gives
// the same scene. "undo" and "redo" typed as commands are honoured too.
#pragma once
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "generate/scene.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct EditClause;  // edit_phrasing.h

/// What the editor's safety net found in a scene (metrics.md plausibility): the colliding
/// pairs, and the objects floating or outside the room.
struct SceneVerdict {
  std::vector<std::pair<std::string, std::string>> colliding_pairs;
  std::vector<std::string> unsupported, outside;
};

/// Z: what a command acts on.

struct EditState {
  Scene scene;
  std::vector<std::string> selection;  ///< Scene ids.
  Camera camera;                       ///< The viewer's camera (also scene.camera).
  /// The safety net's verdict on `scene`, once judged (shared by the states of undo and redo).
  std::shared_ptr<const SceneVerdict> verdict;
};

struct EditorOptions {
  long long seed = 1;
  int samples = 240;           ///< Layout proposals per object re-placed.
  bool ray_visibility = true;  ///< LookAt with Embree rays; false: every object counts as visible.
};

/// What one applied command did.
struct EditStep {
  std::string command;
  std::vector<std::string> messages;  ///< One line per operation, plus notes on ambiguity.
  std::vector<std::string> added, removed,
      changed;  ///< Scene ids (changed: moved, turned, resized, re-supported, recoloured).
  std::vector<std::string> selection;  ///< After the step.
  bool camera_changed = false;
};

class Editor {
 public:
  /// `kb` and `parser` must outlive the editor. The camera is the scene's, or the generation
  /// camera of its room when it has none.
  Editor(const kb::KnowledgeBase& kb, const TextParser& parser, Scene scene,
         EditorOptions options = {});

  /// Parses and applies one command ("undo", "redo", a direct placement "@place ID X Y YAW"
  /// and a selection "@select ID...", edit_operations.h, included). On error the state is
  /// unchanged and the message says why: the words not understood, the object that could not
  /// be found or is ambiguous, the placement that could not be made.
  kb::Result<EditStep> apply(const std::string& command);
  /// Steps back (forward) one applied command. Errors: nothing to undo (redo).
  kb::Result<EditStep> undo();
  kb::Result<EditStep> redo();
  /// Takes back the last successful apply(), undo() or redo() exactly, its step number
  /// included, as if it had never been called: for a caller that could not make the step
  /// durable. Does nothing when there is nothing to take back (at most one step is kept).
  void rollback();

  const EditState& state() const { return state_; }
  const Scene& scene() const { return state_.scene; }
  int undoDepth() const { return static_cast<int>(undo_.size()); }
  int redoDepth() const { return static_cast<int>(redo_.size()); }
  /// Commands applied and not undone, in order (the scene's provenance.commands).
  const std::vector<std::string>& history() const { return state_.scene.provenance.commands; }

 private:
  /// The safety net (no more implausible objects than before), then `next` becomes the state.
  kb::Result<EditStep> commit(EditState next, EditStep step);
  /// Parses `command` and applies its operations to `next`; `where` names the part of a line.
  kb::Status applyParsed(const std::string& command, EditState& next, EditStep& step,
                         std::mt19937_64& rng, const std::string& where);
  /// Applies a command the parser has no operation for (edit_phrasing.h).
  kb::Status applySpecial(const EditClause& clause, EditState& next, EditStep& step);
  /// The scene ids an object phrase ("the chair on the left") means in `state`.
  kb::Result<std::vector<std::string>> resolvePhrase(const std::string& phrase,
                                                     const EditState& state, EditStep& step) const;
  /// The colour or material a word names ("wooden" -> material wood), or nullopt.
  std::optional<Attributes> attributeWord(const std::string& word) const;

  const kb::KnowledgeBase& kb_;
  const TextParser& parser_;
  EditorOptions options_;
  EditState state_;
  std::vector<EditState> undo_, redo_;
  long long steps_ = 0;  ///< Applied commands so far (seeds the next one).
  enum class LastChange { None, Command, Undo, Redo } last_ = LastChange::None;
  std::vector<EditState> rolled_redo_;  ///< The redo list the last command cleared.
  /// How many objects of state_ collide, float or leave the room, when known.
};

/// One JSON object for a step: {"ok":true,"command":...,"messages":[...],"added":[...],...}.
std::string editStepJson(const EditStep& step);
/// The same for a failed command: {"ok":false,"command":...,"error":...}.
std::string editErrorJson(const std::string& command, const std::string& error);

}  // namespace generate
