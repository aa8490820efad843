// Inference from a scene template to a completed plan (instances, scene type, supports,
// implied objects), using the KB's priors with backoff.
#include "generate/inference.h"

#include "generate/english.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>

#include "kb/priors.h"

namespace generate {

namespace {

bool isPlacementSupport(Relation r) { return r == Relation::On || r == Relation::Inside; }

// Parents the support prior gives under this share are odd (a mouse on a keyboard) and are
// never sampled; walls and ceilings need the share the metrics ask of wall pieces.
constexpr double kMinParentShare = 0.01;
constexpr double kMinHangingShare = 0.2;

// A category that can be a support: it has models, and it is a kind of thing rather than an
// inner node of the taxonomy ("computer peripheral" is no object on a desk): either a leaf,
// or some model is of exactly this category. Remembered per KB and category.
bool realCategory(const std::string& category, const kb::KnowledgeBase& kb) {
  static std::mutex mutex;
  static std::map<std::pair<const kb::KnowledgeBase*, std::string>, bool> known;
  std::lock_guard<std::mutex> lock(mutex);
  auto key = std::make_pair(&kb, category);
  if (auto it = known.find(key); it != known.end()) return it->second;
  bool real = false;
  if (kb.taxonomy().contains(category)) {
    auto models = kb.modelsOfCategory(category);
    if (models && !models->empty()) {
      real = kb.taxonomy().children(category).empty();
      for (const kb::ModelRecord& m : *models) real = real || m.category == category;
    }
  }
  return known[key] = real;
}


bool isA(const kb::KnowledgeBase& kb, const std::string& category, const char* group) {
  return kb.taxonomy().contains(group) && kb.taxonomy().isA(category, group);
}

/// Furniture people sit, sleep or eat at is never hung: "a couch on the wall" is against it.
bool neverHung(const kb::KnowledgeBase& kb, const std::string& category) {
  return isA(kb, category, "seating") || isA(kb, category, "bed") || isA(kb, category, "table");
}

/// A room region ("in the corner") puts on the floor what stands there in at least this share
/// of the corpora's observations.
constexpr double kRegionFloorShare = 0.2;

/// Rugs lie on the floor and fireplaces stand on it, whatever the priors' noise says.
bool floorOnly(const kb::KnowledgeBase& kb, const std::string& category) {
  return isA(kb, category, "rug") || isA(kb, category, "fireplace") || isA(kb, category, "door");
}

// The scene type under which the objects are most likely, from P_occ; "unknown" without data.
std::string likeliestSceneType(const std::vector<PlannedObject>& objects,
                               const kb::Priors& priors) {
  std::map<std::string, double> score;
  for (const kb::SceneTypeCount& t : priors.sceneTypes()) {
    if (t.name != "unknown") score[t.name] = 0;
  }
  for (const PlannedObject& o : objects) {
    kb::PriorAnswer by_type = priors.occurrenceByType(o.category);
    for (auto& [type, s] : score) {
      double p = 0;
      for (const auto& item : by_type.items) {
        if (item.name == type) p = item.probability;
      }
      s += std::log(p + 0.02);
    }
  }
  std::string best = "unknown";
  double best_score = -1e300;
  for (const auto& [type, s] : score) {
    if (s > best_score) {
      best_score = s;
      best = type;
    }
  }
  return objects.empty() ? std::string("unknown") : best;
}

// How many more than its lower bound to make of an object counted "some", "a stack of",
// "full of": from how many such children one parent of the stated support category carries
// (a bookcase full of books), else from how many a scene of the type holds, else the default.
int atLeastExtra(const ObjectSpec& spec, const SceneTemplate& scene_template,
                 const kb::Priors* priors, const InferenceOptions& options) {
  const int n = std::max(1, spec.count.n);
  int extra = options.at_least_default_extra;
  if (priors) {
    for (const Constraint& c : scene_template.constraints) {
      if (c.a != spec.id || !isPlacementSupport(c.relation)) continue;
      const ObjectSpec* parent = scene_template.find(c.b);
      if (!parent) continue;
      // Over the parents that carry any: the zeros say how often, not how many.
      const kb::CountPrior children = priors->childCounts(parent->category, spec.category);
      double sum = 0, parents = 0;
      for (const auto& [count, seen] : children.histogram) {
        if (count <= 0) continue;
        sum += static_cast<double>(count) * seen;
        parents += seen;
      }
      if (children.backoff.level <= 1 && parents > 0)
        return std::clamp(static_cast<int>(std::lround(sum / parents)) - n, 0, 8);
    }
    if (!scene_template.scene_type.empty()) {
      kb::CountPrior c = priors->objectCounts(spec.category, scene_template.scene_type);
      if (c.backoff.observations > 0)
        extra = std::max(0, static_cast<int>(std::lround(c.mean)) - n);
    }
  }
  return std::min(extra, 4);
}

// The objects of a room the text names without its contents ("a cozy bedroom"): what at least
// furnish_occurrence of the KB's scenes of the type hold, with their most common count.
void furnish(ScenePlan& plan, const kb::Priors& priors, const InferenceOptions& options) {
  std::string type = plan.scene_type;
  int scenes = 0;
  for (const kb::SceneTypeCount& t : priors.sceneTypes()) {
    if (t.name == type) scenes = t.scenes;
  }
  std::string why;
  if (scenes == 0) {
    // No scene of the type: the nearest kind of room, else the living room, else the type
    // with most scenes.
    static const std::map<std::string, std::string> kNearest = {
        {"conference room", "office"}, {"classroom", "office"}, {"laundry room", "bathroom"}};
    const auto nearest = kNearest.find(type);
    const std::string preferred = nearest != kNearest.end() ? nearest->second : "living room";
    std::optional<kb::SceneTypeCount> fallback;
    for (const kb::SceneTypeCount& t : priors.sceneTypes()) {
      if (t.name == "unknown") continue;
      if (!fallback || t.name == preferred ||
          (fallback->name != preferred && t.scenes > fallback->scenes))
        fallback = t;
    }
    if (!fallback) return;
    why = type == "room" ? "no room type is named, so it is furnished as " + withIndefiniteArticle(fallback->name) + ": "
                         : "the KB has no " + type + " scenes, so it is furnished as " +
                               withIndefiniteArticle(fallback->name) + ": ";
    type = fallback->name;
    scenes = fallback->scenes;
  }
  std::string chosen;
  int added = 0;
  for (const kb::WeightedItem& item : priors.occurrence(type).items) {
    if (item.probability < options.furnish_occurrence || added >= options.furnish_max) break;
    const kb::CountPrior count = priors.objectCounts(item.name, type);
    const int n = count.backoff.level == 0 ? std::clamp(count.most_common, 1, 4) : 1;
    for (int k = 0; k < n; ++k) {
      PlannedObject o;
      o.category = item.name;
      o.word = item.name;
      o.inferred = true;
      plan.objects.push_back(o);
    }
    chosen += (chosen.empty() ? "" : ", ") + (n > 1 ? std::to_string(n) + " " : "") + item.name +
              " (" + std::to_string(static_cast<int>(std::lround(100 * item.probability))) + "%)";
    ++added;
  }
  if (added == 0) return;
  plan.warnings.push_back(
      "the text names " + withIndefiniteArticle(plan.scene_type) + " and nothing in it; " + why + "furnished with " +
      chosen + ": the categories in at least " +
      std::to_string(static_cast<int>(std::lround(100 * options.furnish_occurrence))) +
      "% of the KB's " + std::to_string(scenes) + " " + type +
      " scenes, each with its most common count");
}

class Inferrer {
 public:
  Inferrer(const kb::KnowledgeBase& kb, const kb::Priors* priors, const InferenceOptions& options,
           std::mt19937_64& rng, ScenePlan& plan)
      : kb_(kb), priors_(priors), options_(options), rng_(rng), plan_(plan) {}

