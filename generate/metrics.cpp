// Gold-case figures. Categories are resolved through the taxonomy once per case, then every
// figure works on instance indices: matching instances per gold object, a greedy count
// assignment, relations over the matching instances (a bipartite matching for "each"), and the
// placed rate over what the parse named.
#include "generate/metrics.h"

#include "generate/english.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>

#include "generate/appearance.h"
#include "generate/relations.h"
#include "kb/priors.h"

namespace generate {

namespace {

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

/// The category an instance is judged by: its model's, or its label's for a stand-in.
const std::string& judgedCategory(const BoxObject& b) {
  return b.stand_in || b.model_category.empty() ? b.category : b.model_category;
}

struct CaseState {
  const GoldCase& gold;
  const Scene& scene;
  const SceneGeometry& g;
  const kb::KnowledgeBase& kb;
  const CategoryMatcher& matcher;
  std::vector<std::vector<int>> matching;  // per gold object
  CaseFigures& f;
};

void recall(CaseState& s) {
  for (size_t k = 0; k < s.gold.objects.size(); ++k) {
    ++s.f.object_recall.total;
    if (!s.matching[k].empty()) {
      ++s.f.object_recall.met;
      continue;
    }
    const GoldObject& go = s.gold.objects[k];
    std::string labelled;
    for (const BoxObject& b : s.g.objects)
      if (s.matcher.matches(b.category, go.category) && !b.stand_in) labelled = b.id + " (" + withIndefiniteArticle(b.model_category) + " model)";
    s.f.failed.push_back("no instance of " + go.name + " (" + go.category + ")" +
                         (labelled.empty() ? "" : "; " + labelled + " is labelled so"));
  }
}

/// The colour or material words an instance shows: its model's analysed words, except that a
/// tint replaces the colour of every opaque material, so a tinted instance shows the colour
/// its tint's RGB is named by (never the word the scene records), and a material tint shows
/// its material when the RGB applied is that material's colour (a colour tint wins the RGB),
/// except glass.
std::vector<std::string> shownWords(const std::string& kind, const kb::ModelRecord& model, const SceneObject& o) {
  const bool tinted = !o.tint_colour.empty() || !o.tint_material.empty();
  if (kind == "color") return tinted ? std::vector<std::string>{colourWordOf(o.tint_rgb)} : model.colours;
  std::vector<std::string> words = model.materials;
  // Glass is seen through, which no tint makes.
  if (tinted && !o.tint_material.empty() && o.tint_material != "glass") {
    if (const auto rgb = materialRgb(o.tint_material)) {
      double d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs((*rgb)[c] - o.tint_rgb[c]));
      if (d < 0.01) words.push_back(o.tint_material);
    }
  }
  return words;
}

/// Why a colour/material/size attribute is not met by instance i, or "" when it is.
std::string attributeMiss(CaseState& s, const std::string& kind, const std::string& value, int i,
                          const std::optional<kb::SizePrior>& size) {
  const BoxObject& b = s.g.objects[static_cast<size_t>(i)];
  if (kind == "size") {
    if (!size || size->n == 0) return "the KB has no size prior";
    const double largest = std::max({b.box.size.x, b.box.size.y, b.box.size.z});
    const bool met = lower(value) == "big" ? largest >= size->p60 : largest <= size->p40;
    return met ? "" : "its largest extent is not at the 60th (big) / 40th (small) percentile";
  }
  if (b.model_id.empty()) return "no model to read colours and materials from";
  kb::Result<std::optional<kb::ModelRecord>> m = s.kb.model(b.model_id);
  if (!m || !*m) return "no model to read colours and materials from";
  static const SceneObject kUntinted;
  const size_t k = static_cast<size_t>(i);  // geometry objects are in the scene's order
  const std::vector<std::string> words = shownWords(kind, **m, k < s.scene.objects.size() ? s.scene.objects[k] : kUntinted);
  const std::string wanted = normalWord(value);
  const bool met = std::any_of(words.begin(), words.end(),
                               [&wanted](const std::string& w) { return normalWord(w) == wanted; });
  return met ? "" : "its model is not " + value;
}

void attributes(CaseState& s) {
  kb::Result<const kb::Priors*> priors = s.kb.priors();
  for (size_t k = 0; k < s.gold.objects.size(); ++k) {
    const GoldObject& go = s.gold.objects[k];
    for (const auto& [kind, value] : go.attributes) {
      ++s.f.attribute_accuracy.total;
      std::optional<kb::SizePrior> size;
      if (kind == "size" && priors && *priors != nullptr) size = (*priors)->size(s.matcher.resolve(go.category));
      std::string why = "no instance";
      for (const int i : s.matching[k]) {
        why = attributeMiss(s, kind, value, i, size);
        if (why.empty()) break;
      }
      if (why.empty()) ++s.f.attribute_accuracy.met;
      else s.f.failed.push_back(go.name + " is not " + value + " (" + why + ")");
    }
  }
}

void counts(CaseState& s) {
  const auto& objects = s.gold.objects;
  std::vector<size_t> order(objects.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) {
    return s.matcher.depth(objects[x].category) > s.matcher.depth(objects[y].category);
  });
  std::vector<char> assigned(s.g.objects.size(), 0);
  for (size_t pos = 0; pos < order.size(); ++pos) {
    const GoldObject& go = objects[order[pos]];
    std::vector<int> free;
    for (const int i : s.matching[order[pos]])
      if (!assigned[static_cast<size_t>(i)]) free.push_back(i);
    bool shared = false;  // a later gold object could use some of these instances
    for (size_t later = pos + 1; later < order.size() && !shared; ++later)
      for (const int i : free)
        if (s.matcher.matches(judgedCategory(s.g.objects[static_cast<size_t>(i)]), objects[order[later]].category))
          shared = true;
    size_t take = free.size();
    if (shared) take = std::min(take, static_cast<size_t>(go.count));
    for (size_t t = 0; t < take; ++t) assigned[static_cast<size_t>(free[t])] = 1;
    ++s.f.count_accuracy.total;
    const size_t want = static_cast<size_t>(go.count);
    if (go.at_least ? take >= want : take == want) ++s.f.count_accuracy.met;
    else s.f.failed.push_back(go.name + ": " + std::to_string(take) + " instance(s), wanted " + countWords(go));
  }
}

