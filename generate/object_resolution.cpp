// Object resolution: descriptions of a command to instances of the scene (see the header for
// the matching order and the ambiguity rule).
#include "generate/object_resolution.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <set>

#include "generate/relations.h"

namespace generate {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string joinIds(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i)
    out += (i ? (i + 1 == ids.size() ? " or " : ", ") : "") + ids[i];
  return out;
}

// Candidates by category and word: descendants first, then broader instances.
std::vector<int> byCategory(const ObjectSpec& spec, const ResolutionContext& c) {
  const kb::Taxonomy& t = c.kb.taxonomy();
  std::vector<int> out;
  for (size_t i = 0; i < c.scene.objects.size(); ++i) {
    const SceneObject& o = c.scene.objects[i];
    if (categoryAnswers(t, o.category, spec.category) ||
        (!spec.word.empty() && o.label == spec.word)) {
      out.push_back(static_cast<int>(i));
    }
  }
  if (!out.empty()) return out;
  for (size_t i = 0; i < c.scene.objects.size(); ++i) {
    const SceneObject& o = c.scene.objects[i];
    if (t.contains(o.category) && t.contains(spec.category) && t.isA(spec.category, o.category) &&
        o.category != kb::Taxonomy::kRoot) {
      out.push_back(static_cast<int>(i));
    }
  }
  return out;
}

bool hasAttributes(const SceneObject& o, const Attributes& a, const kb::KnowledgeBase& kb) {
  std::vector<std::string> words = o.attributes;
  if (!o.model_id.empty()) {
    if (auto m = kb.model(o.model_id); m && m->has_value()) {
      for (const std::string& w : m->value().colours) words.push_back(w);
      for (const std::string& w : m->value().materials) words.push_back(w);
    }
  }
  if (!a.colour.empty() && !contains(words, a.colour)) return false;
  if (!a.material.empty() && !contains(words, a.material)) return false;
  return true;
}

// How well candidate a stands in `relation` to reference b: holds first, then by degree.
double relationScore(const ResolutionContext& c, Relation relation, int a, int b) {
  const std::string name = relationName(relation);
  std::vector<int> bs;
  if (b >= 0) bs.push_back(b);
  auto holds = relationHolds(c.geometry, name, {a}, bs);
  double score = holds && *holds ? 100.0 : 0.0;
  if (b < 0) return score;
  const kb::OrientedBox& A = c.geometry.objects[a].box;
  const kb::OrientedBox& B = c.geometry.objects[b].box;
  const ViewAxes view = viewAxes(c.geometry.camera);
  const double dx = A.bottom_centre.x - B.bottom_centre.x,
               dy = A.bottom_centre.y - B.bottom_centre.y;
  const double along_right = dx * view.right.x + dy * view.right.y;
  const double along_view = dx * view.forward.x + dy * view.forward.y;
  const double dist = std::hypot(dx, dy);
  switch (relation) {
    case Relation::LeftOf:
      return score - along_right;
    case Relation::RightOf:
      return score + along_right;
    case Relation::InFrontOf:
      return score - along_view;
    case Relation::Behind:
      return score + along_view;
    default:
      return score - dist;
  }
}

// For a singular description among several candidates, the candidate a stated rule picks:
// a view side ("the chair on the left": the one furthest that way in the view), a size ("the
// big lamp", "the bigger lamp": the largest by volume; "small": the smallest), or an
// indefinite one ("a chair", "one of the chairs": the one nearest the viewer). Returns the
// index and how it was chosen, or nullopt when no rule applies.
std::optional<std::pair<int, std::string>> byStatedRule(const ObjectSpec& spec,
                                                        const std::vector<int>& candidates,
                                                        const ResolutionContext& c) {
  const ViewAxes view = viewAxes(c.geometry.camera);
  std::function<double(const SceneObject&)> key;
  std::string how;
  const std::string& r = spec.region;
  if (r == "left" || r == "right" || r == "front" || r == "back") {
    key = [&](const SceneObject& o) {
      const double along_right = o.position_m.x * view.right.x + o.position_m.y * view.right.y;
      const double along_view = o.position_m.x * view.forward.x + o.position_m.y * view.forward.y;
      if (r == "left") return -along_right;
      if (r == "right") return along_right;
      if (r == "back") return along_view;
      return -along_view;
    };
    how = ", the one furthest " + std::string(r == "front" || r == "back" ? "to the " : "") + r +
          " in the view,";
  } else if (spec.attributes.size == "big" || spec.attributes.size == "small") {
    const double sign = spec.attributes.size == "big" ? 1 : -1;
    key = [sign](const SceneObject& o) { return sign * o.size_m.x * o.size_m.y * o.size_m.z; };
    how = std::string(", the ") + (sign > 0 ? "largest" : "smallest") + ",";
  } else if (!spec.definite) {
    const kb::Vec3 eye = c.geometry.camera.position;
    key = [eye](const SceneObject& o) {
      return -std::hypot(o.position_m.x - eye.x, o.position_m.y - eye.y);
    };
    how = ", the one nearest the viewer,";
  } else {
    return std::nullopt;
  }
  // "the second chair from the left": the second furthest that way.
  std::vector<int> ranked = candidates;
  std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) {
    return key(c.scene.objects[a]) > key(c.scene.objects[b]);
  });
  const size_t rank = spec.ordinal > 1 && !how.empty() && how.find("furthest") != std::string::npos
                          ? static_cast<size_t>(spec.ordinal - 1)
                          : 0;
  if (rank >= ranked.size()) return std::nullopt;
  if (rank > 0) how = ", number " + std::to_string(rank + 1) + how.substr(1);
  return std::make_pair(ranked[rank], how);
}

}  // namespace

