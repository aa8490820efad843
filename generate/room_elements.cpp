// Room elements: a door and a window with models picked by their proportions.
#include "generate/room_elements.h"

#include <algorithm>
#include <map>
#include <mutex>
#include <tuple>

namespace generate {

namespace {

bool isA(const kb::KnowledgeBase& kb, const std::string& category, const char* group) {
  return kb.taxonomy().contains(group) && kb.taxonomy().contains(category) && kb.taxonomy().isA(category, group);
}

/// The models of `category` (and below) whose size fits, exact-category ones first; kept per
/// KB file (a KB is read-only once built).
std::vector<kb::ModelRecord> fitting(const kb::KnowledgeBase& kb, const char* category, double min_w, double max_w,
                                     double min_h, double max_h) {
  static std::mutex mutex;
  static std::map<std::tuple<const kb::KnowledgeBase*, std::string, std::string>, std::vector<kb::ModelRecord>> cache;
  const auto key = std::make_tuple(&kb, kb.path(), std::string(category));
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  std::vector<kb::ModelRecord> out, exact;
  auto models = kb.modelsOfCategory(category);
  if (!models) return out;
  for (kb::ModelRecord& m : *models) {
    const kb::Vec3 s = m.size_m;
    if (s.x < min_w || s.x > max_w || s.z < min_h || s.z > max_h) continue;
    (m.category == category ? exact : out).push_back(std::move(m));
  }
  std::vector<kb::ModelRecord> chosen = exact.empty() ? out : exact;
  std::lock_guard<std::mutex> lock(mutex);
  cache[key] = chosen;
  return chosen;
}

void add(ScenePlan& plan, const kb::ModelRecord& m, PlannedSupport support, std::mt19937_64& rng) {
  (void)rng;
  PlannedObject o;
  o.category = m.category;
  o.word = m.category;
  o.inferred = true;
  o.support = support;
  o.support_stated = true;
  o.model = m;
  o.model_id = m.id;
  o.size_m = m.size_m;
  plan.objects.push_back(std::move(o));
}

}  // namespace

void addRoomElements(ScenePlan& plan, const kb::KnowledgeBase& kb, std::mt19937_64& rng,
                     const RoomElementOptions& options) {
  auto present = [&](const char* group) {
    return std::any_of(plan.objects.begin(), plan.objects.end(),
                       [&](const PlannedObject& o) { return isA(kb, o.category, group); });
  };
  auto pick = [&](std::vector<kb::ModelRecord>& models) -> const kb::ModelRecord& {
    std::sort(models.begin(), models.end(), [](const kb::ModelRecord& a, const kb::ModelRecord& b) { return a.id < b.id; });
    return models[std::uniform_int_distribution<size_t>(0, models.size() - 1)(rng)];
  };
  if (options.door && !present("door")) {
    std::vector<kb::ModelRecord> doors = fitting(kb, "door", 0.7, 1.1, 1.9, 2.3);
    if (!doors.empty()) add(plan, pick(doors), PlannedSupport::Floor, rng);
  }
  if (options.window && !present("window") && plan.scene_type != "bathroom") {
    std::vector<kb::ModelRecord> windows = fitting(kb, "window", 0.6, 1.6, 0.5, 1.5);
    if (!windows.empty()) add(plan, pick(windows), PlannedSupport::Wall, rng);
  }
}

}  // namespace generate
