// The discourse registry of the extractor: one list of objects for the whole text, in order of
// first mention, and the order in which they were last named. Definite phrases and pronouns
// find earlier objects here (see docs/parser.md, "Discourse"); indefinite phrases add new
// ones. Only objects a description names go into the template; command objects stay out.
#include <algorithm>
#include <cstdlib>
#include <set>

#include "extractor.h"

namespace generate {

// Writes the registry's template objects into the result, in order of first mention.
void Extractor::finish() {
  for (size_t k = 0; k < objects_.size(); ++k) {
    if (in_template_[k]) out_.scene.objects.push_back(objects_[k]);
  }
  seatPeople();
  for (auto& op : out_.operations) {
    for (auto& target : op.targets) refresh(target);
    for (auto& reference : op.references) refresh(reference);
  }
}

ObjectSpec* Extractor::object(const std::string& id) {
  for (auto& o : objects_) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

void Extractor::refresh(ObjectSpec& spec) {
  if (const ObjectSpec* current = object(spec.id)) spec = *current;
}

void Extractor::touch(const std::string& id) {
  recent_.erase(std::remove(recent_.begin(), recent_.end(), id), recent_.end());
  recent_.push_back(id);
}

bool Extractor::compatible(const ObjectSpec& existing, const NounPhrase& np) const {
  if (!(existing.category == np.category || lexicon_.isA(existing.category, np.category) ||
        lexicon_.isA(np.category, existing.category)))
    return false;
  const Attributes& a = np.attributes;
  const Attributes& b = existing.attributes;
  if (!a.colour.empty() && !b.colour.empty() && a.colour != b.colour) return false;
  if (!a.material.empty() && !b.material.empty() && a.material != b.material) return false;
  if (!a.size.empty() && !b.size.empty() && a.size != b.size) return false;
  return true;
}

// The object a noun phrase denotes: an earlier one for definite phrases that match one,
// else a new one. `in_template`: a new object belongs to the description.
std::string Extractor::materialise(const NounPhrase& np, bool definite, bool in_template,
                                   const std::string& exclude) {
  if (definite) {
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
      // A relation's object is never its subject: "a crib next to the bed" is two objects.
      if (*it == exclude) continue;
      ObjectSpec* existing = object(*it);
      if (existing && compatible(*existing, np)) {
        // A more specific name refines the object ("a table ... the dining table").
        if (lexicon_.isA(np.category, existing->category) && np.category != existing->category)
          existing->category = np.category;
        Attributes& a = existing->attributes;
        if (a.colour.empty()) a.colour = np.attributes.colour;
        if (a.material.empty()) a.material = np.attributes.material;
        if (a.size.empty()) a.size = np.attributes.size, a.size_word = np.attributes.size_word;
        for (const auto& m : np.attributes.modifiers) {
          if (std::find(a.modifiers.begin(), a.modifiers.end(), m) == a.modifiers.end())
            a.modifiers.push_back(m);
        }
        if (in_template) markTemplate(existing->id);
        touch(existing->id);
        return existing->id;
      }
    }
  }
  ObjectSpec spec;
  spec.id = "o" + std::to_string(objects_.size() + 1);
  spec.category = np.category;
  spec.word = np.word;
  spec.count = np.count;
  if (!np.explicit_count && !np.plural && !np.each) spec.count = Count{1, false};
  spec.attributes = np.attributes;
  spec.definite = definite;
  spec.ordinal = std::atoi(np.ordinal.c_str());
  spec.sentence = sentence_;
  objects_.push_back(spec);
  in_template_.push_back(in_template);
  touch(spec.id);
  return spec.id;
}

void Extractor::markTemplate(const std::string& id) {
  for (size_t k = 0; k < objects_.size(); ++k) {
    if (objects_[k].id == id) in_template_[k] = true;
  }
}

std::string Extractor::lastObject(bool plural, const std::string& exclude) {
  for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
    if (*it == exclude) continue;
    const ObjectSpec* o = object(*it);
    if (o && (!plural || o->count.n > 1 || o->count.at_least)) return *it;
  }
  return recent_.empty() ? "" : recent_.back();
}

// "a cozy bedroom", "a modern kitchen": words about the room that the scene does not use.
void Extractor::reportStyleWords(const NounPhrase& np) {
  int begin = -1;
  for (int t = np.span_begin; t <= np.head_begin; ++t) {
    const bool style = t < np.head_begin &&
                       std::find(np.unknown_modifiers.begin(), np.unknown_modifiers.end(), t) ==
                           np.unknown_modifiers.end() &&
                       !isFunctionWord((*tokens_)[t].text);
    if (style && begin < 0) begin = t;
    if (!style && begin >= 0) {
      const bool reported = std::any_of(
          out_.unused.begin(), out_.unused.end(),
          [&](const UnusedWord& u) { return u.sentence == sentence_ && u.position == begin; });
      if (!reported) addUnused(begin, t, "a word about the room that the scene does not use", {});
      begin = -1;
    }
  }
}

Extractor::PronounKind Extractor::pronounKind(const std::string& word) {
  if (word == "it" || word == "itself" || word == "this" || word == "that")
    return PronounKind::Single;
  if (word == "them" || word == "they" || word == "themselves" || word == "these" ||
      word == "those" || word == "all of them")
    return PronounKind::Plural;
  return PronounKind::Member;  // both, each one, either, the other one...: a group's members
}

bool Extractor::distributive(const Mention& m) {
  return m.pronoun ? m.pronoun_word.rfind("each", 0) == 0 : m.np.each;
}

void Extractor::recordItem(const Mention& m) {
  if (m.item >= 0 && m.item < static_cast<int>(item_object_.size()) && !m.id.empty())
    item_object_[m.item] = m.id;
}

// The object of a mention, or "" when it names none (unknown head, scene, wall...).
std::string Extractor::resolve(Mention& m, const Context& context, bool in_template,
                               bool force_definite) {
  if (!m.id.empty()) return m.id;
  if (m.pronoun) {
    const PronounKind kind = pronounKind(m.pronoun_word);
    const bool plural = kind != PronounKind::Single;
    // "it" is never a group ("five chairs around the table and a lamp above it"); "both",
    // "each one", "the other one" are about one.
    const auto fits = [&](const std::string& id) {
      const ObjectSpec* o = object(id);
      if (!o || id == context.exclude) return false;
      const bool group = o->count.n > 1 || o->count.at_least;
      return kind == PronounKind::Single ? !group : kind == PronounKind::Plural || group;
    };
    if (!context.with_head.empty() && fits(context.with_head)) {
      m.id = context.with_head;
    } else if (!context.subject.empty() && fits(context.subject)) {
      m.id = context.subject;
    } else if (!previous_subject_.empty() && !plural && fits(previous_subject_)) {
      m.id = previous_subject_;
    } else {
      m.id = "";
      for (auto it = recent_.rbegin(); it != recent_.rend() && m.id.empty(); ++it) {
        if (fits(*it)) m.id = *it;
      }
      if (m.id.empty()) m.id = lastObject(plural, context.exclude);
    }
    if (!m.id.empty()) touch(m.id);
    recordItem(m);
    return m.id;
  }
  if (!m.np.scene_type.empty()) {
    if (out_.scene.scene_type.empty() || out_.scene.scene_type == "room")
      out_.scene.scene_type = m.np.scene_type;
    reportStyleWords(m.np);
    return "";
  }
  if (m.np.category.empty()) return "";
  m.id = materialise(m.np, m.np.definite || force_definite, in_template, context.exclude);
  recordItem(m);
  return m.id;
}

}  // namespace generate
