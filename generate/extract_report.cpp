// Reporting what a sentence's reading did not use: unknown words with near-miss suggestions,
// unknown heads, phrases with no usable object. Every item not consumed is either grammar or
// reported here.
#include <algorithm>
#include <set>

#include "extractor.h"

namespace generate {

void Extractor::addUnused(int begin, int end, const std::string& reason,
                          std::vector<std::string> suggestions) {
  std::string word;
  for (int k = begin; k < end; ++k) word += (k > begin ? " " : "") + (*tokens_)[k].original;
  UnusedWord u{word, sentence_, begin, reason, std::move(suggestions)};
  out_.unused.push_back(std::move(u));
}

// Near misses for a word the parser could not use; none for an English noun it simply does
// not place ("sides", "level"): those are not misspellings.
std::vector<std::string> Extractor::suggest(const std::string& word) const {
  if (lexicon_.isNoun(word)) return {};
  return lexicon_.suggestions(word);
}

void Extractor::accountForMentions() {
  for (size_t k = 0; k < items_.size(); ++k) {
    const Item& item = items_[k];
    if (item.kind != ItemKind::NounPhrase) continue;
    const NounPhrase& np = item.np;
    const bool thing = !np.category.empty() || !np.unknown_head.empty();
    if (!thing || (np.part && consumed_[k] && item_object_[k].empty())) continue;
    const bool contents = contents_items_.count({sentence_, static_cast<int>(k)}) > 0;
    if (item_object_[k].empty() && !np.category.empty() && !contents) {
      if (description_clause_) {
        // Named but read by no rule: it is in the scene all the same.
        Mention m;
        m.item = static_cast<int>(k);
        m.np = np;
        resolve(m, Context{}, true);
        out_.notes.push_back("'" + item.text + "' is in the scene, but the parser could not tell " +
                             "where the sentence puts it");
      } else {
        addUnused(item.begin, item.end, "an object the command does not use", {});
      }
      consumed_[k] = true;
    }
    std::string words;
    for (int t = item.begin; t < item.end; ++t)
      words += (t > item.begin ? " " : "") + (*tokens_)[t].original;
    out_.mentions.push_back(MentionRecord{words, sentence_, item.begin, item.end, item_object_[k]});
  }
}

void Extractor::reportUnconsumed() {
  for (size_t k = 0; k < items_.size(); ++k) {
    const Item& item = items_[k];
    if (item.kind == ItemKind::NounPhrase) {
      for (int t : item.np.unknown_modifiers)
        addUnused(t, t + 1, "not understood", suggest((*tokens_)[t].text));
      if (!item.np.unknown_head.empty() &&
          !contents_items_.count({sentence_, static_cast<int>(k)})) {
        // Name the whole phrase after its determiners ("flower garden"), suggest for the head.
        int first = item.begin;
        while (first < item.end - 1 && isFunctionWord((*tokens_)[first].text)) ++first;
        addUnused(first, item.end, "not a known object",
                  suggest(item.np.unknown_head));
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
        addUnused(item.begin, item.end, "not understood", suggest(item.text));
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

}  // namespace generate
