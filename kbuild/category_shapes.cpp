// Shape rules (see category_shapes.h): a small TSV of ordered rows, each a conjunction of
// threshold conditions; a linear scan per query is enough for a few dozen rows.
#include "kbuild/category_shapes.h"

#include <algorithm>
#include <charconv>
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

std::vector<std::string> splitTabs(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    size_t tab = line.find('\t', start);
    out.push_back(trim(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start)));
    if (tab == std::string::npos) break;
    start = tab + 1;
  }
  return out;
}

}  // namespace

kb::Result<ShapeRules> ShapeRules::parse(const std::string& text, const std::string& source) {
  ShapeRules rules;
  rules.source_ = source;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const std::string where = source + ":" + std::to_string(number) + ": ";
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    std::vector<std::string> fields = splitTabs(line);
    if (fields.size() < 2 || fields.size() > 3) {
      return kb::fail(where + "expected 2 or 3 tab-separated columns (category, specific category, conditions)");
    }
    if (fields[0].empty() || fields[1].empty()) return kb::fail(where + "empty category");
    Rule rule{fields[0], fields[1], {}, number};
    std::istringstream words(fields.size() == 3 ? fields[2] : "");
    std::string word;
    while (words >> word) {
      Condition c;
      if (word.rfind("scene=", 0) == 0 && word.size() > 6) {
        c.kind = Condition::Kind::Scene;
        c.scene_type = word.substr(6);
        std::replace(c.scene_type.begin(), c.scene_type.end(), '_', ' ');
        rule.conditions.push_back(c);
        continue;
      }
      if (word == "wall" || word == "ceiling") {
        c.kind = word == "wall" ? Condition::Kind::Wall : Condition::Kind::Ceiling;
        rule.conditions.push_back(c);
        continue;
      }
      size_t op = word.find_first_of("<>");
      const std::string name = word.substr(0, op);
      if (op == std::string::npos || (name != "height" && name != "largest" && name != "bottom")) {
        return kb::fail(where + "unknown condition '" + word +
                        "' (height, largest, bottom with < or >=; wall; ceiling; scene=TYPE)");
      }
      c.kind = name == "height" ? Condition::Kind::Height
               : name == "largest" ? Condition::Kind::Largest : Condition::Kind::Bottom;
      std::string number_text;
      if (word.compare(op, 2, ">=") == 0) {
        c.at_least = true;
        number_text = word.substr(op + 2);
      } else if (word[op] == '<' && (op + 1 >= word.size() || word[op + 1] != '=')) {
        c.at_least = false;
        number_text = word.substr(op + 1);
      } else {
        return kb::fail(where + "condition '" + word + "': use '<' or '>='");
      }
      const char* first = number_text.data();
      const char* last = first + number_text.size();
      auto [end, error] = std::from_chars(first, last, c.value);
      if (error != std::errc() || end != last || !std::isfinite(c.value)) {
        return kb::fail(where + "condition '" + word + "': '" + number_text + "' is not a number");
      }
      rule.conditions.push_back(c);
    }
    rules.rules_.push_back(std::move(rule));
  }
  return rules;
}

kb::Result<ShapeRules> ShapeRules::load(const std::string& tsv_path) {
  std::ifstream file(tsv_path, std::ios::binary);
  if (!file) return kb::fail(tsv_path + ": cannot read the shape rules");
  std::ostringstream text;
  text << file.rdbuf();
  return parse(text.str(), tsv_path);
}

kb::Status ShapeRules::check(const kb::Taxonomy& taxonomy) const {
  std::string bad;
  for (const Rule& r : rules_) {
    const std::string where = source_ + ":" + std::to_string(r.line) + ": ";
    if (!taxonomy.contains(r.category)) {
      bad += " " + where + "'" + r.category + "' is not in the taxonomy;";
    } else if (!taxonomy.contains(r.specific)) {
      bad += " " + where + "'" + r.specific + "' is not in the taxonomy;";
    } else if (!taxonomy.isA(r.specific, r.category) && taxonomy.parent(r.specific) != taxonomy.parent(r.category)) {
      bad += " " + where + "'" + r.specific + "' is neither a kind of '" + r.category + "' nor beside it;";
    }
  }
  if (bad.empty()) return kb::ok();
  bad.pop_back();
  return kb::fail("shape rules name categories wrongly:" + bad);
}

ShapeRules ShapeRules::restrictedTo(const kb::Taxonomy& taxonomy) const {
  ShapeRules out;
  out.source_ = source_;
  for (const Rule& r : rules_) {
    if (taxonomy.contains(r.category) && taxonomy.contains(r.specific)) out.rules_.push_back(r);
  }
  return out;
}

bool ShapeRules::holds(const Condition& c, const ShapeFacts& f) {
  double value = 0;
  switch (c.kind) {
    case Condition::Kind::Wall: return f.on_wall;
    case Condition::Kind::Ceiling: return f.on_ceiling;
    case Condition::Kind::Scene: {
      std::string type = f.scene_type;
      for (char& ch : type) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      return type == c.scene_type;
    }
    case Condition::Kind::Height: value = f.size_m.z; break;
    case Condition::Kind::Largest: value = std::max({f.size_m.x, f.size_m.y, f.size_m.z}); break;
    case Condition::Kind::Bottom: value = f.bottom_m; break;
  }
  return c.at_least ? value >= c.value : value < c.value;
}

std::optional<std::string> ShapeRules::refine(const std::string& category,
                                              const ShapeFacts& facts) const {
  for (const Rule& r : rules_) {
    if (r.category != category) continue;
    if (std::all_of(r.conditions.begin(), r.conditions.end(),
                    [&](const Condition& c) { return holds(c, facts); })) {
      return r.specific;
    }
  }
  return std::nullopt;
}

}  // namespace kbuild
