// Plausibility rates and gold-case figures. The rates are box tests (separating axes on shrunk
// footprints plus z ranges); the gold figures resolve categories through the taxonomy once per
// case and then work on instance indices, so a case costs a few thousand predicate calls at
// most.
#include "generate/metrics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>

#include "generate/relations.h"
#include "kb/priors.h"

namespace generate {

namespace {

using Tol = PlausibilityTolerances;
using Json = nlohmann::json;

kb::Polygon2 footprintPolygon(const kb::OrientedBox& b) {
  const auto corners = b.footprint();
  return kb::Polygon2(corners.begin(), corners.end());
}

bool supportedBySomething(const SceneGeometry& g, size_t i) {
  const BoxObject& a = g.objects[i];
  const double bottom = a.box.bottom();
  if (std::abs(bottom) <= Tol::kSupportGap) return true;  // floor
  if (a.support_parent == "wall" && againstWallIndex(a.box, a.has_front, g.room) >= 0) return true;
  if (a.support_parent == "ceiling" &&
      std::abs(a.box.top() - g.room_height_m) <= Tol::kSupportGap) {
    return true;
  }
  const kb::Vec2 centre{a.box.bottom_centre.x, a.box.bottom_centre.y};
  for (size_t j = 0; j < g.objects.size(); ++j) {
    if (j == i) continue;
    const BoxObject& b = g.objects[j];
    if (!b.box.footprintContains(centre)) continue;
    if (std::abs(bottom - b.box.top()) <= Tol::kSupportGap) return true;
    for (const SupportLevel& s : b.surfaces) {
      if (std::abs(bottom - s.z_m) <= Tol::kSupportGap) return true;
    }
  }
  return false;
}

bool leavesRoom(const SceneGeometry& g, const BoxObject& a) {
  if (a.box.bottom() < -Tol::kRoomSlack || a.box.top() > g.room_height_m + Tol::kRoomSlack) {
    return true;
  }
  if (g.room.size() < 3) return false;
  for (const kb::Vec2& corner : a.box.footprint()) {
    if (!polygonContains(g.room, corner) &&
        polygonBoundaryDistance(g.room, corner) > Tol::kRoomSlack) {
      return true;
    }
  }
  return false;
}

/// The outline an instance should stay within, or nullopt when it has none (wall, ceiling).
std::optional<kb::Polygon2> supportOutline(const SceneGeometry& g, const BoxObject& a) {
  if (a.support_parent == "floor") {
    if (g.room.size() < 3) return std::nullopt;
    return g.room;
  }
  if (a.parent_index < 0) return std::nullopt;
  const BoxObject& p = g.objects[static_cast<size_t>(a.parent_index)];
  if (a.support_surface >= 0 && a.support_surface < static_cast<int>(p.surfaces.size()) &&
      p.surfaces[static_cast<size_t>(a.support_surface)].polygon.size() >= 3) {
    return p.surfaces[static_cast<size_t>(a.support_surface)].polygon;
  }
  for (const SupportLevel& s : p.surfaces) {
    if (std::abs(s.z_m - a.box.bottom()) <= RelationTolerances::kRest && s.polygon.size() >= 3) {
      return s.polygon;
    }
  }
  return footprintPolygon(p.box);
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// Colour and material words in one spelling.
std::string normalWord(const std::string& word) {
  std::string w = lower(word);
  if (w == "gray") return "grey";
  if (w == "wooden") return "wood";
  if (w == "metallic" || w == "metal") return "metal";
  if (w == "leathern") return "leather";
  return w;
}

class CategoryMatcher {
 public:
  explicit CategoryMatcher(const kb::Taxonomy& taxonomy) : taxonomy_(taxonomy) {}

  std::string resolve(const std::string& name) const {
    std::optional<std::string> r = taxonomy_.resolve(lower(name));
    return r ? *r : lower(name);
  }
  bool matches(const std::string& instance, const std::string& gold) const {
    const std::string i = resolve(instance), c = resolve(gold);
    if (i == c) return true;
    return taxonomy_.contains(i) && taxonomy_.contains(c) && taxonomy_.isA(i, c);
  }
  size_t depth(const std::string& gold) const {
    const std::string c = resolve(gold);
    return taxonomy_.contains(c) ? taxonomy_.lineage(c).size() : 1;
  }

 private:
  const kb::Taxonomy& taxonomy_;
};

std::string countWords(const GoldObject& g) {
  return (g.at_least ? "at least " : "exactly ") + std::to_string(g.count);
}

}  // namespace

bool boxesCollide(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  auto shrink = [](kb::OrientedBox x) {
    const double d = 2 * Tol::kPenetration;
    x.size = {std::max(x.size.x - d, 1e-6), std::max(x.size.y - d, 1e-6),
              std::max(x.size.z - d, 1e-6)};
    x.bottom_centre.z += Tol::kPenetration;
    return x;
  };
  const kb::OrientedBox sa = shrink(a), sb = shrink(b);
  if (sa.bottom() >= sb.top() || sb.bottom() >= sa.top()) return false;
  return kb::footprintGap(sa, sb) <= 0;
}

double footprintShareOutside(const kb::OrientedBox& a, const kb::Polygon2& support) {
  constexpr int kGrid = 10;
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  int outside = 0;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double x = ((i + 0.5) / kGrid - 0.5) * a.size.x;
      const double y = ((j + 0.5) / kGrid - 0.5) * a.size.y;
      const kb::Vec2 p{a.bottom_centre.x + c * x - s * y, a.bottom_centre.y + s * x + c * y};
      if (!polygonContains(support, p)) ++outside;
    }
  }
  return static_cast<double>(outside) / (kGrid * kGrid);
}

