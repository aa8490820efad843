// Material words: a keyword table and a word splitter for names like "Wood_Oak_1".
//
// Names, tags and material names are all split the same way (letters only, camel case
// broken), so the table needs one entry per word, not per spelling of a file's naming style.
#include "kbuild/material_words.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace kbuild {

namespace {

std::string trim(const std::string& text) {
  size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  size_t end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

std::string toLower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool isSingleWord(const std::string& word) {
  return !word.empty() && std::all_of(word.begin(), word.end(), [](char c) {
    return std::isalpha(static_cast<unsigned char>(c));
  });
}

}  // namespace

kb::Result<MaterialVocabulary> MaterialVocabulary::parse(const std::string& text,
                                                         const std::string& source_name) {
  MaterialVocabulary vocabulary;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    std::string where = source_name + ":" + std::to_string(line_number) + ": ";
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    size_t tab = line.find('\t');
    if (tab == std::string::npos || line.find('\t', tab + 1) != std::string::npos) {
      return kb::fail(where + "expected 2 tab-separated columns (material, keywords)");
    }
    std::string material = toLower(trim(line.substr(0, tab)));
    if (!isSingleWord(material)) {
      return kb::fail(where + "the material '" + material + "' must be one word of letters");
    }
    if (std::find(vocabulary.materials_.begin(), vocabulary.materials_.end(), material) !=
        vocabulary.materials_.end()) {
      return kb::fail(where + "the material '" + material + "' is listed twice");
    }
    std::vector<std::string> keywords{material};
    std::istringstream list(line.substr(tab + 1));
    std::string keyword;
    while (std::getline(list, keyword, ',')) {
      keyword = toLower(trim(keyword));
      if (keyword.empty()) continue;
      if (!isSingleWord(keyword)) {
        return kb::fail(where + "the keyword '" + keyword + "' must be one word of letters");
      }
      keywords.push_back(keyword);
    }
    for (const std::string& word : keywords) {
      auto [at, inserted] = vocabulary.keywords_.emplace(word, material);
      if (!inserted && at->second != material) {
        return kb::fail(where + "the keyword '" + word + "' already denotes '" + at->second + "'");
      }
    }
    vocabulary.materials_.push_back(material);
  }
  return vocabulary;
}

kb::Result<MaterialVocabulary> MaterialVocabulary::load(const std::string& tsv_path) {
  std::ifstream file(tsv_path, std::ios::binary);
  if (!file) return kb::fail(tsv_path + ": cannot read the material vocabulary");
  std::ostringstream text;
  text << file.rdbuf();
  return parse(text.str(), tsv_path);
}

std::optional<std::string> MaterialVocabulary::canonical(const std::string& word) const {
  std::string key = toLower(word);
  if (auto found = keywords_.find(key); found != keywords_.end()) return found->second;
  // Plurals: "cushions", "glasses".
  for (const char* ending : {"s", "es"}) {
    size_t n = std::char_traits<char>::length(ending);
    if (key.size() > n + 2 && key.compare(key.size() - n, n, ending) == 0) {
      if (auto found = keywords_.find(key.substr(0, key.size() - n)); found != keywords_.end()) {
        return found->second;
      }
    }
  }
  return std::nullopt;
}

std::vector<std::string> splitMaterialName(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) words.push_back(toLower(word));
    word.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (!std::isalpha(c)) {
      flush();
      continue;
    }
    if (std::isupper(c) && !word.empty() && std::islower(static_cast<unsigned char>(word.back()))) {
      flush();  // camel case: "darkWood"
    }
    word += static_cast<char>(c);
  }
  flush();
  return words;
}

std::vector<std::string> materialWords(const MaterialVocabulary& vocabulary,
                                       const std::string& name,
                                       const std::vector<std::string>& tags,
                                       const std::vector<std::string>& material_names) {
  std::vector<std::string> out;
  auto scan = [&](const std::string& text) {
    for (const std::string& word : splitMaterialName(text)) {
      std::optional<std::string> material = vocabulary.canonical(word);
      if (material && std::find(out.begin(), out.end(), *material) == out.end()) {
        out.push_back(*material);
      }
    }
  };
  scan(name);
  for (const std::string& tag : tags) scan(tag);
  for (const std::string& material_name : material_names) scan(material_name);
  return out;
}

std::vector<std::string> materialWords(const MaterialVocabulary& vocabulary, const std::string& name,
                                       const std::vector<std::string>& tags, const kb::Mesh& mesh, bool living) {
  // Area per material, and how much of it is see-through.
  std::vector<double> area(mesh.materials.size(), 0.0);
  double total = 0, clear = 0;
  const size_t vertex_count = mesh.vertexCount();
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t m = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0;
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    if (m >= mesh.materials.size() || i0 >= vertex_count || i1 >= vertex_count || i2 >= vertex_count) continue;
    const double a = 0.5 * kb::length(kb::cross(mesh.vertex(i1) - mesh.vertex(i0), mesh.vertex(i2) - mesh.vertex(i0)));
    if (!std::isfinite(a)) continue;
    area[m] += a;
    total += a;
    if (mesh.materials[m].opacity < 0.9f) clear += a;
  }
  const bool see_through = total > 0 && clear >= 0.01 * total;

  std::vector<std::string> out;
  auto keep = [&](const std::string& material) {
    if (material == "glass" && !see_through) return;
    if (std::find(out.begin(), out.end(), material) == out.end()) out.push_back(material);
  };
  // The name and tags.
  if (!living) {
    std::vector<std::string> texts{name};
    texts.insert(texts.end(), tags.begin(), tags.end());
    for (const std::string& text : texts) {
      for (const std::string& word : splitMaterialName(text)) {
        if (auto material = vocabulary.canonical(word)) keep(*material);
      }
    }
  }
  // The mesh's material names, by the area they cover.
  std::vector<std::pair<std::string, double>> by_area;
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    std::vector<std::string> seen;
    for (const std::string& word : splitMaterialName(mesh.materials[m].name)) {
      auto material = vocabulary.canonical(word);
      if (!material || std::find(seen.begin(), seen.end(), *material) != seen.end()) continue;
      seen.push_back(*material);
      auto it = std::find_if(by_area.begin(), by_area.end(), [&](const auto& e) { return e.first == *material; });
      if (it == by_area.end()) by_area.push_back({*material, area[m]});
      else it->second += area[m];
    }
  }
  std::stable_sort(by_area.begin(), by_area.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  for (const auto& [material, covered] : by_area) {
    if (total > 0 && covered >= 0.03 * total) keep(material);
  }
  return out;
}

}  // namespace kbuild