bool categoryAnswers(const kb::Taxonomy& taxonomy, const std::string& instance_category,
                     const std::string& described) {
  if (instance_category == described) return true;
  return taxonomy.contains(instance_category) && taxonomy.contains(described) &&
         taxonomy.isA(instance_category, described);
}

kb::Result<Resolution> resolveObject(const ObjectSpec& spec,
                                     const std::vector<Constraint>& constraints,
                                     const ParsedText& parsed, const ResolutionContext& context) {
  Resolution result;
  // Phase: bound earlier in the command, or the selection for "it".
  // An object removed by an earlier part ("remove the lamp and move the other lamp") is not
  // meant again: resolve afresh among what is left.
  if (auto b = context.bound.find(spec.id); b != context.bound.end() && !b->second.empty()) {
    for (const std::string& id : b->second)
      if (context.scene.find(id)) result.ids.push_back(id);
    if (!result.ids.empty()) return result;
  }
  if (spec.category.empty()) {
    if (context.selection.empty())
      return kb::fail("nothing is selected for 'it' to mean; name the object");
    result.ids = context.selection;
    return result;
  }
  // Phase: category, then attributes.
  std::vector<int> candidates = byCategory(spec, context);
  const std::string what = spec.word.empty() ? spec.category : spec.word;
  if (candidates.empty()) return kb::fail("there is no " + what + " in the scene");
  if (!spec.attributes.empty()) {
    std::vector<int> matching;
    for (int i : candidates) {
      if (hasAttributes(context.scene.objects[i], spec.attributes, context.kb))
        matching.push_back(i);
    }
    if (matching.empty()) {
      std::vector<std::string> ids;
      for (int i : candidates) ids.push_back(context.scene.objects[i].id);
      std::string wanted =
          spec.attributes.colour.empty() ? spec.attributes.material : spec.attributes.colour;
      return kb::fail("no " + what + " in the scene is " + wanted + " (there is " + joinIds(ids) +
                      ")");
    }
    candidates = matching;
  }
  // Phase: relations that describe it.
  std::vector<std::pair<Relation, std::vector<int>>> relations;
  for (const Constraint& c : constraints) {
    if (c.a != spec.id) continue;
    std::vector<int> refs;
    if (!c.b.empty()) {
      const ObjectSpec* ref = parsed.findObject(c.b);
      if (!ref) continue;
      auto resolved = resolveObject(*ref, {}, parsed, context);
      if (!resolved) {
        // An ambiguous reference still describes: any of its candidates will do.
        ObjectSpec loose = *ref;
        loose.count.at_least = true;
        resolved = resolveObject(loose, {}, parsed, context);
        if (!resolved) return resolved.error();
      }
      for (const std::string& id : resolved->ids) refs.push_back(context.geometry.indexOf(id));
    } else {
      refs.push_back(-1);
    }
    relations.push_back({c.relation, refs});
  }
  // Mass nouns name every instance of their kind ("the furniture").
  static const std::set<std::string> kMass = {"furniture", "tableware",  "cutlery",
                                              "decor",     "decoration", "lighting"};
  const bool plural = spec.count.n > 1 || spec.count.at_least || kMass.count(spec.word) ||
                      kMass.count(spec.category);
  if (!relations.empty()) {
    std::vector<std::pair<double, int>> scored;
    for (int i : candidates) {
      double total = 0;
      for (const auto& [relation, refs] : relations) {
        double best = -1e9;
        for (int b : refs) {
          if (b != i) best = std::max(best, relationScore(context, relation, i, b));
        }
        total += best;
      }
      scored.push_back({total, i});
    }
    std::stable_sort(scored.begin(), scored.end(),
                     [](auto& a, auto& b) { return a.first > b.first; });
    const double all_hold = 100.0 * static_cast<double>(relations.size()) - 50;
    if (plural) {
      for (auto& [s, i] : scored) {
        if (s >= all_hold) result.ids.push_back(context.scene.objects[i].id);
      }
      if (!result.ids.empty()) return result;
    }
    result.ids = {context.scene.objects[scored.front().second].id};
    if (scored.size() > 1) {
      result.note = "took " + result.ids.front() + " as the best match of the description among " +
                    std::to_string(scored.size()) + " " + what + "s";
    }
    if (scored.front().first < all_hold) {
      result.note =
          "no " + what + " is exactly as described; took the closest, " + result.ids.front();
    }
    return result;
  }
  std::vector<std::string> ids;
  for (int i : candidates) ids.push_back(context.scene.objects[i].id);
  if (!plural && ids.size() > 1) {
    if (auto chosen = byStatedRule(spec, candidates, context)) {
      result.ids = {context.scene.objects[chosen->first].id};
      result.note = "took " + result.ids.front() + chosen->second + " among " +
                    std::to_string(ids.size()) + " " + what + "s";
      return result;
    }
  }
  if (plural || ids.size() == 1) {
    result.ids = ids;
    return result;
  }
  std::vector<std::string> selected;
  for (const std::string& id : ids) {
    if (contains(context.selection, id)) selected.push_back(id);
  }
  if (selected.size() == 1) {
    result.ids = selected;
    result.note = "took the selected " + what + ", " + selected.front();
    return result;
  }
  // Every phrasing suggested here is one the editor accepts (a test replays each).
  const std::string a = std::string("aeiou").find(what[0]) != std::string::npos ? "an " : "a ";
  return kb::fail("'the " + what + "' could mean " + joinIds(ids) + "; say which: \"the " + what +
                  " on the left\", \"the " + what + " on the right\", or \"" + a + what +
                  "\" for any one");
}

}  // namespace generate
