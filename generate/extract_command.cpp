// Reading a command clause: VERB TARGETS [PLACE | DIRECTION | FACTOR | with NEW] into one
// operation (docs/command_language.md), its targets, references and goal constraints.
#include <algorithm>
#include <set>

#include "extractor.h"

namespace generate {

// The spec of a command's object: resolved against the text's objects when definite.
std::string Extractor::commandObject(Mention& m, bool definite, bool allow_selection) {
  if (m.pronoun) {
    std::string id = lastObject(m.pronoun_word == "them" || m.pronoun_word == "they");
    if (id.empty() && allow_selection) {
      // "remove it" with nothing named before: the editor's current selection.
      ObjectSpec spec;
      spec.id = "o" + std::to_string(objects_.size() + 1);
      spec.word = m.pronoun_word;
      spec.definite = true;
      spec.sentence = sentence_;
      objects_.push_back(spec);
      in_template_.push_back(false);
      id = spec.id;
    }
    m.id = id;
    if (!id.empty()) touch(id);
    recordItem(m);
    return id;
  }
  if (m.np.category.empty()) return "";
  m.id = materialise(m.np, definite, false);
  recordItem(m);
  return m.id;
}

std::string Extractor::command(int p, int e) {
  const Item& verb = items_[p];
  consumed_[p] = true;
  const int verb_item = p;
  ++p;
  // "Create a bedroom with a bed", "give me a living room": a room to make is a description.
  if (p < e && items_[p].kind == ItemKind::NounPhrase && !items_[p].np.scene_type.empty() &&
      verb.entry.operation == OperationKind::Insert) {
    description_clause_ = true;
    description(p, e);
    return "";
  }
  Operation op;
  op.kind = *verb.entry.operation;
  op.factor = 1.0;
  const std::string special = verb.entry.special;
  op.text = clauseText(verb_item, e);
  std::vector<Mention> targets =
      list(p, e, op.kind == OperationKind::Insert || special == "insert_or_move", true);
  if (targets.empty()) {
    addUnused(verb.begin, verb.end, "a command with no object it applies to", {});
    return "";
  }
  if (special == "insert_or_move") {
    const Mention& first = targets.front();
    const bool definite = first.pronoun || first.np.definite || first.np.all;
    op.kind = definite ? OperationKind::Move : OperationKind::Insert;
  }
  const bool inserting = op.kind == OperationKind::Insert;
  const bool goals = inserting || op.kind == OperationKind::Move;
  // Targets.
  std::vector<std::string> target_ids;
  for (auto& t : targets) {
    const bool definite = !inserting || t.np.definite || t.pronoun;
    const bool bare = !t.pronoun && !t.np.definite && !t.np.explicit_count;
    // "remove a chair": any one of the scene's chairs (the editor's rule picks which).
    bool indefinite = false;
    if (!inserting && !t.pronoun && t.item >= 0 && tokens_) {
      for (int k = items_[t.item].begin; k < t.np.span_begin && k < (int)tokens_->size(); ++k) {
        const std::string& w = (*tokens_)[k].text;
        indefinite = indefinite || w == "a" || w == "an" || w == "any";
      }
    }
    const std::string id =
        commandObject(t, inserting ? (definite && !bare ? true : false) : !indefinite, true);
    if (id.empty()) continue;
    target_ids.push_back(id);
  }
  if (target_ids.empty()) {
    return "";  // every target was an unknown word; they are reported
  }
  const std::string first = target_ids.front();
  Context context{"", first};
  for (size_t k = 0; k < targets.size(); ++k) {
    if (targets[k].id.empty()) continue;
    for (auto& attach : targets[k].attaches) {
      // "change the lamp to a floor lamp", "replace X by Y": the replacement.
      if (op.kind == OperationKind::Replace && !op.replacement && attach.objects.size() == 1 &&
          (attach.words == "to" || attach.words == "into" || attach.words == "by" ||
           attach.words == "for")) {
        Mention& m = attach.objects.front();
        if (!m.pronoun && !m.np.category.empty()) {
          const std::string id = commandObject(m, m.np.definite, false);
          op.replacement = *object(id);
        }
        continue;
      }
      // "add a lamp and a vase to the table": the last target's goal is every target's that
      // has none of its own ("put a plant on the cabinet and a clock on the wall": not the plant).
      if (goals && k + 1 == targets.size() && targets.size() > 1) {
        for (size_t j = 0; j < targets.size(); ++j) {
          if (targets[j].id.empty() || (j != k && !targets[j].attaches.empty())) continue;
          // "put a printer on it and a plant next to it": the plant's "it" is the cabinet the
          // command is about, not the printer added with it.
          Attach copy = attach;
          applyGoal(op, targets[j].id, copy, j == 0 ? context : Context{"", "", targets[j].id, {}});
          attach.objects = copy.objects;
        }
        continue;
      }
      if (!goals) {
        apply(targets[k].id, attach, context, op.constraints, false);
        continue;
      }
      if (op.kind == OperationKind::Move && !attach.direction.empty() && attach.objects.empty()) {
        op.direction = attach.direction;
        continue;
      }
      applyGoal(op, targets[k].id, attach, context);
    }
    readOf(targets[k], op.constraints, false);
    if (!targets[k].with_items.empty()) readWithCommand(targets[k].id, targets[k].with_items, op);
  }
  // What follows the targets.
  while (p < e) {
    const Item& item = items_[p];
    if (item.kind == ItemKind::Spatial && item.text == "by" && p + 1 < e &&
        items_[p + 1].kind == ItemKind::Number) {
      if (readAmount(op, p, e)) continue;
    }
    if (item.kind == ItemKind::Spatial) {
      if (op.kind == OperationKind::Replace &&
          (item.text == "by" || item.text == "to" || item.text == "into" || item.text == "for") &&
          isMentionStart(p + 1, e)) {
        consumed_[p++] = true;
        replacement(op, p, e);
        continue;
      }
      Attach attach;
      if (!spatial(p, e, attach)) break;
      for (const auto& id : target_ids) {
        Attach copy = attach;
        if (goals) {
          applyGoal(op, id, copy, context);
        } else {
          apply(id, copy, context, op.constraints, false);
        }
        attach.objects = copy.objects;
      }
      continue;
    }
    if (item.kind == ItemKind::With && op.kind == OperationKind::Replace &&
        isMentionStart(p + 1, e)) {
      consumed_[p++] = true;
      replacement(op, p, e);
      continue;
    }
    if (item.kind == ItemKind::Word && item.text == "for" && op.kind == OperationKind::Replace &&
        isMentionStart(p + 1, e)) {
      consumed_[p++] = true;
      replacement(op, p, e);
      continue;
    }
    if (item.kind == ItemKind::Direction) {
      consumed_[p++] = true;
      const std::string value = item.entry.value;
      if ((value == "closer" || value == "away") && isMentionStart(p, e)) {
        auto m = mention(p, e, false, false);
        const std::string ref = commandObject(*m, true, false);
        if (special == "face" && value == "closer") {
          addConstraint(op.constraints, Relation::Facing, first, ref);
        } else {
          op.direction = value;
          op.direction_reference = ref;
        }
        continue;
      }
      op.direction = value;
      continue;
    }
    if (item.kind == ItemKind::Comparative) {
      consumed_[p++] = true;
      if (op.factor == 1.0) op.factor = item.entry.factor;  // "3 times bigger" keeps the 3
      if (op.kind != OperationKind::Scale && special == "make") op.kind = OperationKind::Scale;
      continue;
    }
    if (item.kind == ItemKind::Number || (item.kind == ItemKind::Word && item.text == "by")) {
      if (readAmount(op, p, e)) continue;
      break;
    }
    if (item.kind == ItemKind::NounPhrase && item.np.attributes_only && special == "make") {
      consumed_[p++] = true;
      return "\"" + op.text +
             "\": changing an object's colour, material or other attribute is not an operation; "
             "use \"replace the X with a red X\"";
    }
    break;
  }
  if (special == "make" && op.factor == 1.0) {
    // "make" with no comparative: nothing the editor can do.
    bool facing = std::any_of(op.constraints.begin(), op.constraints.end(),
                              [](const Constraint& c) { return c.relation == Relation::Facing; });
    if (!facing) {
      addUnused(verb.begin, verb.end, "\"make\" needs bigger or smaller (scale) or \"face X\"", {});
      return "";
    }
    op.kind = OperationKind::Move;
  }
  if (op.kind == OperationKind::Scale && op.factor == 1.0) op.factor = verb.entry.factor;
  if (op.kind == OperationKind::Replace && !op.replacement) {
    return "\"" + op.text + "\": replace needs the new object (\"replace the lamp with a vase\")";
  }
  if (op.kind != OperationKind::Scale) op.factor = 1.0;
  // Collect specs: targets, then every other object the constraints name.
  std::set<std::string> seen;
  for (const auto& id : target_ids) {
    if (seen.insert(id).second) op.targets.push_back(*object(id));
  }
  // Objects named with the targets ("a bowl of fruit") are targets of an insert too.
  if (inserting) {
    for (const auto& id : pending_of_) {
      if (object(id) && seen.insert(id).second) op.targets.push_back(*object(id));
    }
  }
  pending_of_.clear();
  std::vector<std::string> others;
  for (const auto& c : op.constraints) {
    for (const auto& id : {c.a, c.b}) {
      if (!id.empty() && !seen.count(id)) {
        seen.insert(id);
        others.push_back(id);
      }
    }
  }
  if (!op.direction_reference.empty() && !seen.count(op.direction_reference))
    others.push_back(op.direction_reference);
  for (const auto& id : others) {
    if (const ObjectSpec* o = object(id)) op.references.push_back(*o);
  }
  if (goals) {
    for (const auto& c : op.constraints) {
      if (c.relation == Relation::On && c.a == first) {
        op.support = c.b;
        break;
      }
    }
  }
  out_.operations.push_back(std::move(op));
  return "";
}

void Extractor::applyGoal(Operation& op, const std::string& id, Attach& attach,
                          const Context& context) {
  if (op.kind == OperationKind::Move && !attach.direction.empty() && attach.objects.empty()) {
    op.direction = attach.direction;
    return;
  }
  if (attach.entry.special == "from") {
    // Where it is now: describes the target, not a goal.
    for (auto& m : attach.objects) commandObject(m, true, false);
    return;
  }
  for (auto& m : attach.objects) {
    if (!m.pronoun && !m.np.category.empty()) commandObject(m, true, false);
  }
  apply(id, attach, context, op.constraints, false, true);
}

void Extractor::replacement(Operation& op, int& p, int e) {
  auto m = mention(p, e, false, true);
  if (!m || (!m->pronoun && m->np.category.empty())) return;
  const std::string id = commandObject(*m, m->np.definite, false);
  if (id.empty()) return;
  ObjectSpec spec = *object(id);
  op.replacement = spec;
  for (auto& attach : m->attaches) apply(id, attach, Context{"", id}, op.constraints, false);
}

void Extractor::readWithCommand(const std::string& head, std::vector<Mention>& items,
                                Operation& op) {
  for (size_t k = 0; k < items.size(); ++k) {
    auto& item = items[k];
    const std::string id = commandObject(item, item.np.definite, false);
    if (id.empty()) continue;
    bool support = false;
    const bool last = k + 1 == items.size();
    for (auto& attach : item.attaches) {
      // "put a vase with flowers on the table": the last phrase places the target.
      if (last && (op.kind == OperationKind::Insert || op.kind == OperationKind::Move)) {
        applyGoal(op, head, attach, Context{"", head});
        continue;
      }
      support = apply(id, attach, Context{head, id}, op.constraints, false) || support;
    }
    if (!support) {
      if (auto r = withRelation(head, id)) addConstraint(op.constraints, *r, id, head);
    }
    pending_of_.push_back(id);
  }
}

// "by 2", "by 50 cm", "2 times", "by half". Returns false when nothing was read.
bool Extractor::readAmount(Operation& op, int& p, int e) {
  int q = p;
  if (items_[q].text == "by") ++q;
  double value = 0;
  if (q < e && items_[q].kind == ItemKind::Number) {
    value = items_[q].number;
  } else if (q < e && items_[q].kind == ItemKind::NounPhrase && items_[q].np.explicit_count &&
             !items_[q].np.category.empty()) {
    return false;
  } else {
    return false;
  }
  ++q;
  std::string unit = q < e ? items_[q].text : "";
  double metres = -1;
  if (unit == "m" || unit == "meter" || unit == "meters" || unit == "metre" || unit == "metres")
    metres = value;
  if (unit == "cm" || unit == "centimeter" || unit == "centimeters" || unit == "centimetres")
    metres = value / 100;
  if (unit == "feet" || unit == "foot" || unit == "ft") metres = value * 0.3048;
  if (unit == "inch" || unit == "inches" || unit == "in") metres = value * 0.0254;
  if (metres >= 0 && op.kind == OperationKind::Move) {
    op.distance_m = metres;
    for (int j = p; j <= q; ++j) consumed_[j] = true;
    p = q + 1;
    return true;
  }
  if (op.kind == OperationKind::Scale || (op.kind != OperationKind::Move && unit == "times")) {
    if (unit == "times" || unit == "percent") ++q;
    if (unit == "percent")
      value = op.factor < 1 || (op.factor == 1 && false) ? 1 - value / 100 : 1 + value / 100;
    op.kind = OperationKind::Scale;
    op.factor = value > 0 ? value : 1;
    for (int j = p; j < q; ++j) consumed_[j] = true;
    p = q;
    return true;
  }
  return false;
}

}  // namespace generate
