// The extractor: items of each sentence into template objects, constraints and operations
// (see text_parser.h and docs/parser.md).
//
// Per sentence: split the items into clauses (at "and"/commas that start a new "X is..." or a
// new command), then read each clause with a small recursive descent: a mention is a noun
// phrase or pronoun plus what follows it (spatial phrases, "with" lists, "of Y"). Mentions
// become objects through one discourse registry for the whole text, so "the plate" and "it"
// find the object named before. Every item the reading does not consume is reported.
#include "generate/text_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "chunker.h"
#include "generate/syntax_tagger.h"
#include "generate/tokenizer.h"

namespace generate {

namespace {

struct Mention;

// A spatial phrase after a mention and the mentions it names.
struct Attach {
  PhraseEntry entry;
  std::string words;             // the phrase as written
  std::vector<Mention> objects;  // 0 (no object), 1, or 2 ("between X and Y")
  std::string part;              // "second shelf" in "on the second shelf of the bookcase"
  std::string direction;         // the same words read as a move direction ("to the left")
  int token = 0;                 // first token of the phrase
  int token_end = 0;
};

struct Mention {
  int item = -1;
  NounPhrase np;
  bool pronoun = false;
  std::string pronoun_word;
  std::vector<Attach> attaches;
  std::vector<Mention> with_items;
  std::vector<Mention> of_items;
  std::string id;  // set when materialised
};

// Clause context for pronouns and "on top".
struct Context {
  std::string with_head;
  std::string subject;
  std::string exclude;  // the object a pronoun cannot be (the one the phrase is about)
};

bool isSupportRelation(Relation r) {
  return r == Relation::On || r == Relation::Under || r == Relation::Inside || r == Relation::Above ||
         r == Relation::OnWall || r == Relation::AgainstWall;
}

class Extractor {
 public:
  Extractor(const Lexicon& lexicon, ParsedText& out) : lexicon_(lexicon), out_(out) {}

  // Reads one sentence's items. Returns an error message for unsupported commands.
  std::string sentence(const std::vector<Token>& tokens, std::vector<Item> items, int index) {
    tokens_ = &tokens;
    items_ = std::move(items);
    sentence_ = index;
    consumed_.assign(items_.size(), false);
    std::string error;
    for (auto [b, e] : clauses()) {
      std::string message = clause(b, e);
      if (!message.empty() && error.empty()) error = message;
    }
    reportUnconsumed();
    return error;
  }

  // Writes the registry's template objects into the result, in order of first mention.
  void finish() {
    for (size_t k = 0; k < objects_.size(); ++k) {
      if (in_template_[k]) out_.scene.objects.push_back(objects_[k]);
    }
    for (auto& op : out_.operations) {
      for (auto& target : op.targets) refresh(target);
      for (auto& reference : op.references) refresh(reference);
    }
  }

 private:
  // ---- registry ----------------------------------------------------------------------
  ObjectSpec* object(const std::string& id) {
    for (auto& o : objects_) {
      if (o.id == id) return &o;
    }
    return nullptr;
  }
  void refresh(ObjectSpec& spec) {
    if (const ObjectSpec* current = object(spec.id)) spec = *current;
  }
  void touch(const std::string& id) {
    recent_.erase(std::remove(recent_.begin(), recent_.end(), id), recent_.end());
    recent_.push_back(id);
  }

