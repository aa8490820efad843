// The editor: parse a command, apply its operations to a copy of the state, keep the state
// before for undo. See editor.h.
#include "generate/editor.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <random>

#include "edit_internal.h"
#include "generate/count_limits.h"
#include "generate/edit_operations.h"
#include "generate/edit_phrasing.h"
#include "generate/layout.h"
#include "generate/metrics.h"
#include "generate/object_resolution.h"
#include "generate/scene_geometry.h"

namespace generate {
namespace {

std::string trimmedLower(const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  while (!s.empty() &&
         (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '.' || s.back() == '!'))
    s.pop_back();
  size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}

bool placementChanged(const SceneObject& a, const SceneObject& b) {
  auto far = [](double x, double y) { return std::abs(x - y) > 1e-6; };
  const double turn = std::remainder(a.yaw_rad - b.yaw_rad, 2 * kb::kPi);
  return far(a.position_m.x, b.position_m.x) || far(a.position_m.y, b.position_m.y) ||
         far(a.position_m.z, b.position_m.z) || std::abs(turn) > 1e-6 ||
         far(a.size_m.x, b.size_m.x) || far(a.size_m.y, b.size_m.y) ||
         far(a.size_m.z, b.size_m.z) || a.support_parent != b.support_parent;
}

// The safety net's verdict (metrics.md plausibility). With `only`, collisions are tested only
// for pairs with one of those ids, and `before`'s other pairs are carried over (an edit
// changes nothing between objects it did not touch); floating and outside are judged whole.
kb::Result<SceneVerdict> judge(const Scene& scene, const kb::KnowledgeBase& kb, const std::set<std::string>* only,
                               const SceneVerdict* before, const std::set<std::string>& removed) {
  auto g = sceneGeometry(scene, &kb);
  if (!g) return g.error();
  PlausibilityContext context;
  context.scene = &scene;
  context.kb = &kb;
  context.walkable = false;
  context.collide_only_with = before ? only : nullptr;
  context.posed_meshes = true;
  Plausibility p = plausibility(*g, context);
  SceneVerdict v;
  for (const Penetration& x : p.penetrations) v.colliding_pairs.push_back({x.a, x.b});
  if (before && only) {
    for (const auto& [a, b] : before->colliding_pairs) {
      if (only->count(a) || only->count(b) || removed.count(a) || removed.count(b)) continue;
      v.colliding_pairs.push_back({a, b});
    }
  }
  v.unsupported = p.unsupported_ids;
  v.outside = p.out_of_room_ids;
  return v;
}

// Ids that collide, float or leave the room, in scene order, as the refusal names them.
std::vector<std::string> implausibleIds(const Scene& scene, const SceneVerdict& v) {
  std::set<std::string> colliding;
  for (const auto& [a, b] : v.colliding_pairs) colliding.insert(a), colliding.insert(b);
  std::vector<std::string> ids;
  for (const SceneObject& o : scene.objects) {
    if (colliding.count(o.id)) ids.push_back(o.id + " (colliding)");
  }
  for (const std::string& id : v.unsupported) ids.push_back(id + " (unsupported)");
  for (const std::string& id : v.outside) ids.push_back(id + " (outside the room)");
  return ids;
}

void diff(const Scene& before, const Scene& after, EditStep& step) {
  for (const SceneObject& o : after.objects) {
    const SceneObject* old = before.find(o.id);
    if (!old || old->category != o.category)
      step.added.push_back(o.id);
    else if (placementChanged(*old, o) || old->model_id != o.model_id ||
             old->tint_colour != o.tint_colour || old->tint_material != o.tint_material)
      step.changed.push_back(o.id);
  }
  for (const SceneObject& o : before.objects) {
    const SceneObject* now = after.find(o.id);
    if (!now || now->category != o.category) step.removed.push_back(o.id);
  }
}

}  // namespace

Editor::Editor(const kb::KnowledgeBase& kb, const TextParser& parser, Scene scene,
               EditorOptions options)
    : kb_(kb), parser_(parser), options_(options) {
  if (!scene.camera) scene.camera = generationCamera(scene.room);
  state_.camera = *scene.camera;
  state_.scene = std::move(scene);
}

kb::Result<EditStep> Editor::apply(const std::string& command) {
  const std::string word = trimmedLower(command);
  if (word == "undo") return undo();
  if (word == "redo") return redo();
  if (auto ids = parseSelectionCommand(command)) {
    // A click: the selection only, not an undoable step (edit_operations.h).
    for (const std::string& id : *ids) {
      if (!state_.scene.find(id)) return kb::fail("there is no object '" + id + "' in the scene");
    }
    EditStep step;
    step.command = command;
    state_.selection = *ids;
    step.selection = *ids;
    std::string list;
    for (const std::string& id : *ids) list += (list.empty() ? "" : ", ") + id;
    step.messages.push_back(ids->empty() ? "selection cleared" : "selected " + list);
    return step;
  }
  if (auto placement = parsePlacementCommand(command)) {
    if (!*placement) return placement->error();
    EditState next = state_;
    EditStep step;
    step.command = command;
    if (kb::Status s = placeObject(**placement, kb_, next, step); !s)
      return kb::fail(s.error().message + "; nothing changed");
    return commit(std::move(next), std::move(step));
  }
  // Phase: the line's commands, everyday phrasings rewritten; those the parser has no
  // operation for (turn by an angle, colour, clearing a surface) are applied here.
  std::vector<EditClause> clauses;
  bool special = false;
  for (const std::string& part : splitCommands(command)) {
    clauses.push_back(readClause(part));
    special = special || clauses.back().kind != EditClause::Kind::Parsed;
  }
  EditState next = state_;
  EditStep step;
  step.command = command;
  std::mt19937_64 rng(static_cast<uint64_t>(options_.seed) * 1000003ULL +
                      static_cast<uint64_t>(steps_) + 1);
  // One command: the parser alone. Several: each on its own, in order, on the same copy (a
  // later "it" or "the rug" finds what an earlier part made through the selection).
  if (!special && clauses.size() <= 1) {
    std::string text;
    for (const EditClause& c : clauses) text += (text.empty() ? "" : ". ") + c.text;
    if (text.empty()) text = command;
    if (kb::Status s = applyParsed(text, next, step, rng, ""); !s) return s.error();
    return commit(std::move(next), std::move(step));
  }
  for (const EditClause& c : clauses) {
    const std::string where = clauses.size() > 1 ? " (in \"" + c.text + "\")" : "";
    kb::Status s = c.kind == EditClause::Kind::Parsed ? applyParsed(c.text, next, step, rng, where)
                                                      : applySpecial(c, next, step);
    if (!s) {
      const std::string& m = s.error().message;
      if (m.size() >= 15 && m.compare(m.size() - 15, 15, "nothing changed") == 0) return s.error();
      return kb::fail(m + where + "; nothing changed");
    }
  }
  return commit(std::move(next), std::move(step));
}

kb::Status Editor::applyParsed(const std::string& command, EditState& next, EditStep& step,
                               std::mt19937_64& rng, const std::string& where) {
  auto parsed = parser_.parse(command);
  if (!parsed) return parsed.error();
  if (!parsed->isCommand()) {
    return kb::fail(
        "that reads as a description, not a command; say what to change (\"add a lamp\", \"move "
        "the chair to the left\")" +
        where);
  }
  if (!parsed->unused.empty()) {
    const UnusedWord& w = parsed->unused.front();
    std::string message = "did not understand '" + w.word + "'";
    if (!w.suggestions.empty()) message += "; did you mean " + w.suggestions.front() + "?";
    return kb::fail(message + where + "; nothing changed");
  }
  if (kb::Status s = checkCounts(*parsed, command, static_cast<int>(next.scene.objects.size()));
      !s) {
    return kb::fail(s.error().message + where + "; nothing changed");
  }
  // Phase: operations in order on the copy; the first failure discards it.
  std::map<std::string, std::vector<std::string>> bound;
  OperationContext context{kb_, *parsed, rng, options_.samples, options_.ray_visibility, bound};
  for (const Operation& op : parsed->operations) {
    kb::Status s = applyOperation(op, context, next, step);
    if (!s) {
      std::string what =
          where.empty() && parsed->operations.size() > 1 ? " (in \"" + op.text + "\")" : where;
      return kb::fail(s.error().message + what + "; nothing changed");
    }
  }
  return kb::ok();
}

kb::Result<std::vector<std::string>> Editor::resolvePhrase(const std::string& phrase,
                                                           const EditState& state,
                                                           EditStep& step) const {
  auto parsed = parser_.parse("select " + rewritePhrasing(phrase));
  if (!parsed) return parsed.error();
  if (!parsed->unused.empty())
    return kb::fail("did not understand '" + parsed->unused.front().word + "'");
  if (parsed->operations.empty() || parsed->operations.front().targets.empty())
    return kb::fail("'" + phrase + "' names no object of the scene");
  const Operation& op = parsed->operations.front();
  auto g = sceneGeometry(state.scene, &kb_);
  if (!g) return g.error();
  std::map<std::string, std::vector<std::string>> bound;
  ResolutionContext rc{state.scene, *g, kb_, state.selection, bound};
  std::vector<std::string> ids;
  for (const ObjectSpec& target : op.targets) {
    auto r = resolveObject(target, op.constraints, *parsed, rc);
    if (!r) return r.error();
    if (!r->note.empty()) step.messages.push_back(r->note);
    for (const std::string& id : r->ids)
      if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  return ids;
}

std::optional<Attributes> Editor::attributeWord(const std::string& word) const {
  auto parsed = parser_.parse("add a " + word + " box");
  if (!parsed || !parsed->unused.empty() || parsed->operations.empty() ||
      parsed->operations.front().targets.empty())
    return std::nullopt;
  const Attributes& a = parsed->operations.front().targets.front().attributes;
  if (a.colour.empty() && a.material.empty()) return std::nullopt;
  Attributes out;
  out.colour = a.colour;
  out.material = a.material;
  return out;
}

kb::Status Editor::applySpecial(const EditClause& clause, EditState& next, EditStep& step) {
  if (clause.kind == EditClause::Kind::Refused) return kb::fail(clause.message);
  std::optional<Attributes> attribute;
  if (clause.kind == EditClause::Kind::Recolour) {
    attribute = attributeWord(clause.word);
    if (!attribute) {
      const std::string verb = clause.text.substr(0, clause.text.find(' '));
      if (verb == "make" || verb == "turn") {
        // Not a colour: "make the table bigger" is the parser's.
        std::mt19937_64 rng(static_cast<uint64_t>(options_.seed) * 1000003ULL +
                            static_cast<uint64_t>(steps_) + 7);
        return applyParsed(rewritePhrasing(clause.text), next, step, rng, "");
      }
      // "paint the lamp": the last word is the object's; else a word that is no colour.
      const std::string whole = clause.object + " " + clause.word;
      EditStep scratch;
      const bool object_word = resolvePhrase(whole, next, scratch).ok();
      const std::string object = object_word ? whole : clause.object;
      return kb::fail((object_word ? "say which colour or material"
                                   : "'" + clause.word + "' is no colour or material I know") +
                      std::string("; say one (\"") + verb + " " + object + " blue\", \"make " +
                      object + " wooden\")");
    }
  }
  auto ids = resolvePhrase(clause.object, next, step);
  if (!ids) return ids.error();
  for (const std::string& id : *ids) {
    kb::Status s = kb::ok();
    switch (clause.kind) {
      case EditClause::Kind::Turn:
        s = edit_detail::turnObject(next, kb_, id, clause.turn_deg * kb::kPi / 180,
                                    step);
        break;
      case EditClause::Kind::Recolour:
        s = edit_detail::recolourObject(next, kb_, id, attribute->colour, attribute->material,
                                        step);
        break;
      case EditClause::Kind::ClearOn: {
        std::vector<std::string> gone = edit_detail::descendantsOf(next.scene, id);
        if (gone.empty()) return kb::fail("there is nothing on " + id);
        std::erase_if(next.scene.objects, [&](const SceneObject& o) {
          return std::find(gone.begin(), gone.end(), o.id) != gone.end();
        });
        std::string list;
        for (const std::string& g : gone) list += (list.empty() ? "" : ", ") + g;
        step.messages.push_back("removed what was on " + id + ": " + list);
        break;
      }
      default:
        break;
    }
    if (!s) return s;
  }
  if (clause.kind != EditClause::Kind::ClearOn) next.selection = *ids;
  return kb::ok();
}

kb::Result<EditStep> Editor::commit(EditState next, EditStep step) {
  const std::string command = step.command;
  // Phase: the safety net. No command may leave more objects colliding, floating or outside
  // the room than there were. Only what the command touched is tested again.
  diff(state_.scene, next.scene, step);
  if (!state_.verdict) {
    if (auto v = judge(state_.scene, kb_, nullptr, nullptr, {})) state_.verdict = std::make_shared<const SceneVerdict>(std::move(*v));
  }
  std::set<std::string> touched(step.added.begin(), step.added.end());
  touched.insert(step.changed.begin(), step.changed.end());
  for (const SceneObject& o : next.scene.objects) {
    const SceneObject* old = state_.scene.find(o.id);
    if (old && old->model_id != o.model_id) touched.insert(o.id);  // a new model, a new mesh
  }
  const std::set<std::string> removed(step.removed.begin(), step.removed.end());
  if (touched.empty() && removed.empty() && state_.verdict) {
    next.verdict = state_.verdict;
  } else {
    auto after = judge(next.scene, kb_, &touched, state_.verdict.get(), removed);
    if (!after) return after.error();
    next.verdict = std::make_shared<const SceneVerdict>(std::move(*after));
  }
  if (state_.verdict) {
    const std::vector<std::string> before_bad = implausibleIds(state_.scene, *state_.verdict);
    const std::vector<std::string> after_bad = implausibleIds(next.scene, *next.verdict);
    if (after_bad.size() > before_bad.size()) {
      std::string ids;
      for (const std::string& id : after_bad) ids += (ids.empty() ? "" : ", ") + id;
      return kb::fail("that would leave " + ids + "; nothing changed");
    }
  }
  std::erase_if(next.selection, [&](const std::string& id) { return !next.scene.find(id); });
  next.scene.provenance.commands.push_back(command);
  step.selection = next.selection;
  undo_.push_back(std::move(state_));
  rolled_redo_ = std::move(redo_);
  redo_.clear();
  state_ = std::move(next);
  ++steps_;
  last_ = LastChange::Command;
  return step;
}

void Editor::rollback() {
  switch (last_) {
    case LastChange::None:
      return;
    case LastChange::Command:
      state_ = std::move(undo_.back());
      undo_.pop_back();
      redo_ = std::move(rolled_redo_);
      break;
    case LastChange::Undo:
      undo_.push_back(std::move(state_));
      state_ = std::move(redo_.back());
      redo_.pop_back();
      break;
    case LastChange::Redo:
      redo_.push_back(std::move(state_));
      state_ = std::move(undo_.back());
      undo_.pop_back();
      break;
  }
  rolled_redo_.clear();
  --steps_;
  last_ = LastChange::None;
}

kb::Result<EditStep> Editor::undo() {
  if (undo_.empty()) return kb::fail("nothing to undo");
  EditStep step;
  step.command = "undo";
  diff(state_.scene, undo_.back().scene, step);
  step.messages.push_back("undid \"" + state_.scene.provenance.commands.back() + "\"");
  redo_.push_back(std::move(state_));
  state_ = std::move(undo_.back());
  undo_.pop_back();
  step.selection = state_.selection;
  ++steps_;
  last_ = LastChange::Undo;
  return step;
}

kb::Result<EditStep> Editor::redo() {
  if (redo_.empty()) return kb::fail("nothing to redo");
  EditStep step;
  step.command = "redo";
  diff(state_.scene, redo_.back().scene, step);
  undo_.push_back(std::move(state_));
  state_ = std::move(redo_.back());
  redo_.pop_back();
  step.messages.push_back("redid \"" + state_.scene.provenance.commands.back() + "\"");
  step.selection = state_.selection;
  ++steps_;
  last_ = LastChange::Redo;
  return step;
}

std::string editStepJson(const EditStep& step) {
  nlohmann::json j;
  j["ok"] = true;
  j["command"] = step.command;
  j["messages"] = step.messages;
  j["added"] = step.added;
  j["removed"] = step.removed;
  j["changed"] = step.changed;
  j["selection"] = step.selection;
  j["camera_changed"] = step.camera_changed;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string editErrorJson(const std::string& command, const std::string& error) {
  nlohmann::json j;
  j["ok"] = false;
  j["command"] = command;
  j["error"] = error;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace generate
