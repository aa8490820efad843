// Reading mentions: a noun phrase or pronoun plus what follows it (spatial phrases with their
// objects, "with" lists, "of Y"), as a small recursive descent over the items. Nothing here
// creates objects; the readers of descriptions and commands do.
#include <algorithm>
#include <set>

#include "extractor.h"

namespace generate {

bool Extractor::isMentionStart(int p, int e) const {
  return p < e && ((items_[p].kind == ItemKind::NounPhrase && !items_[p].np.attributes_only) ||
                   items_[p].kind == ItemKind::Pronoun);
}

namespace {

/// One word ending in -ed or -ing: "mounted", "scattered", "hanging" (not "stands", "is set").
bool participle(const std::string& word) {
  auto ends = [&](const char* suffix) {
    const size_t n = std::char_traits<char>::length(suffix);
    return word.size() > n + 2 && word.compare(word.size() - n, n, suffix) == 0;
  };
  return word.find(' ') == std::string::npos && (ends("ed") || ends("ing"));
}

}  // namespace

std::optional<Mention> Extractor::mention(int& p, int e, bool allow_with, bool allow_spatial) {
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
    if (kind == ItemKind::Relative) {
      consumed_[p++] = true;
      // "a chair that is red": the attributes describe the noun.
      if (p < e && items_[p].kind == ItemKind::NounPhrase && items_[p].np.attributes_only &&
          !m.pronoun) {
        mergeAttributes(m.np.attributes, items_[p].np.attributes);
        consumed_[p++] = true;
      }
      continue;
    }
    // A participle after the noun, then where: "a TV mounted on the wall", "books scattered on
    // the bed". ("is mounted" belongs to the sentence's predicate, not to the noun.)
    if (kind == ItemKind::Pose && allow_spatial && !m.pronoun && p + 1 < e &&
        items_[p + 1].kind == ItemKind::Spatial && participle(items_[p].text)) {
      consumed_[p++] = true;
      m.placed_by_participle = true;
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
      // A "with" list may hold its own ("a bedroom with a bed and a desk with a lamp").
      ++with_depth_;
      for (auto& item : list(p, e, true, true)) m.with_items.push_back(std::move(item));
      --with_depth_;
      continue;
    }
    // ", each with a monitor": distributive.
    if (allow_with && !m.pronoun && (m.np.plural || m.np.count.n > 1)) {
      int q = p;
      if (q < e && items_[q].kind == ItemKind::Comma) ++q;
      if (q + 2 < e + 1 && q < e && items_[q].text == "each" && q + 1 < e &&
          items_[q + 1].kind == ItemKind::With && isMentionStart(q + 2, e)) {
        for (int j = p; j < q + 2; ++j) consumed_[j] = true;
        p = q + 2;
        m.with_each = true;
        ++with_depth_;
        for (auto& item : list(p, e, true, true)) m.with_items.push_back(std::move(item));
        --with_depth_;
        continue;
      }
    }
    break;
  }
  return m;
}

std::vector<Mention> Extractor::list(int& p, int e, bool allow_with, bool allow_spatial) {
  std::vector<Mention> out;
  auto first = mention(p, e, allow_with, allow_spatial);
  if (!first) return out;
  out.push_back(std::move(*first));
  while (p < e) {
    int q = p;
    bool comma = false;
    while (q < e && (items_[q].kind == ItemKind::Comma || items_[q].kind == ItemKind::And)) {
      comma = comma || items_[q].kind == ItemKind::Comma;
      ++q;
    }
    if (q == p || !isMentionStart(q, e)) break;
    // A "with" list inside a "with" list ends at a comma: "a room with a tv stand with a
    // television, a bookcase ..." puts the bookcase in the room.
    if (comma && with_depth_ >= 2) break;
    const std::vector<bool> consumed_before = consumed_;
    const int p_before = p;
    for (int j = p; j < q; ++j) consumed_[j] = true;
    p = q;
    auto next = mention(p, e, allow_with, allow_spatial);
    // After a comma, an item of a "with" list that is put somewhere of its own is no part of
    // it: "a couch with a blanket and two pillows, and a TV mounted on the wall in front of it".
    if (comma && with_depth_ >= 1 && next->placed_by_participle) {
      consumed_ = consumed_before;
      p = p_before;
      break;
    }
    out.push_back(std::move(*next));
  }
  return out;
}

// A spatial phrase at p and its objects. False (p unchanged) when it needs an object and
// none follows.
bool Extractor::spatial(int& p, int e, Attach& attach) {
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
    attach.part =
        (object->np.ordinal.empty() ? "" : ordinalWord(object->np.ordinal) + " ") + object->np.word;
    for (auto& a : object->attaches) whole.attaches.push_back(std::move(a));
    object = std::move(whole);
  }
  attach.objects.push_back(std::move(*object));
  // "between X and Y", "in the middle of X and Y", "surrounded by X, Y and Z".
  const std::string& special = attach.entry.special;
  const size_t most = special == "surrounded"                         ? 6
                      : (special == "between" || special == "center") ? 2
                                                                      : 1;
  while (attach.objects.size() < most) {
    int r = q;
    while (r < e && (items_[r].kind == ItemKind::And || items_[r].kind == ItemKind::Comma)) ++r;
    if (r == q || !isMentionStart(r, e)) break;
    if (special == "center" && items_[q].kind != ItemKind::And) break;
    for (int j = q; j < r; ++j) consumed_[j] = true;
    auto next = mention(r, e, false, false);
    attach.objects.push_back(std::move(*next));
    q = r;
  }
  p = q;
  return true;
}

std::string Extractor::ordinalWord(const std::string& ordinal) {
  static const char* kWords[] = {"", "first", "second", "third", "fourth", "fifth"};
  const int n = std::atoi(ordinal.c_str());
  if (n >= 1 && n <= 5) return kWords[n];
  return ordinal;
}

}  // namespace generate
