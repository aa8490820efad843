// Reading a description clause: [fronted phrases ,] [there is] LIST [copula PREDICATE], each
// mention with its phrases and its "with" list, into template objects and constraints.
#include <algorithm>
#include <set>

#include "extractor.h"

namespace generate {

// Reads a mention of a description: its object, its phrases, its "with" list, its "of".
std::string Extractor::readMention(Mention& m, const Context& context,
                                   std::vector<Constraint>& out) {
  const std::string id = resolve(m, context, true);
  if (!m.np.scene_type.empty() && !m.pronoun) {
    // "a kitchen with a fridge": the list is the room's content.
    for (auto& item : m.with_items) readMention(item, Context{}, out);
    return "";
  }
  if (id.empty()) {
    // Its head is no known object (reported): the objects its phrases name still count.
    for (auto& attach : m.attaches) {
      for (auto& object : attach.objects) readMention(object, Context{}, out);
      if (attach.entry.special == "unsupported") {
        addUnused(attach.token, attach.token_end,
                  "a spatial relation outside the relation vocabulary", {});
      } else if (attach.entry.needs_object && !attach.objects.empty()) {
        addUnused(attach.token, attach.token_end, "a relation to an object it could not use", {});
      }
    }
    for (auto& item : m.with_items) readMention(item, Context{}, out);
    return id;
  }
  for (auto& attach : m.attaches) applyDescription(id, attach, context, out);
  readOf(m, out, true);
  if (!id.empty()) readWith(id, m.with_items, out, m.with_each || distributive(m));
  return id;
}

void Extractor::applyDescription(const std::string& id, Attach& attach, const Context& context,
                                 std::vector<Constraint>& out) {
  // "in the kitchen", "in the living room": the scene type.
  if (attach.entry.needs_object && attach.objects.size() == 1 && !attach.objects[0].pronoun &&
      !attach.objects[0].np.scene_type.empty()) {
    resolve(attach.objects[0], context, true);
    return;
  }
  Context c = context;
  if (c.subject.empty()) c.subject = id;
  apply(id, attach, c, out, true);
}

void Extractor::readWith(const std::string& head, std::vector<Mention>& items,
                         std::vector<Constraint>& out, bool each) {
  for (auto& item : items) {
    const size_t before = objects_.size();
    const std::string id = resolve(item, Context{head, ""}, true);
    if (id.empty()) {
      // An unknown head (reported): what its own "with" list names still counts.
      for (auto& nested : item.with_items) readMention(nested, Context{}, out);
      continue;
    }
    if (each && objects_.size() > before) distribute(id, head);
    bool support = false;
    const size_t stated = out.size();
    for (auto& attach : item.attaches) {
      support = apply(id, attach, Context{head, id}, out, true) || support;
    }
    readOf(item, out, true);
    // "a desk with a chair in front of it": furniture placed by its own phrase is not also
    // next to the head.
    const ObjectSpec* o = object(id);
    const bool placed = o && standsOnFloor(o->category) &&
                        std::any_of(out.begin() + stated, out.end(),
                                    [&](const Constraint& c) { return c.a == id; });
    if (!support && !placed && id != head) {
      if (auto r = withRelation(head, id)) addConstraint(out, *r, id, head);
    }
    // Objects first named inside this item ("a lamp to the left of a vase") share its support.
    for (size_t k = before; k < objects_.size(); ++k) {
      const std::string& other = objects_[k].id;
      if (other == id) continue;
      if (std::find(pending_of_.begin(), pending_of_.end(), other) != pending_of_.end()) continue;
      const bool has_support = std::any_of(out.begin(), out.end(), [&](const Constraint& c) {
        return c.a == other && isSupportRelation(c.relation);
      });
      if (!has_support) {
        if (auto r = withRelation(head, other)) addConstraint(out, *r, other, head);
      }
    }
    if (id != head) readWith(id, item.with_items, out, item.with_each);
  }
}

// "two desks, each with a monitor": as many monitors as desks (times the count given).
void Extractor::distribute(const std::string& id, const std::string& over) {
  ObjectSpec* o = object(id);
  const ObjectSpec* group = object(over);
  if (!o || !group || o->id == group->id || !o->each_of.empty() || o->sentence != sentence_) return;
  o->count.n *= std::max(1, group->count.n);
  o->count.at_least = o->count.at_least || group->count.at_least;
  o->each_of = group->id;
}

void Extractor::description(int p, int e) {
  auto& out = out_.scene.constraints;
  std::vector<Attach> fronted = readFronted(p, e);
  bool there = false;
  if (p < e &&
      (items_[p].kind == ItemKind::There ||
       // Inverted: "In front of the couch is a coffee table", "In the corner stands a plant".
       (!fronted.empty() &&
        (items_[p].kind == ItemKind::Copula || items_[p].kind == ItemKind::Pose)))) {
    consumed_[p++] = true;
    there = true;
  }
  std::vector<Mention> subjects = list(p, e, true, true);
  // "This is a bedroom with...": a pronoun with nothing before it introduces the scene.
  if (!there && subjects.size() == 1 && subjects[0].pronoun && recent_.empty() && p < e &&
      items_[p].kind == ItemKind::Copula) {
    consumed_[p++] = true;
    subjects = list(p, e, true, true);
  }
  std::vector<std::string> ids;
  Context context;
  for (auto& s : subjects) {
    context.group = ids;
    const std::string id = readMention(s, context, out);
    if (!id.empty()) {
      ids.push_back(id);
      if (context.subject.empty()) context.subject = id;
    }
  }
  applyFronted(fronted, ids);
  if (p < e && (items_[p].kind == ItemKind::Copula || items_[p].kind == ItemKind::Pose)) {
    consumed_[p++] = true;
    readPredicate(p, e, ids);
  }
  readLeftovers(p, e, ids);
  if (!ids.empty()) previous_subject_ = ids.front();
}

// "To the left of the bed, ...", "Under the desk there is ...": phrases before the subject.
std::vector<Attach> Extractor::readFronted(int& p, int e) {
  std::vector<Attach> fronted;
  while (p < e && items_[p].kind == ItemKind::Spatial) {
    Attach attach;
    if (!spatial(p, e, attach)) break;
    fronted.push_back(std::move(attach));
    while (p < e && items_[p].kind == ItemKind::Comma) consumed_[p++] = true;
  }
  return fronted;
}

// Fronted phrases apply to every subject.
void Extractor::applyFronted(std::vector<Attach>& fronted, const std::vector<std::string>& ids) {
  auto& out = out_.scene.constraints;
  for (auto& attach : fronted) {
    for (const auto& id : ids) {
      Attach copy = attach;
      applyDescription(id, copy, Context{"", id, "", ids}, out);
      attach.objects = copy.objects;  // keep resolved ids
    }
    if (ids.empty()) {
      // "In the kitchen, ..." with no subject still names the scene.
      for (auto& m : attach.objects) {
        if (!m.pronoun && !m.np.scene_type.empty()) resolve(m, Context{}, true);
      }
    }
  }
}

// After the copula: "X is on Y next to Z", "X is red", "X is a round table", "X stands against
// the wall with Y".
void Extractor::readPredicate(int& p, int e, std::vector<std::string>& ids) {
  auto& out = out_.scene.constraints;
  while (p < e) {
    const ItemKind kind = items_[p].kind;
    const NounPhrase& np = items_[p].np;
    if (kind == ItemKind::Spatial) {
      Attach attach;
      if (!spatial(p, e, attach)) break;
      for (const auto& id : ids) {
        Attach copy = attach;
        applyDescription(id, copy, Context{"", id, "", ids}, out);
        attach.objects = copy.objects;
      }
      continue;
    }
    if (kind == ItemKind::Pose) {  // "are casually placed on", "is set against"
      consumed_[p++] = true;
      continue;
    }
    if (kind == ItemKind::With && isMentionStart(p + 1, e)) {
      consumed_[p++] = true;
      auto items = list(p, e, true, true);
      if (!ids.empty()) {
        readWith(ids.front(), items, out);
      } else {
        // "The meeting room is crowded with chairs": the room's contents.
        for (auto& item : items) readMention(item, Context{}, out);
      }
      continue;
    }
    if (kind == ItemKind::NounPhrase && np.attributes_only) {
      for (const auto& id : ids) {
        if (ObjectSpec* o = object(id)) mergeAttributes(o->attributes, np.attributes);
      }
      consumed_[p++] = true;
      continue;
    }
    if (kind == ItemKind::NounPhrase && !np.scene_type.empty()) {
      Mention m;
      m.item = p;
      m.np = np;
      resolve(m, Context{}, true);
      consumed_[p++] = true;
      continue;
    }
    // "The table is a round wooden table": the same object, described.
    if (kind == ItemKind::NounPhrase && !np.category.empty() && !np.definite && ids.size() == 1 &&
        object(ids.front()) && compatible(*object(ids.front()), np)) {
      ObjectSpec* o = object(ids.front());
      mergeAttributes(o->attributes, np.attributes);
      if (lexicon_.isA(np.category, o->category)) o->category = np.category;
      item_object_[p] = o->id;
      consumed_[p++] = true;
      continue;
    }
    if ((kind == ItemKind::And || kind == ItemKind::Comma) && p + 1 < e &&
        (items_[p + 1].kind == ItemKind::Spatial || items_[p + 1].kind == ItemKind::With)) {
      consumed_[p++] = true;
      continue;
    }
    break;
  }
}

// Objects left over (after words it could not read) still belong to the scene.
void Extractor::readLeftovers(int p, int e, std::vector<std::string>& ids) {
  auto& out = out_.scene.constraints;
  for (int k = p; k < e; ++k) {
    if (items_[k].kind != ItemKind::NounPhrase || consumed_[k] || items_[k].np.category.empty())
      continue;
    int q = k;
    auto m = mention(q, e, true, true);
    if (!m) continue;
    const std::string id = readMention(*m, Context{}, out);
    out_.notes.push_back(
        "'" + items_[k].text +
        "' is in the scene, but the parser could not tell where the sentence puts it");
    if (ids.empty() && !id.empty()) ids.push_back(id);
    k = q - 1;
  }
}

void Extractor::mergeAttributes(Attributes& into, const Attributes& from) {
  if (!from.colour.empty()) into.colour = from.colour;
  if (!from.material.empty()) into.material = from.material;
  if (!from.size.empty()) into.size = from.size, into.size_word = from.size_word;
  for (const auto& m : from.modifiers) {
    if (std::find(into.modifiers.begin(), into.modifiers.end(), m) == into.modifiers.end())
      into.modifiers.push_back(m);
  }
}

}  // namespace generate
