// Reading gold cases: nlohmann_json stays here; every problem names file:line and the case.
#include "generate/gold_case.h"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "generate/relations.h"

namespace generate {

using Json = nlohmann::json;

kb::Result<GoldCase> parseGoldCase(std::string_view line, const std::string& where) {
  Json j;
  try {
    j = Json::parse(line.begin(), line.end());
  } catch (const Json::parse_error& e) {
    return kb::fail(where + ": malformed JSON at byte " + std::to_string(e.byte));
  } catch (const Json::out_of_range&) {
    return kb::fail(where + ": malformed JSON: a number is too large");
  }
  if (!j.is_object()) return kb::fail(where + ": a case must be a JSON object");
  auto str = [&](const Json& o, const char* key) -> std::string {
    return o.contains(key) && o.at(key).is_string() ? o.at(key).get<std::string>() : "";
  };
  GoldCase c;
  c.id = str(j, "id");
  if (c.id.empty()) return kb::fail(where + ": the case has no 'id'");
  const std::string at = where + " (" + c.id + ")";
  c.text = str(j, "text");
  c.scene_type = str(j, "scene_type");
  if (j.contains("commands") && j.at("commands").is_array()) {
    for (const Json& cmd : j.at("commands"))
      if (cmd.is_string()) c.commands.push_back(cmd.get<std::string>());
  }
  if (!j.contains("objects") || !j.at("objects").is_array()) {
    return kb::fail(at + ": 'objects' must be an array");
  }
  for (const Json& o : j.at("objects")) {
    GoldObject g;
    g.category = str(o, "category");
    g.name = str(o, "name");
    if (g.name.empty()) g.name = g.category;
    if (g.category.empty()) return kb::fail(at + ": an object has no 'category'");
    if (o.contains("count")) {
      const Json& n = o.at("count");
      if (n.is_number_integer() && n.get<long long>() >= 0) {
        g.count = static_cast<int>(n.get<long long>());
      } else if (n.is_string() && n.get<std::string>().rfind(">=", 0) == 0) {
        try {
          g.count = std::stoi(n.get<std::string>().substr(2));
        } catch (...) {
          return kb::fail(at + ": count '" + n.get<std::string>() + "' is not \">=N\"");
        }
        g.at_least = true;
      } else {
        return kb::fail(at + ": object '" + g.name + "' has a count that is neither N nor \">=N\"");
      }
    }
    if (o.contains("attributes") && o.at("attributes").is_object()) {
      for (auto it = o.at("attributes").begin(); it != o.at("attributes").end(); ++it) {
        if (it.key() != "color" && it.key() != "material" && it.key() != "size") {
          return kb::fail(at + ": unknown attribute '" + it.key() + "' (color, material, size)");
        }
        if (!it.value().is_string()) return kb::fail(at + ": attribute values must be strings");
        g.attributes[it.key()] = it.value().get<std::string>();
      }
    }
    c.objects.push_back(std::move(g));
  }
  static const std::set<std::string> kRelations = {
      "on",       "under",       "above",  "inside", "next_to", "near",         "left_of",
      "right_of", "in_front_of", "behind", "facing", "around",  "against_wall", "on_wall"};
  auto known = [&](const std::string& name) {
    return std::any_of(c.objects.begin(), c.objects.end(),
                       [&](const GoldObject& g) { return g.name == name; });
  };
  if (j.contains("relations") && j.at("relations").is_array()) {
    for (const Json& r : j.at("relations")) {
      GoldRelation rel{str(r, "rel"), str(r, "a"), str(r, "b")};
      if (kRelations.count(rel.rel) == 0) {
        return kb::fail(at + ": unknown relation '" + rel.rel + "'");
      }
      const std::string quantifier = str(r, "quantifier");
      if (!quantifier.empty() && quantifier != "each") {
        return kb::fail(at + ": unknown quantifier '" + quantifier + "' (only \"each\")");
      }
      rel.each = quantifier == "each";
      if (r.contains("each_of")) {
        rel.each_of = str(r, "each_of");
        if (rel.each_of != "a" && rel.each_of != "b") {
          return kb::fail(at + ": each_of must be \"a\" or \"b\"");
        }
      }
      if (!known(rel.a) || (!isUnaryRelation(rel.rel) && !known(rel.b))) {
        return kb::fail(at + ": relation " + rel.rel + "(" + rel.a + ", " + rel.b +
                        ") names an object the case does not list");
      }
      c.relations.push_back(std::move(rel));
    }
  }
  if (j.contains("absent") && j.at("absent").is_array()) {
    for (const Json& a : j.at("absent"))
      if (a.is_string()) c.absent.push_back(a.get<std::string>());
  }
  return c;
}

kb::Result<std::vector<GoldCase>> readGoldCases(const std::string& path) {
  std::ifstream in(path);
  if (!in) return kb::fail("cannot read gold cases '" + path + "'");
  std::vector<GoldCase> cases;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    kb::Result<GoldCase> c = parseGoldCase(line, path + ":" + std::to_string(number));
    if (!c) return c.error();
    for (const GoldCase& seen : cases) {
      if (seen.id == c->id) {
        return kb::fail(path + ":" + std::to_string(number) + ": id '" + c->id + "' is repeated");
      }
    }
    c->file = path;
    cases.push_back(std::move(*c));
  }
  return cases;
}

}  // namespace generate
