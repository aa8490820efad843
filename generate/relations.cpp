// Relation predicates: each one a direct transcription of its row in metrics.md, on footprints
// (kb::OrientedBox) and z ranges. The only scene-level work is the chain of on (a depth-first
// search over "rests directly on", bounded by the number of objects) and the walls.
#include "generate/relations.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace generate {

namespace {

using Tol = RelationTolerances;

using kb::kPi;
constexpr double kTouch = 0.01;  // "overlap or touch" of vertical ranges

double degToCos(double deg) { return std::cos(deg * kPi / 180); }

kb::Vec2 centre2(const kb::OrientedBox& b) { return {b.bottom_centre.x, b.bottom_centre.y}; }

kb::Vec2 sub(kb::Vec2 a, kb::Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double dot2(kb::Vec2 a, kb::Vec2 b) { return a.x * b.x + a.y * b.y; }
double len2(kb::Vec2 a) { return std::hypot(a.x, a.y); }

/// Cosine of the angle between two floor vectors; -2 when one is zero.
double cosBetween(kb::Vec2 a, kb::Vec2 b) {
  const double la = len2(a), lb = len2(b);
  if (la < 1e-9 || lb < 1e-9) return -2;
  return dot2(a, b) / (la * lb);
}

bool verticalOverlap(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  return a.bottom() <= b.top() + kTouch && b.bottom() <= a.top() + kTouch;
}

}  // namespace

ViewAxes viewAxes(const Camera& camera) {
  ViewAxes axes;
  kb::Vec2 f{camera.target.x - camera.position.x, camera.target.y - camera.position.y};
  const double l = len2(f);
  if (l < 1e-9) return axes;  // looking straight down: keep +Y forward
  f = {f.x / l, f.y / l};
  axes.forward = f;
  axes.right = {f.y, -f.x};
  return axes;
}

bool restsOnBox(const kb::OrientedBox& a, const kb::OrientedBox& b,
                const std::vector<SupportLevel>& b_surfaces) {
  if (!b.footprintContains(centre2(a))) return false;
  if (std::abs(a.bottom() - b.top()) <= Tol::kRest) return true;
  for (const SupportLevel& s : b_surfaces) {
    if (std::abs(a.bottom() - s.z_m) <= Tol::kRest) return true;
  }
  return false;
}

bool underBox(const kb::OrientedBox& a, const kb::OrientedBox& b,
              const std::vector<SupportLevel>& b_surfaces) {
  if (!b.footprintContains(centre2(a))) return false;
  double limit = b.top();
  for (const SupportLevel& s : b_surfaces) {
    if (s.z_m > a.bottom() + Tol::kRest) limit = std::min(limit, s.z_m);
  }
  return a.top() <= limit + Tol::kUnderSlack;
}

bool aboveBox(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  if (a.bottom() < b.top() - Tol::kAboveSlack) return false;
  const kb::Vec3 local = b.toLocal(a.bottom_centre);
  const double grow = 1 + Tol::kAboveGrow;
  return std::abs(local.x) <= grow * b.size.x / 2 && std::abs(local.y) <= grow * b.size.y / 2;
}

bool insideBox(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  const kb::Vec3 local = b.toLocal(boxCentre(a));
  return std::abs(local.x) <= b.size.x / 2 && std::abs(local.y) <= b.size.y / 2 && local.z >= 0 &&
         local.z <= b.size.z;
}

bool nextToBox(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  return kb::footprintGap(a, b) <= Tol::kNextTo && verticalOverlap(a, b);
}

bool nearBox(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  return kb::footprintGap(a, b) <= Tol::kNear;
}

bool leftOfBox(const kb::OrientedBox& a, const kb::OrientedBox& b, const ViewAxes& view) {
  const kb::Vec2 d = sub(centre2(a), centre2(b));
  const double side = dot2(d, view.right), depth = dot2(d, view.forward);
  return side < 0 && -side >= std::abs(depth) && kb::footprintGap(a, b) <= Tol::kDirectional;
}

bool rightOfBox(const kb::OrientedBox& a, const kb::OrientedBox& b, const ViewAxes& view) {
  const kb::Vec2 d = sub(centre2(a), centre2(b));
  const double side = dot2(d, view.right), depth = dot2(d, view.forward);
  return side > 0 && side >= std::abs(depth) && kb::footprintGap(a, b) <= Tol::kDirectional;
}

namespace {

/// in_front_of (sign = +1) or behind (sign = -1).
bool frontBack(const kb::OrientedBox& a, const kb::OrientedBox& b, bool b_has_front,
               const ViewAxes& view, double sign) {
  if (kb::footprintGap(a, b) > Tol::kDirectional) return false;
  const kb::Vec2 d = sub(centre2(a), centre2(b));
  if (b_has_front) {
    const kb::Vec2 f = frontDirection(b);
    return cosBetween(d, {sign * f.x, sign * f.y}) >= degToCos(Tol::kFrontAngleDeg);
  }
  // View-centric: nearer to the camera (negative along forward) for in_front_of.
  const double depth = -sign * dot2(d, view.forward), side = std::abs(dot2(d, view.right));
  return depth > side;
}

}  // namespace

bool inFrontOfBox(const kb::OrientedBox& a, const kb::OrientedBox& b, bool b_has_front,
                  const ViewAxes& view) {
  return frontBack(a, b, b_has_front, view, +1);
}

bool behindBox(const kb::OrientedBox& a, const kb::OrientedBox& b, bool b_has_front,
               const ViewAxes& view) {
  return frontBack(a, b, b_has_front, view, -1);
}

bool facingBox(const kb::OrientedBox& a, bool a_has_front, const kb::OrientedBox& b) {
  if (!a_has_front) return false;
  return cosBetween(sub(centre2(b), centre2(a)), frontDirection(a)) >=
         degToCos(Tol::kFacingAngleDeg);
}

bool aroundBoxes(const std::vector<kb::OrientedBox>& a, const kb::OrientedBox& b) {
  std::vector<double> angles;
  for (const kb::OrientedBox& x : a) {
    if (!nextToBox(x, b)) continue;
    const kb::Vec2 d = sub(centre2(x), centre2(b));
    if (len2(d) < 1e-9) continue;
    angles.push_back(std::atan2(d.y, d.x));
  }
  if (angles.size() < 2) return false;

  // Two: opposite within 45 degrees.
  if (angles.size() == 2) {
    return std::abs(kb::wrapAngle(angles[1] - angles[0])) >= kPi - Tol::kFrontAngleDeg * kPi / 180;
  }
  // Three or more: they surround B, every gap between consecutive directions below 180
  // degrees (no fallback to a pair: six chairs bunched on two sides are not around).
  std::sort(angles.begin(), angles.end());
  double largest = angles.front() + 2 * kPi - angles.back();
  for (size_t i = 1; i < angles.size(); ++i) largest = std::max(largest, angles[i] - angles[i - 1]);
  return largest < kPi;
}

int againstWallIndex(const kb::OrientedBox& a, bool a_has_front, const kb::Polygon2& room) {
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  // Side faces as (outward normal in the world, half extent along it): back, front, right, left.
  struct Face {
    kb::Vec2 normal;
    double half;
  };
  std::vector<Face> faces = {{{-s, c}, a.size.y / 2}};
  if (!a_has_front) {
    faces.push_back({{s, -c}, a.size.y / 2});
    faces.push_back({{c, s}, a.size.x / 2});
    faces.push_back({{-c, -s}, a.size.x / 2});
  }
  const double parallel = degToCos(Tol::kWallAngleDeg);
  const size_t n = room.size();
  for (const Face& face : faces) {
    const kb::Vec2 centre{a.bottom_centre.x + face.normal.x * face.half,
                          a.bottom_centre.y + face.normal.y * face.half};
    for (size_t i = 0; i < n; ++i) {
      const kb::Vec2 p = room[i], q = room[(i + 1) % n];
      const kb::Vec2 e = sub(q, p);
      const double length = len2(e);
      if (length < 1e-9) continue;
      const kb::Vec2 dir{e.x / length, e.y / length};
      const kb::Vec2 outward{dir.y, -dir.x};
      if (dot2(face.normal, outward) < parallel) continue;
      const double distance = dot2(sub(centre, p), outward);
      const double along = dot2(sub(centre, p), dir);
      if (std::abs(distance) <= Tol::kWallDistance && along >= -Tol::kWallDistance &&
          along <= length + Tol::kWallDistance) {
        return static_cast<int>(i);
      }
    }
  }
  return -1;
}

bool onRelation(const SceneGeometry& g, int a, int b) {
  if (a < 0 || b < 0 || a == b) return false;
  const size_t n = g.objects.size();
  auto direct = [&](int x, int y) {
    return restsOnBox(g.objects[static_cast<size_t>(x)].box, g.objects[static_cast<size_t>(y)].box,
                      g.objects[static_cast<size_t>(y)].surfaces);
  };
  // Depth-first from A through the objects it rests on.
  std::vector<char> seen(n, 0);
  std::function<bool(int)> reach = [&](int x) {
    if (direct(x, b)) return true;
    seen[static_cast<size_t>(x)] = 1;
    for (size_t c = 0; c < n; ++c) {
      const int ci = static_cast<int>(c);
      if (seen[c] || ci == b || ci == x) continue;
      if (direct(x, ci) && reach(ci)) return true;
    }
    return false;
  };
  return reach(a);
}

bool underRelation(const SceneGeometry& g, int a, int b) {
  if (a < 0 || b < 0 || a == b) return false;
  const BoxObject& A = g.objects[static_cast<size_t>(a)];
  const BoxObject& B = g.objects[static_cast<size_t>(b)];
  return underBox(A.box, B.box, B.surfaces) && !onRelation(g, a, b);
}

bool againstWall(const SceneGeometry& g, int a) {
  const BoxObject& A = g.objects[static_cast<size_t>(a)];
  return againstWallIndex(A.box, A.has_front, g.room) >= 0;
}

bool onWall(const SceneGeometry& g, int a) {
  const BoxObject& A = g.objects[static_cast<size_t>(a)];
  if (A.box.bottom() <= Tol::kOnWallMinBottom) return false;
  return A.support_parent == "wall" || againstWall(g, a);
}

bool isUnaryRelation(const std::string& relation) {
  return relation == "against_wall" || relation == "on_wall";
}

std::optional<bool> relationHolds(const SceneGeometry& g, const std::string& relation,
                                  const std::vector<int>& a, const std::vector<int>& b) {
  const ViewAxes view = viewAxes(g.camera);
  auto box = [&](int i) -> const kb::OrientedBox& { return g.objects[static_cast<size_t>(i)].box; };
  auto obj = [&](int i) -> const BoxObject& { return g.objects[static_cast<size_t>(i)]; };

  // Unary relations.
  if (relation == "against_wall" || relation == "on_wall") {
    for (const int i : a) {
      if (relation == "against_wall" ? againstWall(g, i) : onWall(g, i)) return true;
    }
    return false;
  }
  if (relation == "around") {
    for (const int j : b) {
      std::vector<kb::OrientedBox> boxes;
      for (const int i : a)
        if (i != j) boxes.push_back(box(i));
      if (aroundBoxes(boxes, box(j))) return true;
    }
    return false;
  }

  // Binary relations: some pair.
  std::function<bool(int, int)> test;
  if (relation == "on") {
    test = [&](int i, int j) { return onRelation(g, i, j); };
  } else if (relation == "under") {
    test = [&](int i, int j) { return underRelation(g, i, j); };
  } else if (relation == "above") {
    test = [&](int i, int j) { return aboveBox(box(i), box(j)); };
  } else if (relation == "inside") {
    test = [&](int i, int j) { return insideBox(box(i), box(j)); };
  } else if (relation == "next_to") {
    test = [&](int i, int j) { return nextToBox(box(i), box(j)); };
  } else if (relation == "near") {
    test = [&](int i, int j) { return nearBox(box(i), box(j)); };
  } else if (relation == "left_of") {
    test = [&](int i, int j) { return leftOfBox(box(i), box(j), view); };
  } else if (relation == "right_of") {
    test = [&](int i, int j) { return rightOfBox(box(i), box(j), view); };
  } else if (relation == "in_front_of") {
    test = [&](int i, int j) { return inFrontOfBox(box(i), box(j), obj(j).has_front, view); };
  } else if (relation == "behind") {
    test = [&](int i, int j) { return behindBox(box(i), box(j), obj(j).has_front, view); };
  } else if (relation == "facing") {
    test = [&](int i, int j) { return facingBox(box(i), obj(i).has_front, box(j)); };
  } else {
    return std::nullopt;
  }
  for (const int i : a) {
    for (const int j : b) {
      if (i != j && test(i, j)) return true;
    }
  }
  return false;
}

}  // namespace generate
