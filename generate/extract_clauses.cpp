// Splitting a sentence's items into clauses and dispatching each: at "and" or a comma that
// starts a new "X is ...", a new "there is", a fronted phrase with its own "there is", or a
// new command verb. A clause starting with a command verb is a command, else a description.
#include <algorithm>
#include <set>

#include "extractor.h"

namespace generate {

// Reads one sentence's items. Returns an error message for unsupported commands.
std::string Extractor::sentence(const std::vector<Token>& tokens, std::vector<Item> items,
                                int index) {
  tokens_ = &tokens;
  items_ = std::move(items);
  sentence_ = index;
  consumed_.assign(items_.size(), false);
  item_object_.assign(items_.size(), "");
  description_clause_ = false;
  std::string error;
  readCapacity();
  for (auto [b, e] : clauses()) {
    std::string message = clause(b, e);
    if (!message.empty() && error.empty()) error = message;
  }
  resolveCapacity();
  accountForMentions();
  reportUnconsumed();
  return error;
}

std::vector<std::pair<int, int>> Extractor::clauses() {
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
      if (kind == ItemKind::Copula || kind == ItemKind::Pose || kind == ItemKind::There ||
          kind == ItemKind::Verb)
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
      for (int r = q; r < n && items_[r].kind != ItemKind::And && items_[r].kind != ItemKind::Comma;
           ++r) {
        if (items_[r].kind == ItemKind::There) boundary = true;
      }
      if (!boundary) {
        int r = q;
        while (r < n && items_[r].kind != ItemKind::There) ++r;
        if (r < n && r + 1 < n) boundary = true;
      }
    }
    if ((items_[q].kind == ItemKind::NounPhrase || items_[q].kind == ItemKind::Pronoun) &&
        left_has_verb) {
      int r = q;
      while (r < n && (items_[r].kind == ItemKind::NounPhrase ||
                       items_[r].kind == ItemKind::Pronoun || items_[r].kind == ItemKind::Comma ||
                       items_[r].kind == ItemKind::And || items_[r].kind == ItemKind::Of))
        ++r;
      if (r < n && (items_[r].kind == ItemKind::Copula || items_[r].kind == ItemKind::Pose))
        boundary = true;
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

std::string Extractor::clause(int b, int e) {
  int p = b;
  while (p < e && (items_[p].kind == ItemKind::And || items_[p].kind == ItemKind::Comma))
    consumed_[p++] = true;
  if (p >= e) return "";
  if (items_[p].kind == ItemKind::Verb) return command(p, e);
  description_clause_ = true;
  description(p, e);
  return "";
}

std::string Extractor::clauseText(int b, int e) const {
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

}  // namespace generate
