// The curated taxonomy table: a line-oriented TSV reader that checks the tree as it goes.
//
// Lines are added to the Taxonomy in file order, so "parents first" falls out of
// Taxonomy::add, and each of its errors is reported with the line that caused it.
#include "kb/taxonomy_file.h"

#include <fstream>
#include <sstream>
#include <vector>

namespace kb {

namespace {

std::string trim(const std::string& text) {
  size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  size_t end = text.find_last_not_of(" \t\r");
  return text.substr(begin, end - begin + 1);
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    size_t at = text.find(separator, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) break;
    start = at + 1;
  }
  return parts;
}

}  // namespace

kb::Result<kb::Taxonomy> parseTaxonomy(const std::string& text, const std::string& source_name) {
  kb::Taxonomy taxonomy;
  if (kb::Status s = taxonomy.add({kb::Taxonomy::kRoot, "", {}, "", "curated"}); !s)
    return s.error();
  bool root_listed = false;

  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::string where = source_name + ":" + std::to_string(line_number) + ": ";
    if (trim(line).empty() || trim(line)[0] == '#') continue;

    // Columns.
    std::vector<std::string> columns = split(line, '\t');
    if (columns.size() < 3 || columns.size() > 4) {
      return kb::fail(where + "expected 3 or 4 tab-separated columns (category, parent, " +
                      "synonyms, wordnet), found " + std::to_string(columns.size()));
    }
    kb::CategoryInfo info;
    info.name = trim(columns[0]);
    info.parent = trim(columns[1]);
    for (const std::string& synonym : split(columns[2], ',')) {
      if (!trim(synonym).empty()) info.synonyms.push_back(trim(synonym));
    }
    if (columns.size() == 4) info.wordnet = trim(columns[3]);
    info.origin = "curated";
    if (info.name.empty()) return kb::fail(where + "empty category name");

    // The tree.
    bool is_root = info.name == kb::Taxonomy::kRoot;
    if ((is_root && root_listed) || (!is_root && taxonomy.contains(info.name))) {
      return kb::fail(where + "duplicate category '" + info.name + "'");
    }
    if (is_root) root_listed = true;
    if (!info.parent.empty() && !taxonomy.contains(info.parent)) {
      return kb::fail(where + "unknown parent '" + info.parent + "' of '" + info.name +
                      "' (parents must come before their children)");
    }
    if (kb::Status s = taxonomy.add(std::move(info)); !s)
      return kb::fail(where + s.error().message);
  }
  return taxonomy;
}

kb::Result<kb::Taxonomy> loadTaxonomyFile(const std::string& tsv_path) {
  std::ifstream file(tsv_path, std::ios::binary);
  if (!file) return kb::fail(tsv_path + ": cannot read the taxonomy file");
  std::ostringstream text;
  text << file.rdbuf();
  return parseTaxonomy(text.str(), tsv_path);
}

}  // namespace kb
