// Spatial phrases into constraints: the relation a phrase states between a subject and its
// objects (with the special phrases: between, on each side, in the corner, in the middle
// of), what "X with Y" and "X of Y" mean by the categories involved.
#include <algorithm>
#include <set>

#include "extractor.h"

namespace generate {

void Extractor::addConstraint(std::vector<Constraint>& list, Relation relation,
                              const std::string& a, const std::string& b, const std::string& part) {
  if (a.empty() || (!isUnary(relation) && (b.empty() || a == b))) return;
  Constraint c{relation, a, isUnary(relation) ? "" : b, part};
  if (std::find(list.begin(), list.end(), c) == list.end()) list.push_back(c);
}

// Is this category floor furniture, which "X with Y" does not put on X?
bool Extractor::standsOnFloor(const std::string& category) const {
  for (const char* big :
       {"furniture", "floor lamp", "refrigerator", "washing machine", "dishwasher", "piano",
        "bathroom fixture", "fireplace", "radiator", "rug", "treadmill", "fitness equipment",
        "christmas tree", "person", "animal", "vehicle", "door", "window"}) {
    if (lexicon_.isA(category, big)) return true;
  }
  return false;
}

bool Extractor::isContainer(const std::string& category) const {
  for (const char* c :
       {"vase", "bowl", "basket", "box", "crate", "bucket", "jar", "cup", "mug", "glass", "pot",
        "trash can", "bag", "aquarium", "planter", "barrel", "pan"}) {
    if (lexicon_.isA(category, c)) return true;
  }
  return false;
}

// The relation "head with item" states.
std::optional<Relation> Extractor::withRelation(const std::string& head, const std::string& item) {
  const ObjectSpec* h = object(head);
  const ObjectSpec* o = object(item);
  if (!h || !o) return std::nullopt;
  if (lexicon_.isA(o->category, "rug")) return Relation::Under;
  if (standsOnFloor(o->category)) {
    if (lexicon_.isA(o->category, "seating") && lexicon_.isA(h->category, "table"))
      return (o->count.n > 1 || o->count.at_least) ? Relation::Around : Relation::NextTo;
    return Relation::NextTo;
  }
  if (isContainer(h->category)) return Relation::Inside;
  return Relation::On;
}

// Applies a spatial phrase to the object `a`. Returns true when it stated a support.
bool Extractor::apply(const std::string& a, Attach& attach, const Context& context,
                      std::vector<Constraint>& out, bool in_template, bool command_goal) {
  if (a.empty()) return false;
  const PhraseEntry& entry = attach.entry;
  const std::string& special = entry.special;
  ObjectSpec* subject = object(a);
  if (!entry.needs_object) {
    if (special == "corner" || special == "center" || special == "left" || special == "right" ||
        special == "back" || special == "front") {
      if (subject) subject->region = special;
      if (special == "corner") addConstraint(out, Relation::AgainstWall, a, "");
      return special == "corner";
    }
    if (special == "floor") return true;
    if (special == "top" || special == "each_side" ||
        (entry.relation && entry.relation == Relation::Near)) {
      std::string b = context.with_head.empty()
                          ? (context.subject != a ? context.subject : previous_subject_)
                          : context.with_head;
      if (b.empty() || b == a) return false;
      if (special == "each_side") {
        eachSide(a, b, out);
        return true;
      }
      addConstraint(out, special == "top" ? Relation::On : *entry.relation, a, b);
      return special == "top";
    }
    if (entry.relation) addConstraint(out, *entry.relation, a, "");
    return entry.relation && isSupportRelation(*entry.relation);
  }
  // With objects.
  bool support = false;
  std::vector<std::string> bs;
  for (auto& m : attach.objects) {
    if (!m.pronoun && m.np.wall) {
      const Relation r =
          (entry.relation == Relation::On) ? Relation::OnWall : Relation::AgainstWall;
      addConstraint(out, r, a, "");
      support = true;
      continue;
    }
    if (!m.pronoun && (m.np.floor)) {
      support = true;
      continue;
    }
    if (m.pronoun && (m.pronoun_word == "each other" || m.pronoun_word == "one another")) {
      reciprocal(a, attach, context, out);
      continue;
    }
    Context inner = context;
    if (inner.subject.empty()) inner.subject = a;
    if (m.pronoun && context.with_head.empty() && context.subject == a) inner.subject = "";
    inner.exclude = a;
    const std::string b = resolve(m, inner, in_template);
    // "a lamp on each nightstand", "put a lamp on both nightstands": one lamp per nightstand
    // (in a command only for a new object: "move the lamp to each nightstand" is not two).
    const ObjectSpec* subject = object(a);
    if (distributive(m) && !b.empty() && (in_template || (subject && !subject->definite))) distribute(a, b);
    // The object's own phrases ("the table next to the bed"); after "on B", a phrase about
    // something that could stand on B too is about the subject ("a toaster on the counter
    // next to the microwave").
    for (auto& nested : m.attaches) {
      bool about_subject = false;
      if (entry.relation == Relation::On && nested.entry.needs_object && !nested.objects.empty() &&
          !nested.objects.front().pronoun && !nested.objects.front().np.category.empty() &&
          !standsOnFloor(nested.objects.front().np.category))
        about_subject = true;
      if (about_subject) {
        apply(a, nested, Context{"", a}, out, in_template, command_goal);
      } else {
        apply(b, nested, Context{"", b}, out, in_template);
      }
    }
    readOf(m, out, in_template);
    if (!b.empty()) bs.push_back(b);
  }
  if (bs.empty()) return support;
  if (special == "unsupported") {
    addUnused(attach.token, attach.token_end, "a spatial relation outside the relation vocabulary",
              {});
    return false;
  }
  if (special == "between") {
    // "between them": the two objects named last.
    if (bs.size() == 1 && attach.objects.size() == 1 && attach.objects[0].pronoun) {
      bs.clear();
      for (auto it = recent_.rbegin(); it != recent_.rend() && bs.size() < 2; ++it) {
        if (*it != a) bs.push_back(*it);
      }
    }
    for (const auto& b : bs) addConstraint(out, Relation::NextTo, a, b);
    return true;
  }
  if (special == "each_side") {
    eachSide(a, bs.front(), out);
    return true;
  }
  if (special == "center") {
    // "in the middle of two sofas", "in the centre of the chairs": between them; "in the
    // middle of the table": on it.
    const ObjectSpec* b = object(bs.front());
    if (bs.size() > 1 || (b && (b->count.n > 1 || b->count.at_least))) {
      for (const auto& id : bs) addConstraint(out, Relation::NextTo, a, id);
      return false;
    }
    addConstraint(out, Relation::On, a, bs.front());
    return true;
  }
  if (special == "surrounded") {
    // "a rug surrounded by a sofa and two chairs": they are around it.
    for (const auto& id : bs) {
      const ObjectSpec* b = object(id);
      addConstraint(
          out, b && (b->count.n > 1 || b->count.at_least) ? Relation::Around : Relation::NextTo, id,
          a);
    }
    return false;
  }
  if (special == "flanked") {
    eachSide(bs.front(), a, out);  // "a sofa flanked by two lamps"
    return false;
  }
  if (special == "from") {
    if (!command_goal) addConstraint(out, Relation::On, a, bs.front());
    return false;
  }
  if (special == "to") {
    const ObjectSpec* s = object(a);
    const bool big = s && standsOnFloor(s->category);
    addConstraint(out, big ? Relation::NextTo : Relation::On, a, bs.front());
    return !big;
  }
  if (!entry.relation) return false;
  for (const auto& b : bs) addConstraint(out, *entry.relation, a, b, attach.part);
  return isSupportRelation(*entry.relation);
}

// "a sofa and an armchair facing each other": the relation both ways between the subjects.
void Extractor::reciprocal(const std::string& a, const Attach& attach, const Context& context,
                           std::vector<Constraint>& out) {
  if (!attach.entry.relation) return;
  bool any = false;
  for (const auto& other : context.group) {
    if (other == a) continue;
    addConstraint(out, *attach.entry.relation, a, other);
    addConstraint(out, *attach.entry.relation, other, a);
    any = true;
  }
  if (!any) {
    out_.notes.push_back(
        "'" + attach.words +
        " each other' among the instances of one object is not stated as a relation");
  }
}

void Extractor::eachSide(const std::string& a, const std::string& b, std::vector<Constraint>& out) {
  if (ObjectSpec* s = object(a); s && s->count.n < 2) s->count = Count{2, false};
  addConstraint(out, Relation::LeftOf, a, b);
  addConstraint(out, Relation::RightOf, a, b);
}

// "a bowl of fruit": fruit (an object) inside the bowl; "a bottle of wine": contents.
void Extractor::readOf(Mention& m, std::vector<Constraint>& out, bool in_template) {
  if (m.of_items.empty() || m.id.empty()) return;
  for (auto& of : m.of_items) {
    ObjectSpec* holder = object(m.id);
    if (!holder) return;
    const bool direct = !of.pronoun && !of.np.category.empty() && !of.np.via_hypernym;
    if (direct && isContainer(holder->category)) {
      const std::string y = resolve(of, Context{m.id, ""}, in_template);
      addConstraint(out, Relation::Inside, y, m.id);
      pending_of_.push_back(y);
    } else if (direct && (lexicon_.isA(holder->category, "plate") ||
                          lexicon_.isA(holder->category, "tray"))) {
      const std::string y = resolve(of, Context{m.id, ""}, in_template);
      addConstraint(out, Relation::On, y, m.id);
      pending_of_.push_back(y);
    } else {
      holder->contents = of.pronoun ? of.pronoun_word : itemWords(of.item);
      consumeWords(of.item);
      if (of.item >= 0 && of.item < static_cast<int>(item_object_.size()))
        item_object_[of.item] = m.id;
    }
  }
}

std::string Extractor::itemWords(int item) const {
  if (item < 0) return "";
  const Item& it = items_[item];
  std::string out;
  for (int k = it.begin; k < it.end; ++k) {
    const std::string& word = (*tokens_)[k].text;
    if (word == "a" || word == "an" || word == "the" || word == "some") continue;
    out += (out.empty() ? "" : " ") + word;
  }
  return out;
}

void Extractor::consumeWords(int item) {
  if (item >= 0) contents_items_.insert({sentence_, item});
}

}  // namespace generate