  bool compatible(const ObjectSpec& existing, const NounPhrase& np) const {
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
  std::string materialise(const NounPhrase& np, bool definite, bool in_template) {
    if (definite) {
      for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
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
            if (std::find(a.modifiers.begin(), a.modifiers.end(), m) == a.modifiers.end()) a.modifiers.push_back(m);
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
    if (!np.explicit_count && !np.plural) spec.count = Count{1, false};
    spec.attributes = np.attributes;
    spec.definite = definite;
    spec.sentence = sentence_;
    objects_.push_back(spec);
    in_template_.push_back(in_template);
    touch(spec.id);
    return spec.id;
  }
  void markTemplate(const std::string& id) {
    for (size_t k = 0; k < objects_.size(); ++k) {
      if (objects_[k].id == id) in_template_[k] = true;
    }
  }

  std::string lastObject(bool plural, const std::string& exclude = "") {
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) {
      if (*it == exclude) continue;
      const ObjectSpec* o = object(*it);
      if (o && (!plural || o->count.n > 1 || o->count.at_least)) return *it;
    }
    return recent_.empty() ? "" : recent_.back();
  }

  // ---- clause splitting ------------------------------------------------------------
  std::vector<std::pair<int, int>> clauses() {
    std::vector<std::pair<int, int>> out;
    const int n = static_cast<int>(items_.size());
    int start = 0;
    for (int k = 0; k < n; ++k) {
      if (items_[k].kind != ItemKind::And && items_[k].kind != ItemKind::Comma) continue;
      int q = k + 1;
      while (q < n && (items_[q].kind == ItemKind::And || items_[q].kind == ItemKind::Comma)) ++q;
      if (q >= n) break;
      bool left_has_verb = false, left_fronted_only = true;
      for (int j = start; j < k; ++j) {
        const ItemKind kind = items_[j].kind;
        if (kind == ItemKind::Copula || kind == ItemKind::Pose || kind == ItemKind::There || kind == ItemKind::Verb)
          left_has_verb = true;
        if (kind != ItemKind::Spatial && kind != ItemKind::NounPhrase && kind != ItemKind::Pronoun &&
            kind != ItemKind::Of && kind != ItemKind::And)
          left_fronted_only = false;
      }
      if (start < k && items_[start].kind != ItemKind::Spatial) left_fronted_only = false;
      bool boundary = false;
      if (items_[q].kind == ItemKind::There) boundary = !left_fronted_only;
      if (items_[q].kind == ItemKind::Verb) boundary = true;
      // ", and on the desk there is a computer": a fronted phrase starting a new clause.
      if (items_[q].kind == ItemKind::Spatial && left_has_verb) {
        for (int r = q; r < n && items_[r].kind != ItemKind::And && items_[r].kind != ItemKind::Comma; ++r) {
          if (items_[r].kind == ItemKind::There) boundary = true;
        }
        if (!boundary) {
          int r = q;
          while (r < n && items_[r].kind != ItemKind::There) ++r;
          if (r < n && r + 1 < n) boundary = true;
        }
      }
      if ((items_[q].kind == ItemKind::NounPhrase || items_[q].kind == ItemKind::Pronoun) && left_has_verb) {
        int r = q;
        while (r < n && (items_[r].kind == ItemKind::NounPhrase || items_[r].kind == ItemKind::Pronoun ||
                         items_[r].kind == ItemKind::Comma || items_[r].kind == ItemKind::And ||
                         items_[r].kind == ItemKind::Of))
          ++r;
        if (r < n && (items_[r].kind == ItemKind::Copula || items_[r].kind == ItemKind::Pose)) boundary = true;
      }
      if (boundary) {
        out.emplace_back(start, k);
        consumed_[k] = true;
        start = q;
        for (int j = k; j < q; ++j) consumed_[j] = true;
        k = q - 1;
      }
    }
    out.emplace_back(start, n);
    return out;
  }

  // ---- mentions --------------------------------------------------------------------
  bool isMentionStart(int p, int e) const {
    return p < e && (items_[p].kind == ItemKind::NounPhrase || items_[p].kind == ItemKind::Pronoun);
  }

  std::optional<Mention> mention(int& p, int e, bool allow_with, bool allow_spatial) {
    if (!isMentionStart(p, e)) return std::nullopt;
    Mention m;
    m.item = p;
    if (items_[p].kind == ItemKind::Pronoun) {
      m.pronoun = true;
      m.pronoun_word = items_[p].text;
    } else {
      m.np = items_[p].np;
    }
    consumed_[p] = true;
    ++p;
    while (p < e) {
      const ItemKind kind = items_[p].kind;
      if (kind == ItemKind::Of && isMentionStart(p + 1, e) && !m.pronoun) {
        int q = p + 1;
        auto of = mention(q, e, false, false);
        consumed_[p] = true;
        m.of_items.push_back(std::move(*of));
        p = q;
        continue;
      }
      if (kind == ItemKind::Spatial && allow_spatial) {
        Attach attach;
        if (!spatial(p, e, attach)) break;
        m.attaches.push_back(std::move(attach));
        continue;
      }
      if (kind == ItemKind::With && allow_with && isMentionStart(p + 1, e)) {
        consumed_[p] = true;
        ++p;
        m.with_items = list(p, e, false, true);
        continue;
      }
      break;
    }
    return m;
  }

  std::vector<Mention> list(int& p, int e, bool allow_with, bool allow_spatial) {
    std::vector<Mention> out;
    auto first = mention(p, e, allow_with, allow_spatial);
    if (!first) return out;
    out.push_back(std::move(*first));
    while (p < e) {
      int q = p;
      while (q < e && (items_[q].kind == ItemKind::Comma || items_[q].kind == ItemKind::And)) ++q;
      if (q == p || !isMentionStart(q, e)) break;
      for (int j = p; j < q; ++j) consumed_[j] = true;
      p = q;
      auto next = mention(p, e, allow_with, allow_spatial);
      out.push_back(std::move(*next));
    }
    return out;
  }

  // A spatial phrase at p and its objects. False (p unchanged) when it needs an object and
  // none follows.
  bool spatial(int& p, int e, Attach& attach) {
    int q = p;
    attach.entry = items_[q].entry;
    attach.words = items_[q].text;
    attach.direction = items_[q].np.word;
    attach.token = items_[q].begin;
    attach.token_end = items_[q].end;
    ++q;
    // "to face X", "to the left of X" after "to": the second phrase is the relation.
    if (attach.entry.special == "to" && q < e && items_[q].kind == ItemKind::Spatial) {
      attach.entry = items_[q].entry;
      attach.words += " " + items_[q].text;
      consumed_[q - 1] = true;
      ++q;
    }
    if (!attach.entry.needs_object) {
      consumed_[p] = true;
      for (int j = p; j < q; ++j) consumed_[j] = true;
      p = q;
      return true;
    }
    if (!isMentionStart(q, e)) return false;
    for (int j = p; j < q; ++j) consumed_[j] = true;
    auto object = mention(q, e, false, true);
    // "the second shelf of the bookcase": the object is the bookcase, the shelf its part.
    if (object && object->np.part && !object->of_items.empty()) {
      Mention whole = std::move(object->of_items.front());
      attach.part = (object->np.ordinal.empty() ? "" : ordinalWord(object->np.ordinal) + " ") + object->np.word;
      for (auto& a : object->attaches) whole.attaches.push_back(std::move(a));
      object = std::move(whole);
    }
    attach.objects.push_back(std::move(*object));
    if (attach.entry.special == "between") {
      int r = q;
      while (r < e && (items_[r].kind == ItemKind::And || items_[r].kind == ItemKind::Comma)) ++r;
      if (r > q && isMentionStart(r, e)) {
        for (int j = q; j < r; ++j) consumed_[j] = true;
        auto second = mention(r, e, false, false);
        attach.objects.push_back(std::move(*second));
        q = r;
      }
    }
    p = q;
    return true;
  }

  static std::string ordinalWord(const std::string& ordinal) {
    static const char* kWords[] = {"", "first", "second", "third", "fourth", "fifth"};
    const int n = std::atoi(ordinal.c_str());
    if (n >= 1 && n <= 5) return kWords[n];
    return ordinal;
  }

  // ---- reading mentions into objects --------------------------------------------------
  // The object of a mention, or "" when it names none (unknown head, scene, wall...).
  std::string resolve(Mention& m, const Context& context, bool in_template, bool force_definite = false) {
    if (!m.id.empty()) return m.id;
    if (m.pronoun) {
      const bool plural = m.pronoun_word == "them" || m.pronoun_word == "they" || m.pronoun_word == "themselves";
      // "it" is never a group ("five chairs around the table and a lamp above it").
      const auto fits = [&](const std::string& id) {
        const ObjectSpec* o = object(id);
        return o && id != context.exclude && (plural || (o->count.n == 1 && !o->count.at_least));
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
      return m.id;
    }
    if (!m.np.scene_type.empty()) {
      if (out_.scene.scene_type.empty() || out_.scene.scene_type == "room") out_.scene.scene_type = m.np.scene_type;
      return "";
    }
    if (m.np.category.empty()) return "";
    m.id = materialise(m.np, m.np.definite || force_definite, in_template);
    return m.id;
  }

  void addConstraint(std::vector<Constraint>& list, Relation relation, const std::string& a, const std::string& b,
                     const std::string& part = "") {
    if (a.empty() || (!isUnary(relation) && (b.empty() || a == b))) return;
    Constraint c{relation, a, isUnary(relation) ? "" : b, part};
    if (std::find(list.begin(), list.end(), c) == list.end()) list.push_back(c);
  }

  // Is this category floor furniture, which "X with Y" does not put on X?
  bool standsOnFloor(const std::string& category) const {
    for (const char* big : {"furniture", "floor lamp", "refrigerator", "washing machine", "dishwasher", "piano",
                            "bathroom fixture", "fireplace", "radiator", "rug", "treadmill", "fitness equipment",
                            "christmas tree", "person", "animal", "vehicle", "door", "window"}) {
      if (lexicon_.isA(category, big)) return true;
    }
    return false;
  }
  bool isContainer(const std::string& category) const {
    for (const char* c : {"vase", "bowl", "basket", "box", "crate", "bucket", "jar", "cup", "mug", "glass", "pot",
                          "trash can", "bag", "aquarium", "planter", "barrel", "pan"}) {
      if (lexicon_.isA(category, c)) return true;
    }
    return false;
  }

  // The relation "head with item" states.
  std::optional<Relation> withRelation(const std::string& head, const std::string& item) {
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
  bool apply(const std::string& a, Attach& attach, const Context& context, std::vector<Constraint>& out,
             bool in_template, bool command_goal = false) {
    if (a.empty()) return false;
    const PhraseEntry& entry = attach.entry;
    const std::string& special = entry.special;
    ObjectSpec* subject = object(a);
    if (!entry.needs_object) {
      if (special == "corner" || special == "center" || special == "left" || special == "right") {
        if (subject) subject->region = special;
        if (special == "corner") addConstraint(out, Relation::AgainstWall, a, "");
        return special == "corner";
      }
      if (special == "floor") return true;
      if (special == "top" || special == "each_side" || (entry.relation && entry.relation == Relation::Near)) {
        std::string b = context.with_head.empty() ? (context.subject != a ? context.subject : previous_subject_)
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
        const Relation r = (entry.relation == Relation::On) ? Relation::OnWall : Relation::AgainstWall;
        addConstraint(out, r, a, "");
        support = true;
        continue;
      }
      if (!m.pronoun && (m.np.floor)) {
        support = true;
        continue;
      }
      Context inner = context;
      if (inner.subject.empty()) inner.subject = a;
      if (m.pronoun && context.with_head.empty() && context.subject == a) inner.subject = "";
      inner.exclude = a;
      const std::string b = resolve(m, inner, in_template);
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
      addUnused(attach.token, attach.token_end, "a spatial relation outside the relation vocabulary", {});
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
      addConstraint(out, Relation::On, a, bs.front());
      return true;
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

  void eachSide(const std::string& a, const std::string& b, std::vector<Constraint>& out) {
    if (ObjectSpec* s = object(a); s && s->count.n < 2) s->count = Count{2, false};
    addConstraint(out, Relation::LeftOf, a, b);
    addConstraint(out, Relation::RightOf, a, b);
  }

  // "a bowl of fruit": fruit (an object) inside the bowl; "a bottle of wine": contents.
  void readOf(Mention& m, std::vector<Constraint>& out, bool in_template) {
    if (m.of_items.empty() || m.id.empty()) return;
    for (auto& of : m.of_items) {
      ObjectSpec* holder = object(m.id);
      if (!holder) return;
      const bool direct = !of.pronoun && !of.np.category.empty() && !of.np.via_hypernym;
      if (direct && isContainer(holder->category)) {
        const std::string y = resolve(of, Context{m.id, ""}, in_template);
        addConstraint(out, Relation::Inside, y, m.id);
        pending_of_.push_back(y);
      } else if (direct && (lexicon_.isA(holder->category, "plate") || lexicon_.isA(holder->category, "tray"))) {
        const std::string y = resolve(of, Context{m.id, ""}, in_template);
        addConstraint(out, Relation::On, y, m.id);
        pending_of_.push_back(y);
      } else {
        holder->contents = of.pronoun ? of.pronoun_word : itemWords(of.item);
        consumeWords(of.item);
      }
    }
  }

  std::string itemWords(int item) const {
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
  void consumeWords(int item) {
    if (item >= 0) contents_items_.insert({sentence_, item});
  }

  // Reads a mention of a description: its object, its phrases, its "with" list, its "of".
  std::string readMention(Mention& m, const Context& context, std::vector<Constraint>& out) {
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
          addUnused(attach.token, attach.token_end, "a spatial relation outside the relation vocabulary", {});
        } else if (attach.entry.needs_object && !attach.objects.empty()) {
          addUnused(attach.token, attach.token_end, "a relation to an object it could not use", {});
        }
      }
      for (auto& item : m.with_items) readMention(item, Context{}, out);
      return id;
    }
    for (auto& attach : m.attaches) applyDescription(id, attach, context, out);
    readOf(m, out, true);
    if (!id.empty()) readWith(id, m.with_items, out);
    return id;
  }

  void applyDescription(const std::string& id, Attach& attach, const Context& context, std::vector<Constraint>& out) {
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

  void readWith(const std::string& head, std::vector<Mention>& items, std::vector<Constraint>& out) {
    for (auto& item : items) {
      const size_t before = objects_.size();
      const std::string id = resolve(item, Context{head, ""}, true);
      if (id.empty()) continue;
      bool support = false;
      for (auto& attach : item.attaches) {
        support = apply(id, attach, Context{head, id}, out, true) || support;
      }
      readOf(item, out, true);
      if (!support && id != head) {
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
      for (auto& nested : item.with_items) (void)nested;
    }
  }

  // ---- clauses -----------------------------------------------------------------------
  std::string clause(int b, int e) {
    int p = b;
    while (p < e && (items_[p].kind == ItemKind::And || items_[p].kind == ItemKind::Comma)) consumed_[p++] = true;
    if (p >= e) return "";
    if (items_[p].kind == ItemKind::Verb) return command(p, e);
    description(p, e);
    return "";
  }

  void description(int p, int e) {
    auto& out = out_.scene.constraints;
    std::vector<Attach> fronted;
    while (p < e && items_[p].kind == ItemKind::Spatial) {
      Attach attach;
      if (!spatial(p, e, attach)) break;
      fronted.push_back(std::move(attach));
      while (p < e && items_[p].kind == ItemKind::Comma) consumed_[p++] = true;
    }
    bool there = false;
    if (p < e && items_[p].kind == ItemKind::There) {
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
    // Fronted phrases may come after "there is" too: "There is, under the desk, a bin".
    std::vector<std::string> ids;
    Context context;
    for (auto& s : subjects) {
      const std::string id = readMention(s, context, out);
      if (!id.empty()) {
        ids.push_back(id);
        if (context.subject.empty()) context.subject = id;
      }
    }
    for (auto& attach : fronted) {
      for (const auto& id : ids) {
        Attach copy = attach;
        applyDescription(id, copy, Context{"", id}, out);
        attach.objects = copy.objects;  // keep resolved ids
      }
      if (ids.empty()) {
        // "In the kitchen, ..." with no subject still names the scene.
        for (auto& m : attach.objects) {
          if (!m.pronoun && !m.np.scene_type.empty()) resolve(m, Context{}, true);
        }
      }
    }
    // Predicate: "X is on Y next to Z", "X is red", "X stands against the wall with Y".
    if (p < e && (items_[p].kind == ItemKind::Copula || items_[p].kind == ItemKind::Pose)) {
      consumed_[p++] = true;
      while (p < e) {
        const ItemKind kind = items_[p].kind;
        if (kind == ItemKind::Spatial) {
          Attach attach;
          if (!spatial(p, e, attach)) break;
          for (const auto& id : ids) {
            Attach copy = attach;
            applyDescription(id, copy, Context{"", id}, out);
            attach.objects = copy.objects;
          }
          continue;
        }
        if (kind == ItemKind::With && !ids.empty() && isMentionStart(p + 1, e)) {
          consumed_[p++] = true;
          auto items = list(p, e, false, true);
          readWith(ids.front(), items, out);
          continue;
        }
        if (kind == ItemKind::NounPhrase && items_[p].np.attributes_only) {
          for (const auto& id : ids) {
            if (ObjectSpec* o = object(id)) mergeAttributes(o->attributes, items_[p].np.attributes);
          }
          consumed_[p++] = true;
          continue;
        }
        if (kind == ItemKind::NounPhrase && !items_[p].np.scene_type.empty()) {
          Mention m;
          m.np = items_[p].np;
          resolve(m, Context{}, true);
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
    for (int k = p; k < e; ++k) {
      if (items_[k].kind != ItemKind::NounPhrase || consumed_[k] || items_[k].np.category.empty()) continue;
      int q = k;
      auto m = mention(q, e, true, true);
      if (!m) continue;
      const std::string id = readMention(*m, Context{}, out);
      out_.notes.push_back("'" + items_[k].text + "' is in the scene, but the sentence does not say where");
      if (ids.empty() && !id.empty()) ids.push_back(id);
      k = q - 1;
    }
    if (!ids.empty()) previous_subject_ = ids.front();
  }

  static void mergeAttributes(Attributes& into, const Attributes& from) {
    if (!from.colour.empty()) into.colour = from.colour;
    if (!from.material.empty()) into.material = from.material;
    if (!from.size.empty()) into.size = from.size, into.size_word = from.size_word;
    for (const auto& m : from.modifiers) {
      if (std::find(into.modifiers.begin(), into.modifiers.end(), m) == into.modifiers.end()) into.modifiers.push_back(m);
    }
  }

  std::string clauseText(int b, int e) const {
    std::string text;
    if (b >= e) return text;
    for (int k = items_[b].begin; k < items_[e - 1].end; ++k) {
      const std::string& word = (*tokens_)[k].original;
      if (word == ",") {
        text += ",";
        continue;
      }
      text += (text.empty() ? "" : " ") + word;
    }
    return text;
  }

  // The spec of a command's object: resolved against the text's objects when definite.
  std::string commandObject(Mention& m, bool definite, bool allow_selection) {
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
      return id;
    }
    if (m.np.category.empty()) return "";
    m.id = materialise(m.np, definite, false);
    return m.id;
  }

  std::string command(int p, int e) {
    const Item& verb = items_[p];
    consumed_[p] = true;
    const int verb_item = p;
    ++p;
    Operation op;
    op.kind = *verb.entry.operation;
    op.factor = 1.0;
    const std::string special = verb.entry.special;
    op.text = clauseText(verb_item, e);
    std::vector<Mention> targets = list(p, e, op.kind == OperationKind::Insert || special == "insert_or_move", true);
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
      const std::string id = commandObject(t, inserting ? (definite && !bare ? true : false) : true, true);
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
            (attach.words == "to" || attach.words == "into" || attach.words == "by" || attach.words == "for")) {
          Mention& m = attach.objects.front();
          if (!m.pronoun && !m.np.category.empty()) {
            const std::string id = commandObject(m, m.np.definite, false);
            op.replacement = *object(id);
          }
          continue;
        }
        // "add a lamp and a vase to the table": the last target's goal is every target's.
        if (goals && k + 1 == targets.size() && targets.size() > 1) {
          for (const auto& id : target_ids) {
            Attach copy = attach;
            applyGoal(op, id, copy, context);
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
      if (item.kind == ItemKind::Spatial && item.text == "by" && p + 1 < e && items_[p + 1].kind == ItemKind::Number) {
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
      if (item.kind == ItemKind::With && op.kind == OperationKind::Replace && isMentionStart(p + 1, e)) {
        consumed_[p++] = true;
        replacement(op, p, e);
        continue;
      }
      if (item.kind == ItemKind::Word && item.text == "for" && op.kind == OperationKind::Replace && isMentionStart(p + 1, e)) {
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
        return "\"" + op.text + "\": changing an object's colour, material or other attribute is not an operation; "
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
    if (!op.direction_reference.empty() && !seen.count(op.direction_reference)) others.push_back(op.direction_reference);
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

  void applyGoal(Operation& op, const std::string& id, Attach& attach, const Context& context) {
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

  void replacement(Operation& op, int& p, int e) {
    auto m = mention(p, e, false, true);
    if (!m || (!m->pronoun && m->np.category.empty())) return;
    const std::string id = commandObject(*m, m->np.definite, false);
    if (id.empty()) return;
    ObjectSpec spec = *object(id);
    op.replacement = spec;
    for (auto& attach : m->attaches) apply(id, attach, Context{"", id}, op.constraints, false);
  }

  void readWithCommand(const std::string& head, std::vector<Mention>& items, Operation& op) {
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
  bool readAmount(Operation& op, int& p, int e) {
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
    if (unit == "m" || unit == "meter" || unit == "meters" || unit == "metre" || unit == "metres") metres = value;
    if (unit == "cm" || unit == "centimeter" || unit == "centimeters" || unit == "centimetres") metres = value / 100;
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
      if (unit == "percent") value = op.factor < 1 || (op.factor == 1 && false) ? 1 - value / 100 : 1 + value / 100;
      op.kind = OperationKind::Scale;
      op.factor = value > 0 ? value : 1;
      for (int j = p; j < q; ++j) consumed_[j] = true;
      p = q;
      return true;
    }
    return false;
  }

  // ---- reporting -----------------------------------------------------------------------
  void addUnused(int begin, int end, const std::string& reason, std::vector<std::string> suggestions) {
    std::string word;
    for (int k = begin; k < end; ++k) word += (k > begin ? " " : "") + (*tokens_)[k].original;
    UnusedWord u{word, sentence_, begin, reason, std::move(suggestions)};
    out_.unused.push_back(std::move(u));
  }

  void reportUnconsumed() {
    for (size_t k = 0; k < items_.size(); ++k) {
      const Item& item = items_[k];
      if (item.kind == ItemKind::NounPhrase) {
        for (int t : item.np.unknown_modifiers) addUnused(t, t + 1, "not understood", lexicon_.suggestions((*tokens_)[t].text));
        if (!item.np.unknown_head.empty() && !contents_items_.count({sentence_, static_cast<int>(k)})) {
          // Name the whole phrase after its determiners ("flower garden"), suggest for the head.
          int first = item.begin;
          while (first < item.end - 1 && isFunctionWord((*tokens_)[first].text)) ++first;
          addUnused(first, item.end, "not a known object", lexicon_.suggestions(item.np.unknown_head));
          continue;
        }
        if (!consumed_[k] && !item.np.category.empty()) {
          addUnused(item.begin, item.end, "an object the parser could not place in the sentence", {});
        } else if (!consumed_[k] && item.np.attributes_only) {
          addUnused(item.begin, item.end, "a description with no object", {});
        } else if (consumed_[k] && item.np.part && item.np.category.empty()) {
          // a part noun used in "the X of the Y"
        }
        continue;
      }
      if (consumed_[k]) continue;
      switch (item.kind) {
        case ItemKind::Unknown:
          addUnused(item.begin, item.end, "not understood", lexicon_.suggestions(item.text));
          break;
        case ItemKind::Spatial:
        case ItemKind::Direction:
        case ItemKind::Comparative:
        case ItemKind::Verb:
        case ItemKind::With:
          addUnused(item.begin, item.end, "not understood here", {});
          break;
        default:
          break;  // grammar words
      }
    }
  }

  const Lexicon& lexicon_;
  ParsedText& out_;
  const std::vector<Token>* tokens_ = nullptr;
  std::vector<Item> items_;
  std::vector<bool> consumed_;
  int sentence_ = 0;
  std::vector<ObjectSpec> objects_;
  std::vector<bool> in_template_;
  std::vector<std::string> recent_;
  std::vector<std::string> pending_of_;
  std::set<std::pair<int, int>> contents_items_;
  std::string previous_subject_;
};

}  // namespace

TextParser::TextParser(const Lexicon& lexicon, ParserOptions options) : lexicon_(lexicon), options_(options) {
  if (options_.use_syntax) {
    auto tagger = SyntaxTagger::instance();
    if (tagger) tagger_ = *tagger;
  }
}

kb::Result<ParsedText> TextParser::parse(const std::string& text) const {
  const TokenizedText tokenized = tokenize(text);
  if (tokenized.sentences.empty()) return kb::fail("empty text: there is nothing to parse");
  ParsedText out;
  if (options_.use_syntax && !tagger_) out.notes.push_back("Link Grammar is not available; parsed with the lexicon only");
  if (tokenized.dropped_words > 0) {
    out.notes.push_back("input too long: " + std::to_string(tokenized.dropped_words) + " words past the limits (" +
                        std::to_string(kMaxWordsPerSentence) + " a sentence, " + std::to_string(kMaxWords) +
                        " in all, " + std::to_string(kMaxSentences) + " sentences) were not read");
  }
  Extractor extractor(lexicon_, out);
  std::string error;
  int index = 0;
  for (const auto& sentence : tokenized.sentences) {
    std::vector<std::string> words;
    for (const auto& t : sentence.tokens) words.push_back(t.text);
    std::vector<WordInfo> tags(words.size());
    if (tagger_) {
      // Link Grammar does not need the commas; align without them.
      std::vector<std::string> plain;
      std::vector<int> index_of;
      for (size_t k = 0; k < words.size(); ++k) {
        if (words[k] == ",") continue;
        plain.push_back(words[k]);
        index_of.push_back(static_cast<int>(k));
      }
      const auto plain_tags = static_cast<const SyntaxTagger*>(tagger_)->tag(plain);
      for (size_t k = 0; k < plain_tags.size(); ++k) tags[index_of[k]] = plain_tags[k];
    }
    auto items = chunkSentence(sentence.tokens, tags, lexicon_);
    std::string message = extractor.sentence(sentence.tokens, std::move(items), index);
    if (!message.empty() && error.empty()) error = message;
    out.words += static_cast<int>(sentence.tokens.size());
    ++index;
  }
  out.sentences = index;
  extractor.finish();
  if (!error.empty()) return kb::fail(error);
  if (out.scene.objects.empty() && out.scene.scene_type.empty() && out.operations.empty()) {
    std::string message = "no object found in the text";
    if (!out.unused.empty()) {
      message += "; words it could not use:";
      for (size_t k = 0; k < out.unused.size(); ++k) {
        const auto& u = out.unused[k];
        message += (k ? ", '" : " '") + u.word + "'";
        if (!u.suggestions.empty()) {
          message += " (did you mean ";
          for (size_t s = 0; s < u.suggestions.size(); ++s) message += (s ? " or " : "") + u.suggestions[s];
          message += "?)";
        }
      }
    }
    return kb::fail(message);
  }
  return out;
}

std::string describeObject(const ObjectSpec& object) {
  std::string out = (object.count.at_least ? ">=" : "") + std::to_string(object.count.n);
  for (const std::string* part : {&object.attributes.size, &object.attributes.colour, &object.attributes.material}) {
    if (!part->empty()) out += " " + *part;
  }
  out += " " + (object.category.empty() ? "(selection)" : object.category);
  if (!object.attributes.modifiers.empty()) {
    out += " (";
    for (size_t k = 0; k < object.attributes.modifiers.size(); ++k) out += (k ? ", " : "") + object.attributes.modifiers[k];
    out += ")";
  }
  if (!object.contents.empty()) out += " of " + object.contents;
  if (!object.region.empty()) out += " @" + object.region;
  return out;
}

}  // namespace generate