/// Every instance of `side` paired with its own partner of `other` by `holds` (Kuhn's
/// augmenting paths; the sets are small).
bool everyOneHasAPartner(const std::vector<int>& side, const std::vector<int>& other,
                         const std::function<bool(int, int)>& holds) {
  if (side.empty()) return false;
  std::vector<int> partner_of(other.size(), -1);
  std::function<bool(size_t, std::vector<char>&)> augment = [&](size_t u, std::vector<char>& seen) {
    for (size_t v = 0; v < other.size(); ++v) {
      if (seen[v] || !holds(side[u], other[v])) continue;
      seen[v] = 1;
      if (partner_of[v] < 0 || augment(static_cast<size_t>(partner_of[v]), seen)) {
        partner_of[v] = static_cast<int>(u);
        return true;
      }
    }
    return false;
  };
  for (size_t u = 0; u < side.size(); ++u) {
    std::vector<char> seen(other.size(), 0);
    if (!augment(u, seen)) return false;
  }
  return true;
}

bool relationMet(CaseState& s, const GoldRelation& r, const std::vector<int>& a, const std::vector<int>& b) {
  const bool unary = isUnaryRelation(r.rel);
  if (!r.each) {
    const std::optional<bool> holds = relationHolds(s.g, r.rel, a, unary ? std::vector<int>{} : b);
    return holds && *holds;
  }
  auto single = [&](int i, int j) {
    const std::optional<bool> h = relationHolds(s.g, r.rel, {i}, unary ? std::vector<int>{} : std::vector<int>{j});
    return h && *h;
  };
  if (unary) return !a.empty() && std::all_of(a.begin(), a.end(), [&](int i) { return single(i, -1); });
  if (r.rel == "around") {  // each b has instances of a around it
    const std::vector<int>& each = r.each_of == "b" ? b : a;
    return !each.empty() && std::all_of(each.begin(), each.end(), [&](int j) {
      const std::optional<bool> h = relationHolds(s.g, r.rel, a, {j});
      return h && *h;
    });
  }
  if (r.each_of == "b") return everyOneHasAPartner(b, a, [&](int j, int i) { return single(i, j); });
  return everyOneHasAPartner(a, b, single);
}

void relations(CaseState& s) {
  auto instancesOf = [&](const std::string& name) -> std::vector<int> {
    for (size_t k = 0; k < s.gold.objects.size(); ++k)
      if (s.gold.objects[k].name == name) return s.matching[k];
    return {};
  };
  for (const GoldRelation& r : s.gold.relations) {
    ++s.f.relation_satisfaction.total;
    if (relationMet(s, r, instancesOf(r.a), instancesOf(r.b))) {
      ++s.f.relation_satisfaction.met;
      continue;
    }
    const std::string who = isUnaryRelation(r.rel) ? r.a : r.a + ", " + r.b;
    s.f.failed.push_back(r.rel + "(" + who + ") does not hold" +
                         (r.each ? " for each " + (r.each_of == "b" ? r.b : r.a) : ""));
  }
}

