// JSON, text and summary writers for ParsedText (see parse_output.h). The only file of the
// library that includes nlohmann/json.hpp.
#include "generate/parse_output.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "generate/text_parser.h"

namespace generate {

namespace {

using nlohmann::json;

json countJson(const Count& count) {
  if (count.at_least) return ">=" + std::to_string(count.n);
  return count.n;
}

json objectJson(const ObjectSpec& o) {
  json j = {{"id", o.id},
            {"category", o.category},
            {"word", o.word},
            {"count", countJson(o.count)},
            {"definite", o.definite},
            {"sentence", o.sentence}};
  json attributes = json::object();
  if (!o.attributes.colour.empty()) attributes["color"] = o.attributes.colour;
  if (!o.attributes.material.empty()) attributes["material"] = o.attributes.material;
  if (!o.attributes.size.empty()) attributes["size"] = o.attributes.size;
  if (!o.attributes.modifiers.empty()) attributes["modifiers"] = o.attributes.modifiers;
  j["attributes"] = attributes;
  if (!o.region.empty()) j["region"] = o.region;
  if (!o.contents.empty()) j["contents"] = o.contents;
  if (!o.each_of.empty()) j["each_of"] = o.each_of;
  return j;
}

json constraintJson(const Constraint& c) {
  json j = {{"rel", relationName(c.relation)}, {"a", c.a}};
  if (!c.b.empty()) j["b"] = c.b;
  if (!c.part.empty()) j["part"] = c.part;
  return j;
}

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

// Names objects by category for summaries: "chair", "chair#2".
class Namer {
 public:
  explicit Namer(const ParsedText& parsed) {
    std::vector<const ObjectSpec*> all;
    for (const auto& o : parsed.scene.objects) all.push_back(&o);
    for (const auto& op : parsed.operations) {
      for (const auto& t : op.targets) all.push_back(&t);
      for (const auto& r : op.references) all.push_back(&r);
      if (op.replacement) all.push_back(&*op.replacement);
    }
    std::sort(all.begin(), all.end(), [](const ObjectSpec* a, const ObjectSpec* b) {
      return std::stoi(a->id.substr(1)) < std::stoi(b->id.substr(1));
    });
    std::map<std::string, int> seen;
    for (const ObjectSpec* o : all) {
      if (names_.count(o->id)) continue;
      const std::string base = o->category.empty() ? "selection" : o->category;
      const int n = ++seen[base];
      names_[o->id] = n == 1 ? base : base + "#" + std::to_string(n);
    }
  }
  std::string operator()(const std::string& id) const {
    auto it = names_.find(id);
    return it == names_.end() ? id : it->second;
  }

