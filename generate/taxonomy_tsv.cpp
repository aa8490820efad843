// A lenient reader of taxonomy TSV files (see taxonomy_tsv.h).
#include "generate/taxonomy_tsv.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace generate {

namespace {
std::string trim(const std::string& s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  std::string out = s.substr(b, e - b);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}
}  // namespace

kb::Result<kb::Taxonomy> readTaxonomyTsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return kb::fail(path + ": cannot read the taxonomy file");
  kb::Taxonomy taxonomy;
  if (auto status = taxonomy.add(kb::CategoryInfo{kb::Taxonomy::kRoot, "", {}, "", "curated"}); !status)
    return status.error();
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> columns;
    std::string column;
    std::istringstream split(line);
    while (std::getline(split, column, '\t')) columns.push_back(column);
    if (columns.empty()) continue;
    kb::CategoryInfo info;
    info.name = trim(columns[0]);
    if (info.name.empty()) return kb::fail(path + ":" + std::to_string(number) + ": empty category name");
    if (info.name == kb::Taxonomy::kRoot) continue;
    info.parent = columns.size() > 1 ? trim(columns[1]) : "";
    if (info.parent.empty()) return kb::fail(path + ":" + std::to_string(number) + ": '" + info.name + "' has no parent");
    if (columns.size() > 2) {
      std::istringstream synonyms(columns[2]);
      std::string synonym;
      while (std::getline(synonyms, synonym, ',')) {
        synonym = trim(synonym);
        if (synonym.empty() || taxonomy.resolve(synonym)) continue;
        info.synonyms.push_back(synonym);
      }
    }
    if (columns.size() > 3) info.wordnet = trim(columns[3]);
    info.origin = "curated";
    if (auto status = taxonomy.add(info); !status)
      return kb::fail(path + ":" + std::to_string(number) + ": " + status.error().message);
  }
  return taxonomy;
}

}  // namespace generate