  // Gives object i a support parent, adding parents that are missing.
  void inferSupport(int i, int depth) {
    if (plan_.objects[i].support_stated) return;
    // An object placed beside another ("a plant to the right of the sofa", "a lamp behind the
    // monitor") stands on what that one stands on.
    bool beside_hung = false;  // beside a door, window or painting it does not hang beside
    for (const PlannedConstraint& c : plan_.constraints) {
      if (c.a != i || c.b < 0 || !c.stated || !besideRelation(c.relation)) continue;
      if (visiting_.count(c.b)) continue;
      visiting_.insert(i);
      inferSupport(c.b, depth);
      visiting_.erase(i);
      PlannedObject& self = plan_.objects[i];
      const PlannedObject& ref = plan_.objects[c.b];
      // A desk by the window stands on the floor: a wall or ceiling is shared only by things
      // that hang there themselves (a picture next to the window).
      if ((ref.support == PlannedSupport::Wall || ref.support == PlannedSupport::Ceiling) &&
          !hangsFrom(self.category, ref.support == PlannedSupport::Wall ? "wall" : "ceiling")) {
        beside_hung = true;
        continue;
      }
      // A sofa in front of the television on its stand stands where the stand stands: up the
      // reference's support chain to the first support the object fits on.
      int base = c.b;
      for (size_t steps = 0; steps < plan_.objects.size(); ++steps) {
        const PlannedObject& b = plan_.objects[base];
        if (b.support != PlannedSupport::Object || b.parent < 0 ||
            smallerThan(self.category, plan_.objects[b.parent].category))
          break;
        base = b.parent;
      }
      self.support = plan_.objects[base].support;
      self.parent = plan_.objects[base].parent;
      self.support_stated = true;
      return;
    }
    PlannedObject& o = plan_.objects[i];  // after the recursion above: the vector may have grown
    // Beside a door, a window or a painting, and not hanging there itself: on the floor.
    if (beside_hung) {
      o.support = PlannedSupport::Floor;
      o.parent = -1;
      o.support_stated = true;
      return;
    }
    if (!priors_ || !usesSupportPriors(options_.condition) || floorOnly(kb_, o.category)) {
      o.support = PlannedSupport::Floor;
      return;
    }
    kb::PriorAnswer parents = supportParentsOf(o.category);
    // Doors and windows are openings in a wall; a KB that has seen none of them says nothing
    // better than what "objects" stand on.
    if (kb_.taxonomy().contains("opening") && kb_.taxonomy().isA(o.category, "opening") &&
        (parents.items.empty() || parents.backoff.level > 0)) {
      o.support = PlannedSupport::Wall;
      return;
    }
    // A backoff says what the category's relatives rest on. When the corpora saw the category
    // itself a couple of times (two ovens, both on the floor), or the backoff went as far as a
    // top-level group, its own observations say more; with none, a big thing stands.
    if (parents.backoff.level > 0) {
      const kb::PriorAnswer own = priors_->ownSupportParents(o.category);
      const bool too_far = depthOf(parents.backoff.used) <= 1;
      if (own.backoff.observations >= 2 || (too_far && own.backoff.observations >= 1)) {
        parents = own;
      } else if (too_far) {
        auto size = priors_->size(o.category);
        if (size && size->p50 >= 0.6) {
          o.support = PlannedSupport::Floor;
          return;
        }
      }
    }
    if (parents.items.empty()) {
      o.support = PlannedSupport::Floor;
      return;
    }
    // "A plant in the corner", "a rug in the middle of the room": a place on the room's floor,
    // for what the corpora see standing there (over all scene types: plants stand on dining
    // tables in dining rooms, and in its corners).
    if ((o.region == "corner" || o.region == "center") && overallShare(o.category, "floor") >= kRegionFloorShare) {
      o.support = PlannedSupport::Floor;
      return;
    }
    // Weigh each candidate: present categories are preferred, absent ones must be plausible
    // in the scene type and must not be the object's own category or one of its descendants.
    std::vector<double> weights;
    std::vector<std::string> names;
    for (const kb::WeightedItem& item : parents.items) {
      double w = item.probability;
      if (w < kMinParentShare) continue;
      if (item.name == "wall" || item.name == "ceiling") {
        // Only categories the KB sees hanging there often enough are hung.
        if (w < kMinHangingShare) continue;
        if (item.name == "wall" && backShare(o.category) < kMinHangingShare) continue;
        // "speakers next to the tv", "a plant beside the tv": what stands beside it on the floor
        // keeps it within reach, not hung above them.
        if (item.name == "wall" && besideFloorThings(i)) continue;
      }
      if (item.name == "floor" || item.name == "wall" || item.name == "ceiling") {
        names.push_back(item.name);
        weights.push_back(w);
        continue;
      }
      if (item.name == "object" || kb_.taxonomy().isA(item.name, o.category) ||
          kb_.taxonomy().isA(o.category, item.name) || !realCategory(item.name, kb_) ||
          !fitsOn(o.category, item.name) || overallShare(o.category, item.name) < kMinParentShare) {
        continue;
      }
      if (presentInstance(item.name, i) >= 0) {
        w *= 1.5;
      } else if (depth >= options_.max_chain) {
        continue;
      } else if (!plausibleInScene(item.name)) {
        w *= 0.1;
      }
      names.push_back(item.name);
      weights.push_back(w);
    }
    if (names.empty()) {
      o.support = PlannedSupport::Floor;
      return;
    }
    std::discrete_distribution<size_t> pick(weights.begin(), weights.end());
    const std::string chosen = names[pick(rng_)];
    if (chosen == "floor") {
      o.support = PlannedSupport::Floor;
    } else if (chosen == "wall") {
      o.support = PlannedSupport::Wall;
    } else if (chosen == "ceiling") {
      o.support = PlannedSupport::Ceiling;
    } else {
      int parent = presentInstance(chosen, i);
      if (parent < 0) {
        PlannedObject added;
        added.category = chosen;
        added.word = chosen;
        added.inferred = true;
        plan_.objects.push_back(added);
        parent = static_cast<int>(plan_.objects.size()) - 1;
        plan_.warnings.push_back("added " + withIndefiniteArticle(chosen) + " to support the " +
                                 plan_.objects[i].category);
        inferSupport(parent, depth + 1);
      }
      PlannedObject& child = plan_.objects[i];  // the vector may have grown
      child.support = PlannedSupport::Object;
      child.parent = parent;
    }
  }