 private:
  std::map<std::string, std::string> names_;
};

std::string summaryObject(const ObjectSpec& o, const Namer& name) {
  std::string out = (o.count.at_least ? ">=" : "") + std::to_string(o.count.n) + " " +
                    (o.category.empty() ? "selection" : o.category);
  std::vector<std::string> parts;
  if (!o.attributes.colour.empty()) parts.push_back("color=" + o.attributes.colour);
  if (!o.attributes.material.empty()) parts.push_back("material=" + o.attributes.material);
  if (!o.attributes.size.empty()) parts.push_back("size=" + o.attributes.size);
  if (!o.attributes.modifiers.empty()) {
    std::string m = "mods=";
    for (size_t k = 0; k < o.attributes.modifiers.size(); ++k)
      m += (k ? "+" : "") + o.attributes.modifiers[k];
    parts.push_back(m);
  }
  if (!o.contents.empty()) parts.push_back("contents=" + o.contents);
  if (!o.each_of.empty()) parts.push_back("each=" + name(o.each_of));
  if (!o.region.empty()) parts.push_back("region=" + o.region);
  if (!parts.empty()) {
    out += " {";
    for (size_t k = 0; k < parts.size(); ++k) out += (k ? ", " : "") + parts[k];
    out += "}";
  }
  return out;
}

std::string summaryConstraint(const Constraint& c, const Namer& name) {
  std::string out = std::string(relationName(c.relation)) + "(" + name(c.a);
  if (!c.b.empty()) out += ", " + name(c.b);
  out += ")";
  if (!c.part.empty()) out += "[" + c.part + "]";
  return out;
}

}  // namespace

std::string toJson(const ParsedText& parsed, int indent) {
  json tmpl = {{"scene_type", parsed.scene.scene_type},
               {"objects", json::array()},
               {"constraints", json::array()}};
  for (const auto& o : parsed.scene.objects) tmpl["objects"].push_back(objectJson(o));
  for (const auto& c : parsed.scene.constraints) tmpl["constraints"].push_back(constraintJson(c));
  json ops = json::array();
  for (const auto& op : parsed.operations) {
    json j = {{"kind", operationName(op.kind)},
              {"text", op.text},
              {"targets", json::array()},
              {"references", json::array()},
              {"constraints", json::array()}};
    for (const auto& t : op.targets) j["targets"].push_back(objectJson(t));
    for (const auto& r : op.references) j["references"].push_back(objectJson(r));
    for (const auto& c : op.constraints) j["constraints"].push_back(constraintJson(c));
    if (op.replacement) j["replacement"] = objectJson(*op.replacement);
    if (!op.direction.empty()) j["direction"] = op.direction;
    if (!op.direction_reference.empty()) j["direction_reference"] = op.direction_reference;
    if (op.distance_m) j["distance_m"] = *op.distance_m;
    if (op.kind == OperationKind::Scale) j["factor"] = op.factor;
    if (!op.support.empty()) j["support"] = op.support;
    ops.push_back(j);
  }
  json unused = json::array();
  for (const auto& u : parsed.unused) {
    unused.push_back({{"word", u.word},
                      {"sentence", u.sentence},
                      {"position", u.position},
                      {"reason", u.reason},
                      {"suggestions", u.suggestions}});
  }
  json root = {{"kind", parsed.isCommand() ? (parsed.scene.objects.empty() ? "commands" : "mixed")
                                           : "description"},
               {"template", tmpl},
               {"operations", ops},
               {"unused", unused},
               {"notes", parsed.notes},
               {"sentences", parsed.sentences},
               {"words", parsed.words}};
  return root.dump(indent < 0 ? -1 : indent);
}

std::string toText(const ParsedText& parsed) {
  const Namer name(parsed);
  std::string out;
  if (!parsed.scene.scene_type.empty()) out += "scene type: " + parsed.scene.scene_type + "\n";
  if (!parsed.scene.objects.empty()) {
    out += "objects:\n";
    for (const auto& o : parsed.scene.objects) {
      out += "  " + o.id + "  " + describeObject(o) + "   (\"" + o.word + "\"" +
             (o.definite ? ", definite" : "") + ")\n";
    }
  }
  if (!parsed.scene.constraints.empty()) {
    out += "relations:\n";
    for (const auto& c : parsed.scene.constraints) out += "  " + summaryConstraint(c, name) + "\n";
  }
  for (const auto& op : parsed.operations) {
    out += std::string("operation: ") + operationName(op.kind) + "   \"" + op.text + "\"\n";
    for (const auto& t : op.targets) {
      out += "  target " + t.id + "  " + describeObject(t) +
             (t.definite ? "  (existing)" : "  (new)") + "\n";
    }
    if (op.replacement)
      out += "  with " + op.replacement->id + "  " + describeObject(*op.replacement) + "  (new)\n";
    for (const auto& r : op.references) out += "  ref " + r.id + "  " + describeObject(r) + "\n";
    for (const auto& c : op.constraints) out += "  " + summaryConstraint(c, name) + "\n";
    if (!op.direction.empty()) {
      out += "  direction: " + op.direction +
             (op.direction_reference.empty() ? "" : " " + name(op.direction_reference)) + "\n";
    }
    if (op.distance_m) out += "  distance: " + number(*op.distance_m) + " m\n";
    if (op.kind == OperationKind::Scale) out += "  factor: " + number(op.factor) + "\n";
    if (!op.support.empty()) out += "  support: " + name(op.support) + "\n";
  }
  for (const auto& u : parsed.unused) {
    out += "unused: '" + u.word + "' (" + u.reason + ")";
    if (!u.suggestions.empty()) {
      out += " did you mean ";
      for (size_t k = 0; k < u.suggestions.size(); ++k) out += (k ? " or " : "") + u.suggestions[k];
      out += "?";
    }
    out += "\n";
  }
  for (const auto& n : parsed.notes) out += "note: " + n + "\n";
  return out;
}

std::string summarize(const ParsedText& parsed) {
  const Namer name(parsed);
  json j = json::object();
  if (!parsed.scene.scene_type.empty()) j["scene"] = parsed.scene.scene_type;
  json objects = json::array();
  for (const auto& o : parsed.scene.objects) objects.push_back(summaryObject(o, name));
  if (!objects.empty()) j["objects"] = objects;
  std::vector<std::string> relations;
  for (const auto& c : parsed.scene.constraints) relations.push_back(summaryConstraint(c, name));
  std::sort(relations.begin(), relations.end());
  if (!relations.empty()) j["relations"] = relations;
  json ops = json::array();
  for (const auto& op : parsed.operations) {
    std::string s = operationName(op.kind);
    for (size_t k = 0; k < op.targets.size(); ++k)
      s += (k ? " + " : " ") + summaryObject(op.targets[k], name);
    if (op.replacement) s += " -> " + summaryObject(*op.replacement, name);
    std::vector<std::string> cs;
    for (const auto& c : op.constraints) cs.push_back(summaryConstraint(c, name));
    std::sort(cs.begin(), cs.end());
    if (!cs.empty()) {
      s += " [";
      for (size_t k = 0; k < cs.size(); ++k) s += (k ? "; " : "") + cs[k];
      s += "]";
    }
    if (!op.direction.empty()) s += " dir=" + op.direction;
    if (!op.direction_reference.empty()) s += " ref=" + name(op.direction_reference);
    if (op.distance_m) s += " dist=" + number(*op.distance_m);
    if (op.kind == OperationKind::Scale) s += " factor=" + number(op.factor);
    ops.push_back(s);
  }
  if (!ops.empty()) j["ops"] = ops;
  json unused = json::array();
  for (const auto& u : parsed.unused) {
    std::string s = u.word;
    if (!u.suggestions.empty()) s += "->" + u.suggestions.front();
    unused.push_back(s);
  }
  if (!unused.empty()) j["unused"] = unused;
  return j.dump();
}

}  // namespace generate