void absent(CaseState& s) {
  for (const std::string& category : s.gold.absent) {
    ++s.f.absent_accuracy.total;
    std::string left;
    for (const BoxObject& b : s.g.objects)
      if (s.matcher.matches(judgedCategory(b), category) || s.matcher.matches(b.category, category))
        left += (left.empty() ? "" : ", ") + b.id;
    if (left.empty()) ++s.f.absent_accuracy.met;
    else s.f.failed.push_back(category + " should be gone but " + left + " remain(s)");
  }
}

/// Instances the parse named (with counts) that made it into the scene, by label category.
void placed(CaseState& s, const SceneTemplate& parsed, const std::vector<std::string>& categories) {
  std::vector<char> used(categories.size(), 0);
  for (const ObjectSpec& spec : parsed.objects) {
    const int want = std::max(1, spec.count.n);
    int found = 0;
    for (size_t i = 0; i < categories.size() && found < want; ++i) {
      if (used[i] || !s.matcher.matches(categories[i], spec.category)) continue;
      used[i] = 1;
      ++found;
    }
    s.f.placed.total += want;
    s.f.placed.met += found;
    if (found < want)
      s.f.failed.push_back("the text names " + std::to_string(want) + " " + spec.category + ", the scene holds " +
                           std::to_string(found));
  }
}

}  // namespace

kb::Result<CaseFigures> evaluateCase(const GoldCase& gold, const Scene& scene,
                                     const kb::KnowledgeBase& kb, const CaseInputs& inputs) {
  kb::Result<SceneGeometry> geometry = sceneGeometry(scene, &kb);
  if (!geometry) return geometry.error();
  CaseFigures f;
  PlausibilityContext context;
  context.scene = &scene;
  context.kb = &kb;
  context.walkable = inputs.walkable;
  if (inputs.parsed != nullptr) {
    for (const Constraint& c : inputs.parsed->constraints) {
      const ObjectSpec *a = inputs.parsed->find(c.a), *b = inputs.parsed->find(c.b);
      // "a vase on the table" and "toys in the box" both ask for that support.
      if ((c.relation == Relation::On || c.relation == Relation::Inside) && a != nullptr && b != nullptr)
        context.asked_supports.emplace_back(a->category, b->category);
    }
  }
  for (const auto& asked : inputs.commanded_supports) context.asked_supports.push_back(asked);
  f.plausibility = plausibility(*geometry, context);
  f.functional = functionalFigures(*geometry, &kb.taxonomy());
  const CategoryMatcher matcher(kb.taxonomy());
  CaseState s{gold, scene, *geometry, kb, matcher, std::vector<std::vector<int>>(gold.objects.size()), f};
  for (size_t k = 0; k < gold.objects.size(); ++k)
    for (size_t i = 0; i < geometry->objects.size(); ++i)
      if (matcher.matches(judgedCategory(geometry->objects[i]), gold.objects[k].category))
        s.matching[k].push_back(static_cast<int>(i));
  recall(s);
  attributes(s);
  counts(s);
  relations(s);
  absent(s);
  if (inputs.parsed != nullptr) {
    std::vector<std::string> categories;
    if (inputs.generated != nullptr) {
      for (const SceneObject& o : inputs.generated->objects) categories.push_back(o.category);
    } else {
      for (const auto& o : geometry->objects) categories.push_back(o.category);
    }
    placed(s, *inputs.parsed, categories);
  }
  const int commands = static_cast<int>(gold.commands.size());
  if (commands > 0) {
    f.command_rate = {std::min(inputs.commands_applied, commands), commands};
    for (const std::string& why : inputs.command_failures) f.failed.push_back(why);
  }
  return f;
}

CaseFigures noSceneFigures(const GoldCase& gold, const SceneTemplate* parsed, const std::string& why) {
  CaseFigures f;
  f.no_scene = true;
  const int objects = static_cast<int>(gold.objects.size());
  f.object_recall = {0, objects};
  f.count_accuracy = {0, objects};
  f.relation_satisfaction = {0, static_cast<int>(gold.relations.size())};
  int attrs = 0;
  for (const GoldObject& o : gold.objects) attrs += static_cast<int>(o.attributes.size());
  f.attribute_accuracy = {0, attrs};
  f.absent_accuracy = {0, static_cast<int>(gold.absent.size())};
  f.command_rate = {0, static_cast<int>(gold.commands.size())};
  int named = 0;
  if (parsed != nullptr)
    for (const ObjectSpec& spec : parsed->objects) named += std::max(1, spec.count.n);
  else
    for (const GoldObject& o : gold.objects) named += std::max(1, o.count);
  f.placed = {0, std::max(named, 1)};
  f.failed.push_back("no scene: " + why);
  return f;
}

}  // namespace generate