  // Support parents of a category, from its own scene type's observations unless those back off
  // further up the taxonomy than the observations of all scene types do (153 windows on walls
  // outweigh "objects in offices" standing on desks).
  kb::PriorAnswer supportParentsOf(const std::string& category) const {
    kb::PriorAnswer typed = priors_->supportParents(category, plan_.scene_type);
    kb::PriorAnswer any = priors_->supportParents(category);
    if (typed.items.empty()) return any;
    if (!any.items.empty() && typed.backoff.level > any.backoff.level) return any;
    return typed;
  }

  // P_support(parent | child) over all scene types, counting parents related to `parent` in
  // the taxonomy either way: a parent common in one scene type's few observations but odd
  // over all of them (a chair on an area rug) is not drawn.
  double overallShare(const std::string& child, const std::string& parent) const {
    const kb::Taxonomy& t = kb_.taxonomy();
    double sum = 0;
    for (const kb::WeightedItem& item : priors_->supportParents(child).items) {
      const bool related = item.name == parent || (t.contains(item.name) && t.contains(parent) &&
                                                   (t.isA(parent, item.name) || t.isA(item.name, parent)));
      if (related) sum += item.probability;
    }
    return sum;
  }

  // Whether the text puts something that is not hung beside object i (next to, left or right of it).
  bool besideFloorThings(int i) const {
    for (const PlannedConstraint& c : plan_.constraints) {
      if (c.b != i || c.a < 0 || !c.stated) continue;
      if (c.relation != Relation::NextTo && c.relation != Relation::LeftOf && c.relation != Relation::RightOf)
        continue;
      const PlannedSupport s = plan_.objects[static_cast<size_t>(c.a)].support;
      if (s != PlannedSupport::Wall && s != PlannedSupport::Ceiling) return true;
    }
    return false;
  }