bool fitsBeneath(const kb::OrientedBox& a, const kb::OrientedBox& b, double lowest_raised_m) {
  return a.top() <= b.bottom() + lowest_raised_m - 0.03;
}

std::optional<double> lowestRaisedSurface(const BoxObject& b) {
  std::optional<double> lowest;
  for (const SupportLevel& s : b.surfaces) {
    double h = s.z_m - b.box.bottom();
    if (h > 0.3 && (!lowest || h < *lowest)) lowest = h;
  }
  return lowest;
}

Plausibility plausibility(const SceneGeometry& g) {
  Plausibility p;
  const size_t n = g.objects.size();
  std::vector<char> colliding(n, 0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const int a = static_cast<int>(i), b = static_cast<int>(j);
      if (g.supportedBy(a, b) || g.supportedBy(b, a)) continue;
      const BoxObject &oa = g.objects[i], &ob = g.objects[j];
      if (!boxesCollide(oa.box, ob.box)) continue;
      auto under_b = lowestRaisedSurface(ob), under_a = lowestRaisedSurface(oa);
      if (under_b && fitsBeneath(oa.box, ob.box, *under_b)) continue;
      if (under_a && fitsBeneath(ob.box, oa.box, *under_a)) continue;
      colliding[i] = colliding[j] = 1;
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const BoxObject& a = g.objects[i];
    p.collision.total = p.unsupported.total = p.out_of_room.total = static_cast<int>(n);
    if (colliding[i]) {
      ++p.collision.met;
      p.colliding_ids.push_back(a.id);
    }
    const bool supported = supportedBySomething(g, i);
    if (!supported) {
      ++p.unsupported.met;
      p.unsupported_ids.push_back(a.id);
    }
    if (leavesRoom(g, a)) {
      ++p.out_of_room.met;
      p.out_of_room_ids.push_back(a.id);
    }
    if (supported) {
      std::optional<kb::Polygon2> outline = supportOutline(g, a);
      if (outline) {
        ++p.overhang.total;
        if (footprintShareOutside(a.box, *outline) > Tol::kOverhangShare) {
          ++p.overhang.met;
          p.overhanging_ids.push_back(a.id);
        }
      }
    }
  }
  return p;
}

kb::Result<GoldCase> parseGoldCase(std::string_view line, const std::string& where) {
  Json j;
  try {
    j = Json::parse(line.begin(), line.end());
  } catch (const Json::parse_error& e) {
    return kb::fail(where + ": malformed JSON at byte " + std::to_string(e.byte));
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
    cases.push_back(std::move(*c));
  }
  return cases;
}

