// The category tree: parent links by name, a synonym index, and the walks over them.
//
// The tree is small (hundreds of categories) and read far more often than written, so it is
// two hash maps and nothing else: walks up follow parent names, walks down scan the map.
// Every name is stored lower-case and trimmed; lookups lower-case their argument, and the
// walks (parent, lineage, isA, children) accept a synonym for the category it names.
// add() keeps three invariants: every parent exists, there is no cycle, and a word names at
// most one category (as its name or as one of its synonyms).
#include "kb/taxonomy.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <unordered_set>

namespace kb {

namespace {

std::string normaliseName(const std::string& text) {
  size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  std::string out = text.substr(begin, end - begin);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

Status Taxonomy::add(CategoryInfo info) {
  info.name = normaliseName(info.name);
  info.parent = normaliseName(info.parent);
  if (info.name.empty()) return fail("a category needs a name");

  // Parent and cycle checks.
  if (info.parent.empty()) {
    if (info.name != kRoot) {
      return fail("category '" + info.name + "' needs a parent (only '" + kRoot + "' is the root)");
    }
  } else {
    if (info.name == kRoot) return fail(std::string("the root '") + kRoot + "' has no parent");
    if (!contains(info.parent)) {
      return fail("category '" + info.name + "': unknown parent '" + info.parent +
                  "' (add parents first)");
    }
    for (const std::string& up : lineage(info.parent)) {
      if (up == info.name) {
        return fail("category '" + info.name + "' under '" + info.parent + "' would make a cycle");
      }
    }
  }

  // Name and synonym clashes.
  if (auto owner = synonyms_.find(info.name);
      owner != synonyms_.end() && owner->second != info.name) {
    return fail("category '" + info.name + "' is already a synonym of '" + owner->second + "'");
  }
  std::vector<std::string> synonyms;
  std::unordered_set<std::string> seen;
  for (const std::string& raw : info.synonyms) {
    std::string synonym = normaliseName(raw);
    if (synonym.empty() || synonym == info.name || !seen.insert(synonym).second) continue;
    if (categories_.count(synonym)) {
      return fail("synonym '" + synonym + "' of '" + info.name + "' is itself a category");
    }
    if (auto owner = synonyms_.find(synonym);
        owner != synonyms_.end() && owner->second != info.name) {
      return fail("synonym '" + synonym + "' of '" + info.name + "' already names '" +
                  owner->second + "'");
    }
    synonyms.push_back(std::move(synonym));
  }
  info.synonyms = std::move(synonyms);

  // Replace: drop the old entry's synonyms first.
  if (auto old = categories_.find(info.name); old != categories_.end()) {
    for (const std::string& synonym : old->second.synonyms) synonyms_.erase(synonym);
  }
  for (const std::string& synonym : info.synonyms) synonyms_[synonym] = info.name;
  std::string name = info.name;
  categories_[name] = std::move(info);
  return ok();
}

bool Taxonomy::contains(const std::string& name) const {
  return categories_.count(normaliseName(name)) > 0;
}

std::optional<std::string> Taxonomy::resolve(const std::string& name_or_synonym) const {
  std::string key = normaliseName(name_or_synonym);
  if (categories_.count(key)) return key;
  if (auto found = synonyms_.find(key); found != synonyms_.end()) return found->second;
  return std::nullopt;
}

const CategoryInfo* Taxonomy::find(const std::string& name) const {
  auto found = categories_.find(normaliseName(name));
  return found == categories_.end() ? nullptr : &found->second;
}

std::optional<std::string> Taxonomy::parent(const std::string& name) const {
  std::optional<std::string> canonical = resolve(name);
  if (!canonical) return std::nullopt;
  const CategoryInfo& info = categories_.at(*canonical);
  if (info.parent.empty()) return std::nullopt;
  return info.parent;
}

std::vector<std::string> Taxonomy::lineage(const std::string& name) const {
  std::vector<std::string> out;
  std::optional<std::string> current = resolve(name);
  // add() rules out cycles; the bound only guards against a corrupted map.
  while (current && out.size() <= categories_.size()) {
    out.push_back(*current);
    const CategoryInfo& info = categories_.at(*current);
    if (info.parent.empty()) break;
    current = info.parent;
  }
  return out;
}

const CategoryInfo* Taxonomy::lookup(const std::string& name_or_synonym) const {
  // Hot path (priors and matching call this in loops): exact names first, no copies.
  if (auto found = categories_.find(name_or_synonym); found != categories_.end()) return &found->second;
  std::string key = normaliseName(name_or_synonym);
  if (auto found = categories_.find(key); found != categories_.end()) return &found->second;
  if (auto synonym = synonyms_.find(key); synonym != synonyms_.end()) {
    if (auto found = categories_.find(synonym->second); found != categories_.end()) return &found->second;
  }
  return nullptr;
}

bool Taxonomy::isA(const std::string& name, const std::string& ancestor) const {
  const CategoryInfo* target = lookup(ancestor);
  if (!target) return false;
  const CategoryInfo* current = lookup(name);
  // add() rules out cycles; the bound only guards against a corrupted map.
  for (size_t steps = 0; current && steps <= categories_.size(); ++steps) {
    if (current == target) return true;
    if (current->parent.empty()) break;
    auto up = categories_.find(current->parent);
    current = up == categories_.end() ? nullptr : &up->second;
  }
  return false;
}

std::vector<std::string> Taxonomy::children(const std::string& name) const {
  std::vector<std::string> out;
  std::optional<std::string> canonical = resolve(name);
  if (!canonical) return out;
  for (const auto& [child, info] : categories_) {
    if (info.parent == *canonical) out.push_back(child);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const CategoryInfo*> Taxonomy::topologicalOrder() const {
  std::unordered_map<std::string, std::vector<const CategoryInfo*>> below;
  std::vector<const CategoryInfo*> roots;
  for (const auto& [name, info] : categories_) {
    if (info.parent.empty()) {
      roots.push_back(&info);
    } else {
      below[info.parent].push_back(&info);
    }
  }
  auto by_name = [](const CategoryInfo* a, const CategoryInfo* b) { return a->name < b->name; };
  std::sort(roots.begin(), roots.end(), by_name);
  for (auto& [parent, kids] : below) std::sort(kids.begin(), kids.end(), by_name);

  // Depth first, so that each subtree stays together; parents always precede children.
  std::vector<const CategoryInfo*> out;
  out.reserve(categories_.size());
  std::function<void(const CategoryInfo*)> visit = [&](const CategoryInfo* info) {
    out.push_back(info);
    if (auto kids = below.find(info->name); kids != below.end()) {
      for (const CategoryInfo* kid : kids->second) visit(kid);
    }
  };
  for (const CategoryInfo* root : roots) visit(root);
  return out;
}

}  // namespace kb