  // Whether this category is seen on the wall (or ceiling) in at least a fifth of its observations.
  bool hangsFrom(const std::string& category, const std::string& where) const {
    if (!priors_) return false;
    for (const kb::WeightedItem& item : supportParentsOf(category).items) {
      if (item.name == where) return item.probability >= 0.2;
    }
    return false;
  }

  // An instance of a category (or one below it) other than `except`, not supported by it.
  int presentInstance(const std::string& category, int except) const {
    for (size_t j = 0; j < plan_.objects.size(); ++j) {
      if (static_cast<int>(j) == except) continue;
      if (plan_.objects[j].parent == except) continue;
      if (kb_.taxonomy().isA(plan_.objects[j].category, category)) return static_cast<int>(j);
    }
    return -1;
  }

  // Depth below the root (1 for the top-level groups).
  int depthOf(const std::string& category) const {
    return static_cast<int>(kb_.taxonomy().lineage(category).size()) - 1;
  }

  // The child fits its parent: a typical child's footprint is not larger than a typical
  // parent's (no sink on a pan), from the mean extents of their size priors.
  // A typical child's footprint well inside a typical parent's (a cup on a table, not a coffee
  // table on a tv stand), for sharing a neighbour's support.
  bool smallerThan(const std::string& child, const std::string& parent) const {
    if (!priors_) return true;
    auto c = priors_->size(child), p = priors_->size(parent);
    if (!c || !p) return true;
    const double c_long = std::max(c->width_m, c->depth_m), c_short = std::min(c->width_m, c->depth_m);
    const double p_long = std::max(p->width_m, p->depth_m), p_short = std::min(p->width_m, p->depth_m);
    return c_long <= 0.8 * p_long && c_short <= 0.8 * p_short;
  }