kb::Result<CaseFigures> evaluateCase(const GoldCase& gold, const Scene& scene,
                                     const kb::KnowledgeBase& kb) {
  kb::Result<SceneGeometry> geometry = sceneGeometry(scene, &kb);
  if (!geometry) return geometry.error();
  const SceneGeometry& g = *geometry;
  CaseFigures f;
  f.plausibility = plausibility(g);
  const CategoryMatcher matcher(kb.taxonomy());
  const size_t n = scene.objects.size();

  // Matching instances of every gold object.
  std::vector<std::vector<int>> matching(gold.objects.size());
  for (size_t k = 0; k < gold.objects.size(); ++k) {
    for (size_t i = 0; i < n; ++i) {
      if (matcher.matches(scene.objects[i].category, gold.objects[k].category)) {
        matching[k].push_back(static_cast<int>(i));
      }
    }
  }

  // Object recall.
  for (size_t k = 0; k < gold.objects.size(); ++k) {
    ++f.object_recall.total;
    if (!matching[k].empty()) {
      ++f.object_recall.met;
    } else {
      f.failed.push_back("no instance of " + gold.objects[k].name + " (" +
                         gold.objects[k].category + ")");
    }
  }

  // Model records, read once per id, for attributes.
  std::map<std::string, std::optional<kb::ModelRecord>> records;
  auto record = [&](int i) -> kb::Result<const kb::ModelRecord*> {
    const std::string& id = scene.objects[static_cast<size_t>(i)].model_id;
    if (id.empty()) return static_cast<const kb::ModelRecord*>(nullptr);
    auto it = records.find(id);
    if (it == records.end()) {
      kb::Result<std::optional<kb::ModelRecord>> r = kb.model(id);
      if (!r) return r.error();
      it = records.emplace(id, std::move(*r)).first;
    }
    return it->second ? &*it->second : nullptr;
  };
  kb::Result<const kb::Priors*> priors = kb.priors();

  // Attributes: met by at least one matching instance.
  for (size_t k = 0; k < gold.objects.size(); ++k) {
    const GoldObject& go = gold.objects[k];
    for (const auto& [kind, value] : go.attributes) {
      ++f.attribute_accuracy.total;
      bool met = false;
      std::string why = "no instance";
      std::optional<kb::SizePrior> size;
      if (kind == "size" && priors && *priors != nullptr) {
        size = (*priors)->size(matcher.resolve(go.category));
        if (!size || size->n == 0) why = "the KB has no size prior of " + go.category;
      }
      for (const int i : matching[k]) {
        if (kind == "size") {
          if (!size || size->n == 0) break;
          const kb::Vec3 s = scene.objects[static_cast<size_t>(i)].size_m;
          const double largest = std::max({s.x, s.y, s.z});
          met = lower(value) == "big" ? largest >= size->p60 : largest <= size->p40;
          if (!met) why = "its largest extent is not at the 60th (big) / 40th (small) percentile";
        } else {
          kb::Result<const kb::ModelRecord*> m = record(i);
          if (!m) return m.error();
          if (*m == nullptr) {
            why = "no model to read colours and materials from";
            continue;
          }
          const std::vector<std::string>& words = kind == "color" ? (*m)->colours : (*m)->materials;
          const std::string wanted = normalWord(value);
          met = std::any_of(words.begin(), words.end(),
                            [&wanted](const std::string& w) { return normalWord(w) == wanted; });
          if (!met) why = "its model is not " + value;
        }
        if (met) break;
      }
      if (met) {
        ++f.attribute_accuracy.met;
      } else {
        f.failed.push_back(go.name + " is not " + value + " (" + why + ")");
      }
    }
  }

  // Counts: greedy assignment, most specific gold category first.
  std::vector<size_t> order(gold.objects.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    return matcher.depth(gold.objects[x].category) > matcher.depth(gold.objects[y].category);
  });
  std::vector<char> assigned(n, 0);
  for (size_t pos = 0; pos < order.size(); ++pos) {
    const size_t k = order[pos];
    const GoldObject& go = gold.objects[k];
    std::vector<int> free;
    for (const int i : matching[k])
      if (!assigned[static_cast<size_t>(i)]) free.push_back(i);
    bool shared = false;  // a later gold object could use some of these instances
    for (size_t later = pos + 1; later < order.size() && !shared; ++later) {
      for (const int i : free) {
        if (matcher.matches(scene.objects[static_cast<size_t>(i)].category,
                            gold.objects[order[later]].category)) {
          shared = true;
          break;
        }
      }
    }
    size_t take = free.size();
    if (shared) take = std::min(take, static_cast<size_t>(go.count));
    for (size_t t = 0; t < take; ++t) assigned[static_cast<size_t>(free[t])] = 1;
    ++f.count_accuracy.total;
    const bool ok =
        go.at_least ? take >= static_cast<size_t>(go.count) : take == static_cast<size_t>(go.count);
    if (ok) {
      ++f.count_accuracy.met;
    } else {
      f.failed.push_back(go.name + ": " + std::to_string(take) + " instance(s), wanted " +
                         countWords(go));
    }
  }

  // Relations over matching instances.
  auto instancesOf = [&](const std::string& name) -> std::vector<int> {
    for (size_t k = 0; k < gold.objects.size(); ++k)
      if (gold.objects[k].name == name) return matching[k];
    return {};
  };
  for (const GoldRelation& r : gold.relations) {
    ++f.relation_satisfaction.total;
    const std::vector<int> a = instancesOf(r.a);
    const std::vector<int> b = isUnaryRelation(r.rel) ? std::vector<int>{} : instancesOf(r.b);
    const std::optional<bool> holds = relationHolds(g, r.rel, a, b);
    if (holds && *holds) {
      ++f.relation_satisfaction.met;
    } else {
      f.failed.push_back(r.rel + "(" + r.a + (isUnaryRelation(r.rel) ? "" : ", " + r.b) +
                         ") does not hold");
    }
  }

  // Absent categories.
  for (const std::string& category : gold.absent) {
    ++f.absent_accuracy.total;
    std::vector<std::string> left;
    for (const SceneObject& o : scene.objects)
      if (matcher.matches(o.category, category)) left.push_back(o.id);
    if (left.empty()) {
      ++f.absent_accuracy.met;
    } else {
      std::string ids;
      for (const std::string& id : left) ids += (ids.empty() ? "" : ", ") + id;
      f.failed.push_back(category + " should be gone but " + ids + " remain(s)");
    }
  }
  return f;
}

}  // namespace generate
