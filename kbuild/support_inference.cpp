// Support inference over one corpus scene: for each object with Unknown support, the nearest
// supporting surface under it, else the floor, a wall line or the ceiling (rules in the header).
//
// Scenes are small (tens to a few hundred objects), so candidates are found by the direct
// O(n^2) scan over object pairs and O(n * walls) for the walls; no spatial index.
#include "kbuild/support_inference.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kbuild {

namespace {

constexpr double kMinSupporterHeightM = 0.005;
constexpr double kInsideSlackM = 1e-6;

bool footprintContains(const CorpusObject& object, kb::Vec2 p) {
  const kb::Vec2 local = toObjectFrame(object, p);
  return std::abs(local.x) <= object.size_m.x / 2 + kInsideSlackM &&
         std::abs(local.y) <= object.size_m.y / 2 + kInsideSlackM;
}

double footprintSegmentDistance(const CorpusObject& object, const Segment2& wall) {
  if (footprintContains(object, wall.a) || footprintContains(object, wall.b)) return 0;
  const auto corners = footprintCorners(object);
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    best = std::min(best, segmentDistance({corners[i], corners[(i + 1) % 4]}, wall));
  }
  return best;
}

/// The side of `object` that faces the point `p` (a point of the wall it hangs on).
kb::Side sideFacing(const CorpusObject& object, kb::Vec2 p) {
  const kb::Vec2 local = toObjectFrame(object, p);
  const double rx = std::abs(local.x) / std::max(object.size_m.x / 2, 1e-3);
  const double ry = std::abs(local.y) / std::max(object.size_m.y / 2, 1e-3);
  if (ry >= rx) return local.y >= 0 ? kb::Side::Back : kb::Side::Front;
  return local.x >= 0 ? kb::Side::Right : kb::Side::Left;
}

kb::Vec2 closestPoint(kb::Vec2 p, const Segment2& s) {
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - s.a.x) * dx + (p.y - s.a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return {s.a.x + t * dx, s.a.y + t * dy};
}

double dropHeight(const SupportInferenceOptions& options, const CorpusObject& object, size_t i) {
  if (i >= options.drop_on_top_m.size()) return std::numeric_limits<double>::quiet_NaN();
  const double h = options.drop_on_top_m[i];
  if (!std::isfinite(h) || h <= 0 || h > object.size_m.z)
    return std::numeric_limits<double>::quiet_NaN();
  return h;
}

/// Rule 1: the index of the supporting object, or -1.
int findSupportingObject(const CorpusScene& scene, const SupportInferenceOptions& options,
                         size_t child_index) {
  const CorpusObject& child = scene.objects[child_index];
  const kb::Vec2 centre{child.position_m.x, child.position_m.y};
  int best = -1;
  double best_gap = std::numeric_limits<double>::infinity();
  double best_area = std::numeric_limits<double>::infinity();
  for (size_t j = 0; j < scene.objects.size(); ++j) {
    if (j == child_index) continue;
    const CorpusObject& other = scene.objects[j];
    if (other.size_m.z <= kMinSupporterHeightM) continue;
    if (!(other.position_m.z < child.position_m.z)) continue;
    if (!footprintContains(other, centre)) continue;
    double gap = std::abs(child.position_m.z - (other.position_m.z + other.size_m.z));
    const double drop = dropHeight(options, other, j);
    if (std::isfinite(drop))
      gap = std::min(gap, std::abs(child.position_m.z - (other.position_m.z + drop)));
    if (gap > options.vertical_tolerance_m) continue;
    const double area = other.size_m.x * other.size_m.y;
    if (gap < best_gap - 1e-9 || (gap <= best_gap + 1e-9 && area < best_area)) {
      best = static_cast<int>(j);
      best_gap = gap;
      best_area = area;
    }
  }
  return best;
}

}  // namespace

void inferSupport(CorpusScene& scene, double tolerance_m) {
  SupportInferenceOptions options;
  options.vertical_tolerance_m = tolerance_m;
  options.floor_tolerance_m = tolerance_m;
  options.wall_tolerance_m = std::max(tolerance_m, 0.05);
  inferSupport(scene, options);
}

void inferSupport(CorpusScene& scene, const SupportInferenceOptions& options) {
  // Wall lines: the room outline's edges plus the extra ones.
  std::vector<Segment2> walls = options.extra_walls;
  const kb::Polygon2& room = scene.room_polygon;
  for (size_t i = 0; room.size() >= 2 && i < room.size(); ++i) {
    walls.push_back({room[i], room[(i + 1) % room.size()]});
  }

  // Decide every object against the scene as read, then apply, so the order of the objects
  // does not change the outcome.
  struct Decision {
    SupportKind support = SupportKind::Unknown;
    int parent = -1;
    kb::Side attachment = kb::Side::Bottom;
  };
  std::vector<Decision> decisions(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const CorpusObject& object = scene.objects[i];
    if (object.support != SupportKind::Unknown) continue;
    Decision& d = decisions[i];

    // 1. On another object.
    const int parent = findSupportingObject(scene, options, i);
    if (parent >= 0) {
      d = {SupportKind::Object, parent, kb::Side::Bottom};
      continue;
    }
    // 2. On the floor.
    if (std::abs(object.position_m.z) <= options.floor_tolerance_m) {
      d = {SupportKind::Floor, -1, kb::Side::Bottom};
      continue;
    }
    // 3. Against a wall.
    const Segment2* nearest = nullptr;
    double nearest_distance = std::numeric_limits<double>::infinity();
    for (const Segment2& wall : walls) {
      const double distance = footprintSegmentDistance(object, wall);
      if (distance <= options.wall_tolerance_m && distance < nearest_distance) {
        nearest = &wall;
        nearest_distance = distance;
      }
    }
    if (nearest != nullptr) {
      const kb::Vec2 centre{object.position_m.x, object.position_m.y};
      d = {SupportKind::Wall, -1, sideFacing(object, closestPoint(centre, *nearest))};
      continue;
    }
    // 4. Hanging from the ceiling.
    if (scene.room_height_m > 0 && std::abs(object.position_m.z + object.size_m.z -
                                            scene.room_height_m) <= options.vertical_tolerance_m) {
      d = {SupportKind::Ceiling, -1, kb::Side::Top};
    }
  }

  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const Decision& d = decisions[i];
    if (d.support == SupportKind::Unknown) continue;
    CorpusObject& object = scene.objects[i];
    object.support = d.support;
    object.support_parent = d.parent;
    object.attachment = d.attachment;
    object.support_derived = true;
  }
}

}  // namespace kbuild