  bool fitsOn(const std::string& child, const std::string& parent) const {
    if (!priors_) return true;
    auto c = priors_->size(child), p = priors_->size(parent);
    if (!c || !p) return true;
    const double c_long = std::max(c->width_m, c->depth_m), c_short = std::min(c->width_m, c->depth_m);
    const double p_long = std::max(p->width_m, p->depth_m), p_short = std::min(p->width_m, p->depth_m);
    return c_long <= 1.25 * p_long && c_short <= 1.25 * p_short;
  }

  // P_surf_att(back | category): how often the category touches its support with its back.
  double backShare(const std::string& category) const {
    if (!priors_) return 1;
    for (const kb::WeightedItem& item : priors_->attachmentSides(category).items) {
      if (item.name == "back") return item.probability;
    }
    return 0;
  }

  bool plausibleInScene(const std::string& category) const {
    if (!priors_) return true;
    for (const auto& item : priors_->occurrenceByType(category).items) {
      if (item.name == plan_.scene_type && item.probability > 0.05) return true;
    }
    return false;
  }

 private:
  static bool besideRelation(Relation r) {
    return r == Relation::LeftOf || r == Relation::RightOf || r == Relation::NextTo ||
           r == Relation::InFrontOf || r == Relation::Behind || r == Relation::Near;
  }

