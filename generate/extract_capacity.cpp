// How many people a room or a table is for: "a home office for two people", "a dining table
// for six", "a dining room for 8 guests". The people are not objects of the scene; each gets a
// seat, and in a study or classroom a desk too, unless the text already names enough of them.
#include <algorithm>
#include <cctype>
#include <cstdlib>

#include "extractor.h"

namespace generate {

namespace {

// The number a word stands for ("six", "8"), or 0.
int numberOf(const Item& item, const Lexicon& lexicon) {
  if (!item.text.empty() && std::all_of(item.text.begin(), item.text.end(), ::isdigit))
    return std::atoi(item.text.c_str());
  auto phrase = lexicon.phraseAt({item.text}, 0);
  if (!phrase) return 0;
  for (const PhraseEntry& e : phrase->entries) {
    if (e.kind == PhraseKind::Quantity && !e.count.at_least) return e.count.n;
  }
  return 0;
}

}  // namespace

// Before the clauses: "for" + people (or + a bare number after a table) is taken out of the
// sentence and remembered with the item of the table it follows, if any.
void Extractor::readCapacity() {
  for (size_t k = 0; k + 1 < items_.size(); ++k) {
    if (consumed_[k] || items_[k].text != "for") continue;
    const Item& next = items_[k + 1];
    const bool people = next.kind == ItemKind::NounPhrase && !next.np.category.empty() &&
                        lexicon_.isA(next.np.category, "person");
    int n = 0;
    if (people) n = next.np.explicit_count ? next.np.count.n : (next.np.plural ? 2 : 1);
    const bool after_table = k > 0 && items_[k - 1].kind == ItemKind::NounPhrase &&
                             !items_[k - 1].np.category.empty() && lexicon_.isA(items_[k - 1].np.category, "table");
    if (!people && after_table && next.kind != ItemKind::NounPhrase) n = numberOf(next, lexicon_);
    if (n <= 0) continue;
    capacity_.push_back(Capacity{n, after_table ? static_cast<int>(k - 1) : -1, "", items_[k].text + " " + next.text});
    // Out of the sentence, so that what follows reads as if they were not there.
    items_.erase(items_.begin() + static_cast<long>(k), items_.begin() + static_cast<long>(k) + 2);
    consumed_.resize(items_.size());
    item_object_.resize(items_.size());
    --k;
  }
}

// After the clauses: the table item became an object.
void Extractor::resolveCapacity() {
  for (Capacity& c : capacity_) {
    if (c.item >= 0 && c.table_id.empty() && c.item < static_cast<int>(item_object_.size()))
      c.table_id = item_object_[c.item];
    c.item = -1;
  }
}

// At the end of the text: a seat for each person (and a desk in a study) around the table; in
// a bedroom a bed (one each for children or guests, one shared otherwise).
void Extractor::seatPeople() {
  for (const Capacity& c : capacity_) {
    const std::string& type = out_.scene.scene_type;
    const std::string n = std::to_string(c.people);
    if (type == "bedroom" && c.table_id.empty()) {
      const bool each = c.words.find("kid") != std::string::npos || c.words.find("child") != std::string::npos ||
                        c.words.find("guest") != std::string::npos;
      ensure("bed", each ? c.people : 1);
      out_.notes.push_back("'" + c.words + "': " + (each ? n + " beds" : "a bed for " + n));
      continue;
    }
    const bool desks = c.table_id.empty() && (type == "office" || type == "classroom" || type == "study");
    std::string table = c.table_id;
    if (table.empty() && !desks && (type == "dining room" || type == "kitchen")) table = ensure("dining table", 1);
    if (desks) ensure("desk", c.people);
    const std::string chairs = ensure("chair", c.people);
    if (!table.empty()) out_.scene.constraints.push_back(Constraint{Relation::Around, chairs, table, ""});
    out_.notes.push_back("'" + c.words + "': " + n + (c.people == 1 ? " seat" : " seats") +
                         (desks ? " at " + n + (c.people == 1 ? " desk" : " desks") : "") +
                         (table.empty() ? "" : " around the table"));
  }
}

// The template's object of this category (or below it), raised to at least n; a new one if none.
std::string Extractor::ensure(const std::string& category, int n) {
  for (ObjectSpec& o : out_.scene.objects) {
    if (o.category != category && !lexicon_.isA(o.category, category)) continue;
    if (o.count.n < n) o.count = Count{n, false};
    return o.id;
  }
  ObjectSpec spec;
  spec.id = "o" + std::to_string(objects_.size() + 1);
  spec.category = category;
  spec.word = category;
  spec.count = Count{n, false};
  spec.sentence = sentence_;
  objects_.push_back(spec);
  in_template_.push_back(true);
  out_.scene.objects.push_back(spec);
  return spec.id;
}

}  // namespace generate