  std::set<int> visiting_;
  const kb::KnowledgeBase& kb_;
  const kb::Priors* priors_;
  const InferenceOptions& options_;
  std::mt19937_64& rng_;
  ScenePlan& plan_;
};

}  // namespace

kb::Result<ScenePlan> inferPlan(const SceneTemplate& scene_template, const kb::KnowledgeBase& kb,
                                const InferenceOptions& options, std::mt19937_64& rng) {
  ScenePlan plan;
  const kb::Priors* priors = nullptr;
  if (auto loaded = kb.priors(); loaded && !loaded.value()->empty())
    priors = loaded.value();
  else if (!loaded)
    return loaded.error();

  // Phase: instances.
  std::map<std::string, std::vector<int>> instances;  // spec id -> plan indices
  // Distributive objects ("each with a monitor") last: their count follows the instances of
  // the object they are distributed over.
  std::vector<const ObjectSpec*> order;
  for (const ObjectSpec& spec : scene_template.objects) {
    if (spec.each_of.empty() || !scene_template.find(spec.each_of)) order.push_back(&spec);
  }
  for (const ObjectSpec& spec : scene_template.objects) {
    if (!spec.each_of.empty() && scene_template.find(spec.each_of)) order.push_back(&spec);
  }
  for (const ObjectSpec* spec_pointer : order) {
    const ObjectSpec& spec = *spec_pointer;
    int n = std::max(1, spec.count.n);
    if (!spec.each_of.empty() && instances.count(spec.each_of)) {
      const ObjectSpec* over = scene_template.find(spec.each_of);
      const int per = std::max(1, spec.count.n / std::max(1, over->count.n));
      n = per * static_cast<int>(instances[spec.each_of].size());
    } else if (spec.count.at_least) {
      n += atLeastExtra(spec, scene_template, priors, options);
    }
    for (int k = 0; k < n; ++k) {
      PlannedObject o;
      o.spec_id = spec.id;
      o.category = spec.category;
      o.word = spec.word;
      o.attributes = spec.attributes;
      o.region = spec.region;
      instances[spec.id].push_back(static_cast<int>(plan.objects.size()));
      plan.objects.push_back(o);
    }
  }

  // Phase: scene type.
  plan.scene_type = scene_template.scene_type;
  if (plan.scene_type.empty()) {
    plan.scene_type = priors ? likeliestSceneType(plan.objects, *priors) : "unknown";
    plan.scene_type_inferred = true;
  }

  // "a nightstand on each side of the bed": left_of and right_of of one group to one object
  // are shared out, the first instance left, the next right, and so on, each next to it.
  std::set<std::pair<std::string, std::string>> left, both_sides;
  for (const Constraint& c : scene_template.constraints)
    if (c.relation == Relation::LeftOf) left.insert({c.a, c.b});
  for (const Constraint& c : scene_template.constraints)
    if (c.relation == Relation::RightOf && left.count({c.a, c.b})) both_sides.insert({c.a, c.b});
  // Phase: stated constraints. Support relations set parents; the rest become constraints.
  for (const Constraint& c : scene_template.constraints) {
    auto a = instances.find(c.a);
    if (a == instances.end()) continue;
    auto b = instances.find(c.b);
    if (c.relation == Relation::OnWall || c.relation == Relation::AgainstWall) {
      for (int i : a->second) {
        const std::string& category = plan.objects[i].category;
        const bool hung = c.relation == Relation::OnWall && !floorOnly(kb, category) && !neverHung(kb, category);
        if (hung) {
          plan.objects[i].support = PlannedSupport::Wall;
          plan.objects[i].support_stated = true;
        }
        plan.constraints.push_back({hung || c.relation == Relation::AgainstWall ? c.relation : Relation::AgainstWall, i, -1, true, {}});
      }
      continue;
    }
    if (b == instances.end() || b->second.empty()) continue;
    const std::vector<int>& bs = b->second;
    if (isPlacementSupport(c.relation)) {
      // Several children share the first parent; several parents take children in turn.
      for (size_t k = 0; k < a->second.size(); ++k) {
        PlannedObject& child = plan.objects[a->second[k]];
        if (child.support_stated) continue;
        child.support = PlannedSupport::Object;
        child.parent = bs[k % bs.size()];
        child.support_stated = true;
        plan.constraints.push_back({c.relation, a->second[k], child.parent, true, {}});
      }
      continue;
    }
    // "two desks, each with a monitor": instance k of a goes with instance k / per of b.
    const ObjectSpec* spec_a = scene_template.find(c.a);
    const bool each = spec_a && spec_a->each_of == c.b && bs.size() > 1;
    const size_t per = each ? std::max<size_t>(1, a->second.size() / bs.size()) : a->second.size();
    const auto partner = [&](size_t k) {
      return each ? bs[std::min(bs.size() - 1, k / per)] : bs.front();
    };
    if (c.relation == Relation::Around) {
      for (size_t k = 0; k < a->second.size(); k += per) {
        std::vector<int> members(a->second.begin() + k,
                                 a->second.begin() + std::min(a->second.size(), k + per));
        plan.constraints.push_back(
            PlannedConstraint{c.relation, members.front(), partner(k), true, members});
      }
      for (int i : a->second) {
        plan.objects[i].support = PlannedSupport::Floor;
        plan.objects[i].support_stated = true;
      }
      continue;
    }
    if (c.relation == Relation::Under) {
      for (int i : a->second) {
        plan.objects[i].support = PlannedSupport::Floor;
        plan.objects[i].support_stated = true;
      }
    }
    const bool shared_out = a->second.size() > 1 && both_sides.count({c.a, c.b}) &&
                            (c.relation == Relation::LeftOf || c.relation == Relation::RightOf);
    for (size_t k = 0; k < a->second.size(); ++k) {
      if (shared_out && (k % 2 == 0) != (c.relation == Relation::LeftOf)) continue;
      plan.constraints.push_back({c.relation, a->second[k], partner(k), true, {}});
      // A side of a thing is beside it, not anywhere on that half of the room.
      if (shared_out) plan.constraints.push_back({Relation::NextTo, a->second[k], partner(k), true, {}});
    }
  }

  // Phase: what usually comes between a stated child and parent ("a table with a cake": the
  // cake is on a plate on the table). Inserted when the child's likeliest direct parent is
  // another category that itself usually rests on the stated parent.
  if (priors && usesSupportPriors(options.condition)) {
    const size_t stated_count = plan.objects.size();
    std::map<std::pair<int, std::string>, int> inserted;  // (parent, category) -> new index
    for (size_t i = 0; i < stated_count; ++i) {
      if (!plan.objects[i].support_stated || plan.objects[i].support != PlannedSupport::Object)
        continue;
      const int parent = plan.objects[i].parent;
      const std::string parent_category = plan.objects[parent].category;
      kb::PriorAnswer direct = priors->supportParents(plan.objects[i].category);
      if (direct.items.empty() || direct.backoff.level > 0) continue;
      const kb::WeightedItem& top = direct.items.front();
      if (top.probability < 0.5 || top.name == "floor" || top.name == "wall" || top.name == "ceiling") continue;
      if (!realCategory(top.name, kb)) continue;  // never an inner taxonomy node or a category without models
      if (auto c = priors->size(plan.objects[i].category), m = priors->size(top.name); c && m &&
          std::max(c->width_m, c->depth_m) > 1.25 * std::max(m->width_m, m->depth_m)) {
        continue;  // the child must fit on what is put under it
      }
      if (kb.taxonomy().isA(parent_category, top.name) || kb.taxonomy().isA(top.name, parent_category)) continue;
      double via = 0;
      for (const auto& item : priors->supportParents(top.name).items) {
        if (kb.taxonomy().isA(parent_category, item.name)) via += item.probability;
      }
      if (via < 0.2) continue;
      auto key = std::make_pair(parent, top.name);
      auto found = inserted.find(key);
      int middle;
      if (found != inserted.end()) {
        middle = found->second;
      } else {
        PlannedObject added;
        added.category = top.name;
        added.word = top.name;
        added.inferred = true;
        added.support = PlannedSupport::Object;
        added.parent = parent;
        added.support_stated = true;
        plan.objects.push_back(added);
        middle = static_cast<int>(plan.objects.size()) - 1;
        inserted[key] = middle;
        plan.warnings.push_back(
            "added " + withIndefiniteArticle(top.name) + " under the " + plan.objects[i].category + " (" +
            std::to_string(static_cast<int>(std::lround(100 * top.probability))) +
            "% of them rest on one)");
      }
      plan.objects[i].parent = middle;
    }
  }

  // Phase: a room type alone is furnished.
  if (scene_template.objects.empty() && priors) furnish(plan, *priors, options);

  // Phase: supports the text leaves out, adding parents where needed.
  Inferrer inferrer(kb, priors, options, rng, plan);
  const size_t stated = plan.objects.size();
  for (size_t i = 0; i < stated; ++i) inferrer.inferSupport(static_cast<int>(i), 0);

  // Phase: objects the scene type implies.
  if (infersObjects(options.condition) && priors && plan.scene_type != "unknown") {
    int added = 0;
    for (const kb::WeightedItem& item : priors->occurrence(plan.scene_type).items) {
      if (item.probability < options.implied_occurrence || added >= 6) break;
      bool present = false;
      for (const PlannedObject& o : plan.objects) {
        present = present || kb.taxonomy().isA(o.category, item.name) ||
                  kb.taxonomy().isA(item.name, o.category);
      }
      if (present) continue;
      kb::CountPrior count = priors->objectCounts(item.name, plan.scene_type);
      int n = std::clamp(count.most_common, 1, 4);
      for (int k = 0; k < n; ++k) {
        PlannedObject o;
        o.category = item.name;
        o.word = item.name;
        o.inferred = true;
        plan.objects.push_back(o);
        inferrer.inferSupport(static_cast<int>(plan.objects.size()) - 1, 0);
      }
      plan.warnings.push_back("added " + std::to_string(n) + " " + item.name + " (common in a " +
                              plan.scene_type + ")");
      ++added;
    }
  }
  return plan;
}

}  // namespace generate
