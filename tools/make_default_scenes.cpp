// make_default_scenes: writes the embedded default corpus, data/scenes/*.json, in the project's
// scene format (schema/scene.schema.json, docs/scene_format.md).
//
// Each scene is laid out by hand-written rules of where people put things (a desk against a
// wall with a chair in front of it facing it, a monitor at the back of the desk and the
// keyboard in front of it, chairs around a dining table facing it, a TV on a stand across from
// the sofa, pictures on walls...), with sizes, counts, optional objects and room shapes drawn
// from a seeded random generator so that the mined statistics are not degenerate. Every
// placement is checked before it is kept: inside the room, clear of doors and windows, no
// overlap with any other object except its own support parent, children wholly on their
// parent's surface and under the next shelf. A scene whose required pieces do not fit is
// drawn again with the next seed. The random numbers are computed here from std::mt19937_64
// (the standard fixes its output; it does not fix the distributions), so the same program
// writes the same files everywhere.
//
// It writes every file through kb::writeScene, the one scene writer, and tests containment with
// kb/polygon.h. Build and run (a development tool, not installed):
//   cmake --build build --target make_default_scenes
//   rm data/scenes/*.json && build/bin/make_default_scenes data/scenes
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/polygon.h"
#include "kb/scene_json.h"

namespace {

using kb::kPi;

// ---------------------------------------------------------------------------------------------
// Random numbers.

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform in [lo, hi], rounded to centimetres (sizes are written to the centimetre).
  double cm(double lo, double hi) { return std::round(uniform(lo, hi) * 100) / 100; }
  /// Uniform integer in [lo, hi].
  int integer(int lo, int hi) {
    return std::min(hi, lo + static_cast<int>(uniform() * (hi - lo + 1)));
  }
  bool chance(double p) { return uniform() < p; }
  template <typename T>
  const T& pick(const std::vector<T>& values) {
    return values[integer(0, static_cast<int>(values.size()) - 1)];
  }
  double sign() { return chance(0.5) ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
};

// ---------------------------------------------------------------------------------------------
// Plane geometry.

struct V2 {
  double x = 0, y = 0;
};
V2 operator+(V2 a, V2 b) { return {a.x + b.x, a.y + b.y}; }
V2 operator-(V2 a, V2 b) { return {a.x - b.x, a.y - b.y}; }
V2 operator*(V2 a, double s) { return {a.x * s, a.y * s}; }
double dot(V2 a, V2 b) { return a.x * b.x + a.y * b.y; }
double cross(V2 a, V2 b) { return a.x * b.y - a.y * b.x; }
double norm(V2 a) { return std::hypot(a.x, a.y); }
/// Counter-clockwise rotation by `yaw` radians.
V2 rotate(V2 v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}
double wrapAngle(double a) {
  while (a <= -kPi) a += 2 * kPi;
  while (a > kPi) a -= 2 * kPi;
  return a;
}
/// The yaw that turns the canonical front (-Y) towards `direction`.
double yawFacing(V2 direction) { return std::atan2(direction.x, -direction.y); }
/// The world direction of an object's front for a yaw.
V2 frontOf(double yaw) { return {std::sin(yaw), -std::cos(yaw)}; }

/// An oriented rectangle as four corners, counter-clockwise.
struct Rect {
  V2 c[4];
};

Rect rectOf(V2 centre, double yaw, double w, double d) {
  Rect r;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) r.c[i] = centre + rotate({sx[i] * w / 2, sy[i] * d / 2}, yaw);
  return r;
}

/// Separating-axis test; rectangles that only touch do not overlap.
bool overlap(const Rect& a, const Rect& b) {
  for (const Rect* r : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const V2 e = r->c[(i + 1) % 4] - r->c[i];
      const V2 axis{-e.y, e.x};
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (int k = 0; k < 4; ++k) {
        amin = std::min(amin, dot(a.c[k], axis)), amax = std::max(amax, dot(a.c[k], axis));
        bmin = std::min(bmin, dot(b.c[k], axis)), bmax = std::max(bmax, dot(b.c[k], axis));
      }
      if (amax <= bmin || bmax <= amin) return false;
    }
  }
  return true;
}

/// p inside the convex counter-clockwise rectangle r, or on its boundary within `tolerance`.
bool insideRect(V2 p, const Rect& r, double tolerance) {
  for (int i = 0; i < 4; ++i) {
    const V2 e = r.c[(i + 1) % 4] - r.c[i];
    if (cross(e, p - r.c[i]) / norm(e) < -tolerance) return false;
  }
  return true;
}

/// p inside the polygon or within `tolerance` of its boundary (kb::contains).
bool insidePolygon(V2 p, const std::vector<V2>& polygon, double tolerance) {
  kb::Polygon2 outline;
  outline.reserve(polygon.size());
  for (const V2& v : polygon) outline.push_back({v.x, v.y});
  return kb::contains(outline, {p.x, p.y}, tolerance);
}

// ---------------------------------------------------------------------------------------------
// Rooms.

struct Edge {
  V2 a, b, dir, normal;  ///< normal points into the room
  double length = 0;
};

struct Room {
  std::string name;
  std::vector<V2> polygon;  ///< counter-clockwise
  double height_m = 2.6;
  std::vector<Edge> edges;
  V2 min, max;
};

Room makeRoom(std::string name, std::vector<V2> polygon, double height_m) {
  Room room{std::move(name), std::move(polygon), height_m, {}, {1e300, 1e300}, {-1e300, -1e300}};
  for (size_t i = 0; i < room.polygon.size(); ++i) {
    Edge e;
    e.a = room.polygon[i];
    e.b = room.polygon[(i + 1) % room.polygon.size()];
    e.length = norm(e.b - e.a);
    e.dir = (e.b - e.a) * (1 / e.length);
    e.normal = {-e.dir.y, e.dir.x};
    room.edges.push_back(e);
    room.min = {std::min(room.min.x, e.a.x), std::min(room.min.y, e.a.y)};
    room.max = {std::max(room.max.x, e.a.x), std::max(room.max.y, e.a.y)};
  }
  return room;
}

/// A w x d rectangle from `origin`, counter-clockwise.
std::vector<V2> rectangle(V2 origin, double w, double d) {
  return {origin, origin + V2{w, 0}, origin + V2{w, d}, origin + V2{0, d}};
}

/// A w x d rectangle without an nw x nd notch at its far right (or far left) corner.
std::vector<V2> lShape(V2 o, double w, double d, double nw, double nd, bool right) {
  if (right) {
    return {o,           o + V2{w, 0}, o + V2{w, d - nd}, o + V2{w - nw, d - nd}, o + V2{w - nw, d},
            o + V2{0, d}};
  }
  return {o, o + V2{w, 0}, o + V2{w, d}, o + V2{nw, d}, o + V2{nw, d - nd}, o + V2{0, d - nd}};
}

/// A room of the given size range; sometimes L-shaped, sometimes away from the origin.
Room drawRoom(Rng& rng, const std::string& name, double w_lo, double w_hi, double d_lo, double d_hi,
              double l_shape_chance) {
  const double w = rng.cm(w_lo, w_hi), d = rng.cm(d_lo, d_hi);
  const double height = rng.pick(std::vector<double>{2.4, 2.5, 2.5, 2.6, 2.6, 2.7, 2.8});
  V2 origin{0, 0};
  if (rng.chance(0.35)) origin = {rng.cm(-4, 4), rng.cm(-4, 4)};
  if (rng.chance(l_shape_chance)) {
    const double nw = rng.cm(0.25 * w, 0.4 * w), nd = rng.cm(0.25 * d, 0.4 * d);
    return makeRoom(name, lShape(origin, w, d, nw, nd, rng.chance(0.5)), height);
  }
  return makeRoom(name, rectangle(origin, w, d), height);
}

// ---------------------------------------------------------------------------------------------
// Objects.

/// What an object is and how big, before it is placed.
struct Item {
  std::string category, label;
  std::vector<std::string> attributes;
  double w = 0, d = 0, h = 0;    ///< extent along its own X, Y, Z [m]
  std::vector<double> surfaces;  ///< heights of its support surfaces above its bottom, lowest first
  bool has_front = true;
  double inset_x = 0.01, inset_back = 0.01, inset_front = 0.01;  ///< keep children this far in
};

Item item(std::string category, double w, double d, double h) {
  Item it;
  it.category = std::move(category);
  it.w = w, it.d = d, it.h = h;
  it.surfaces = {h};
  return it;
}
Item roundItem(std::string category, double diameter, double h) {
  Item it = item(std::move(category), diameter, diameter, h);
  it.has_front = false;
  return it;
}
Item& withLabel(Item& it, std::string label) {
  it.label = std::move(label);
  return it;
}

struct Placed {
  Item item;
  std::string id;
  V2 pos;
  double z = 0, yaw = 0;
  std::string support = "floor";  ///< floor, wall, ceiling or object
  int parent = -1, surface = -1, wall = -1;
  int edge = -1;     ///< for floor objects against a wall: the edge
  double along = 0;  ///< and the distance of the centre along it from its start
};

/// A region kept free: in front of a door, in front of a window.
struct Zone {
  Rect rect;
  double z0 = 0, z1 = 0;
};

class Builder {
 public:
  Builder(Room room_in, Rng& rng_in) : rng(rng_in), room(std::move(room_in)) {}

  Rng& rng;
  Room room;
  std::vector<Placed> objects;
  std::vector<Zone> zones;
  std::vector<int> door_edges;
  std::vector<int> window_edges;

  const Placed& at(int i) const { return objects[i]; }
  size_t size() const { return objects.size(); }
  void truncate(size_t n) { objects.resize(n); }

  Rect footprint(const Placed& p, double shrink = 0) const {
    return rectOf(p.pos, p.yaw, std::max(0.0, p.item.w - 2 * shrink),
                  std::max(0.0, p.item.d - 2 * shrink));
  }

  bool isAncestor(int ancestor, const Placed& p) const {
    for (int at = p.parent; at >= 0; at = objects[at].parent) {
      if (at == ancestor) return true;
    }
    return false;
  }

  /// All the checks a placement must pass.
  bool fits(const Placed& p) const {
    const double z0 = p.z, z1 = p.z + p.item.h;
    if (z1 > room.height_m + 1e-9) return false;
    if (p.support != "ceiling" && z1 > room.height_m - 0.05) return false;
    const Rect f = footprint(p);
    if (p.support == "object") {
      const Placed& q = objects[p.parent];
      const Item& qi = q.item;
      // Wholly on the parent's surface, away from its edges.
      const double iw = qi.w - 2 * qi.inset_x, id = qi.d - qi.inset_back - qi.inset_front;
      if (iw <= 0 || id <= 0) return false;
      const V2 centre = q.pos + rotate({0, (qi.inset_front - qi.inset_back) / 2}, q.yaw);
      const Rect inner = rectOf(centre, q.yaw, iw, id);
      for (const V2& corner : f.c) {
        if (!insideRect(corner, inner, 1e-9)) return false;
      }
      // Under the next shelf, or under the parent's top for an interior surface.
      const double level = qi.surfaces[p.surface];
      if (level < qi.h - 1e-6) {
        double limit = qi.h;
        if (p.surface + 1 < static_cast<int>(qi.surfaces.size())) {
          limit = std::min(limit, qi.surfaces[p.surface + 1] - 0.02);
        }
        if (z1 > q.z + limit + 1e-9) return false;
      }
    } else {
      for (const V2& corner : f.c) {
        if (!insidePolygon(corner, room.polygon, 1e-6)) return false;
      }
      const Rect shrunk = footprint(p, 0.001);
      for (const V2& vertex : room.polygon) {
        if (insideRect(vertex, shrunk, -1e-9)) return false;
      }
      for (const Zone& zone : zones) {
        if (z1 > zone.z0 && z0 < zone.z1 && overlap(footprint(p, 0.002), zone.rect)) return false;
      }
    }
    const Rect mine = footprint(p, 0.002);
    for (int i = 0; i < static_cast<int>(objects.size()); ++i) {
      const Placed& o = objects[i];
      if (isAncestor(i, p)) continue;
      if (z1 > o.z + 0.002 && o.z + o.item.h > z0 + 0.002 && overlap(mine, footprint(o, 0.002))) {
        return false;
      }
    }
    return true;
  }

  /// True when a box standing on the floor from `z0` up would fit: space kept for people (behind
  /// a chair, in front of a washbasin). Starting above 0 lets it pass over rugs and mats.
  bool isFree(V2 pos, double yaw, double w, double d, double z0, double h) const {
    Placed p;
    p.item = item("free space", w, d, h);
    p.pos = pos;
    p.yaw = yaw;
    p.z = z0;
    return fits(p);
  }

  int add(Placed p) {
    if (!fits(p)) return -1;
    objects.push_back(std::move(p));
    return static_cast<int>(objects.size()) - 1;
  }

  // Floor objects.

  /// With its back to wall `edge`, `gap` from it, its centre `along` from the edge's start.
  int atWall(const Item& it, int edge, double along, double gap = 0.01) {
    const Edge& e = room.edges[edge];
    Placed p;
    p.item = it;
    p.pos = e.a + e.dir * along + e.normal * (gap + it.d / 2);
    p.yaw = yawFacing(e.normal);
    p.edge = edge;
    p.along = along;
    return add(p);
  }

  /// Against a random wall accepted by `accept` (any when empty).
  int atWallRandom(const Item& it, std::function<bool(int)> accept = {}, double gap = 0.01,
                   int tries = 80) {
    std::vector<int> edges;
    for (int i = 0; i < static_cast<int>(room.edges.size()); ++i) {
      if (room.edges[i].length >= it.w + 0.04 && (!accept || accept(i))) edges.push_back(i);
    }
    if (edges.empty()) return -1;
    for (int t = 0; t < tries; ++t) {
      const int edge = pickEdge(edges);
      const double length = room.edges[edge].length;
      double along = rng.uniform(it.w / 2 + 0.02, length - it.w / 2 - 0.02);
      if (rng.chance(0.3)) along = rng.chance(0.5) ? it.w / 2 + 0.02 : length - it.w / 2 - 0.02;
      if (const int i = atWall(it, edge, along, gap); i >= 0) return i;
    }
    return -1;
  }

  /// In a corner of the room: against a wall at one of its ends.
  int inCorner(const Item& it, int tries = 40) {
    for (int t = 0; t < tries; ++t) {
      const int edge = rng.integer(0, static_cast<int>(room.edges.size()) - 1);
      const double length = room.edges[edge].length;
      if (length < it.w + 0.1) continue;
      const double along = rng.chance(0.5) ? it.w / 2 + 0.03 : length - it.w / 2 - 0.03;
      if (const int i = atWall(it, edge, along, 0.03); i >= 0) return i;
    }
    return -1;
  }

  /// Beside floor object `ref` against the same wall, on its right (side > 0) or left.
  int besideAtWall(int ref, const Item& it, double side, double gap) {
    const Placed& r = objects[ref];
    if (r.edge < 0) return -1;
    // Along the edge, the object's own +X points backwards (its front faces into the room).
    const double along = r.along - side * (r.item.w / 2 + gap + it.w / 2);
    return atWall(it, r.edge, along, 0.01);
  }

  int onFloor(const Item& it, V2 pos, double yaw) {
    Placed p;
    p.item = it;
    p.pos = pos;
    p.yaw = wrapAngle(yaw);
    return add(p);
  }

  /// On the floor at `local` in the frame of `ref`, turned `local_yaw` from it.
  int nearObject(int ref, const Item& it, V2 local, double local_yaw) {
    const Placed& r = objects[ref];
    return onFloor(it, r.pos + rotate(local, r.yaw), r.yaw + local_yaw);
  }

  /// On surface `surface` of object `parent`, at `local` in its frame, turned `local_yaw`.
  /// The child's support level is the parent's: a rug's children are floor-level pieces.
  int on(int parent, int surface, const Item& it, V2 local, double local_yaw) {
    const Placed& q = objects[parent];
    if (surface < 0 || surface >= static_cast<int>(q.item.surfaces.size())) return -1;
    Placed p;
    p.item = it;
    p.support = "object";
    p.parent = parent;
    p.surface = surface;
    p.pos = q.pos + rotate(local, q.yaw);
    p.z = q.z + q.item.surfaces[surface];
    p.yaw = wrapAngle(q.yaw + local_yaw);
    return add(p);
  }

  /// On a random free spot of a surface of `parent`.
  /// `spread` < 1 keeps it nearer the middle.
  int onRandom(int parent, int surface, const Item& it, double local_yaw, int tries = 40,
               double spread = 1.0) {
    const Item& q = objects[parent].item;
    const double c = std::abs(std::cos(local_yaw)), s = std::abs(std::sin(local_yaw));
    const double hw = (c * it.w + s * it.d) / 2, hd = (s * it.w + c * it.d) / 2;
    const double x0 = -q.w / 2 + q.inset_x + hw, x1 = q.w / 2 - q.inset_x - hw;
    const double y0 = -q.d / 2 + q.inset_front + hd, y1 = q.d / 2 - q.inset_back - hd;
    if (x0 > x1 || y0 > y1) return -1;
    const double xm = (x0 + x1) / 2, ym = (y0 + y1) / 2;
    for (int t = 0; t < tries; ++t) {
      const V2 local{xm + spread * rng.uniform(x0 - xm, x1 - xm),
                     ym + spread * rng.uniform(y0 - ym, y1 - ym)};
      if (const int i = on(parent, surface, it, local, local_yaw); i >= 0) return i;
    }
    return -1;
  }

  /// On the top (last) surface of `parent` at a random free spot.
  int onTop(int parent, const Item& it, double local_yaw = 0, int tries = 40) {
    return onRandom(parent, static_cast<int>(objects[parent].item.surfaces.size()) - 1, it,
                    local_yaw, tries);
  }

  // Wall and ceiling objects.

  int onWall(const Item& it, int edge, double along, double bottom) {
    const Edge& e = room.edges[edge];
    if (along < it.w / 2 || along > e.length - it.w / 2) return -1;
    Placed p;
    p.item = it;
    p.support = "wall";
    p.wall = edge;
    p.pos = e.a + e.dir * along + e.normal * (it.d / 2);
    p.z = bottom;
    p.yaw = yawFacing(e.normal);
    p.along = along;
    return add(p);
  }

  int onWallRandom(const Item& it, double bottom_lo, double bottom_hi, int tries = 60) {
    for (int t = 0; t < tries; ++t) {
      const int edge = rng.integer(0, static_cast<int>(room.edges.size()) - 1);
      const double length = room.edges[edge].length;
      if (length < it.w + 0.3) continue;
      const double along = rng.uniform(it.w / 2 + 0.15, length - it.w / 2 - 0.15);
      if (const int i = onWall(it, edge, along, rng.cm(bottom_lo, bottom_hi)); i >= 0) return i;
    }
    return -1;
  }

  /// On the wall above floor object `ref` (which stands against a wall), `gap` above its top.
  int onWallAbove(int ref, const Item& it, double offset, double gap) {
    const Placed& r = objects[ref];
    if (r.edge < 0) return -1;
    return onWall(it, r.edge, r.along + offset, r.z + r.item.h + gap);
  }

  int onCeiling(const Item& it, V2 pos, double yaw) {
    Placed p;
    p.item = it;
    p.support = "ceiling";
    p.pos = pos;
    p.z = room.height_m - it.h;
    p.yaw = wrapAngle(yaw);
    return add(p);
  }

  // Zones.

  /// A door on a random wall: keeps a square in front of it free up to 2.1 m.
  bool addDoor(double width, double depth) {
    for (int t = 0; t < 40; ++t) {
      const int edge = rng.integer(0, static_cast<int>(room.edges.size()) - 1);
      const Edge& e = room.edges[edge];
      if (e.length < width + 0.2) continue;
      const double along = rng.chance(0.6)
                               ? width / 2 + 0.1
                               : rng.uniform(width / 2 + 0.1, e.length - width / 2 - 0.1);
      zones.push_back(
          {rectOf(e.a + e.dir * along + e.normal * (depth / 2), yawFacing(e.normal), width, depth),
           0, 2.1});
      door_edges.push_back(edge);
      return true;
    }
    return false;
  }

  /// A window on a wall without a door: nothing tall in front of it, nothing hung over it.
  void addWindow(double width, double sill, double top, int edge = -1) {
    for (int t = 0; t < 40; ++t) {
      const int e_index =
          edge >= 0 ? edge : rng.integer(0, static_cast<int>(room.edges.size()) - 1);
      const Edge& e = room.edges[e_index];
      if (e.length < width + 0.4) continue;
      if (edge < 0 && std::count(door_edges.begin(), door_edges.end(), e_index)) continue;
      const double along = rng.uniform(width / 2 + 0.2, e.length - width / 2 - 0.2);
      zones.push_back(
          {rectOf(e.a + e.dir * along + e.normal * 0.05, yawFacing(e.normal), width, 0.1), sill,
           top});
      window_edges.push_back(e_index);
      return;
    }
  }

  bool hasWindow(int edge) const {
    return std::count(window_edges.begin(), window_edges.end(), edge) > 0;
  }

  /// The edge facing `edge` across the room whose span covers the point `p` best, or -1.
  int oppositeEdge(int edge, V2 p) const {
    const Edge& e = room.edges[edge];
    int best = -1;
    double best_distance = 1e300;
    for (int i = 0; i < static_cast<int>(room.edges.size()); ++i) {
      const Edge& o = room.edges[i];
      if (dot(o.normal, e.normal) > -0.99) continue;
      const double t = dot(p - o.a, o.dir);
      if (t < 0.3 || t > o.length - 0.3) continue;
      const double distance = dot(p - o.a, o.normal);
      if (distance > 0 && distance < best_distance) best = i, best_distance = distance;
    }
    return best;
  }

 private:
  int pickEdge(const std::vector<int>& edges) {
    double total = 0;
    for (int e : edges) total += room.edges[e].length;
    double r = rng.uniform(0, total);
    for (int e : edges) {
      r -= room.edges[e].length;
      if (r <= 0) return e;
    }
    return edges.back();
  }
};

// ---------------------------------------------------------------------------------------------
// The catalogue: sizes people's furniture has.

std::vector<std::string> someOf(Rng& rng, const std::vector<std::string>& words, double p) {
  if (!rng.chance(p)) return {};
  return {rng.pick(words)};
}

const std::vector<std::string> kWoodColours = {"wood", "wood", "white", "black", "brown", "gray"};
const std::vector<std::string> kFabricColours = {"gray", "gray",  "blue",  "beige",   "green",
                                                 "red",  "brown", "black", "leather", "fabric"};
const std::vector<std::string> kColours = {"white",  "black", "red",    "blue", "green",
                                           "yellow", "gray",  "orange", "pink", "brown"};

Item bookcase(Rng& rng, int shelves = 0) {
  Item it = item("bookcase", rng.pick(std::vector<double>{0.6, 0.8, 0.8, 0.9, 1.0}),
                 rng.cm(0.28, 0.35), rng.pick(std::vector<double>{1.6, 1.8, 1.8, 2.0}));
  if (shelves == 0) shelves = it.h >= 1.8 ? rng.integer(4, 5) : 4;
  const double spacing = (it.h - 0.06 - 0.02) / shelves;
  it.surfaces.clear();
  for (int i = 0; i < shelves; ++i)
    it.surfaces.push_back(std::round((0.06 + i * spacing) * 1000) / 1000);
  it.surfaces.push_back(it.h);
  it.inset_x = 0.02, it.inset_back = 0.02, it.inset_front = 0.0;
  it.attributes = someOf(rng, kWoodColours, 0.5);
  return it;
}

Item standingBook(Rng& rng, double max_height) {
  Item it = item("book", rng.cm(0.02, 0.06), rng.cm(0.13, 0.21), rng.cm(0.17, 0.3));
  it.h = std::min(it.h, std::floor(max_height * 100) / 100);
  it.surfaces = {it.h};
  it.attributes = someOf(rng, kColours, 0.2);
  return it;
}

Item lyingBook(Rng& rng) {
  Item it = item("book", rng.cm(0.14, 0.19), rng.cm(0.2, 0.26), rng.cm(0.02, 0.05));
  it.inset_x = it.inset_back = it.inset_front = 0;
  it.attributes = someOf(rng, kColours, 0.2);
  return it;
}

Item smallPlant(Rng& rng) { return roundItem("plant", rng.cm(0.12, 0.2), rng.cm(0.2, 0.4)); }
Item floorPlant(Rng& rng) { return roundItem("plant", rng.cm(0.35, 0.55), rng.cm(0.7, 1.5)); }
Item vase(Rng& rng) {
  Item it = roundItem("vase", rng.cm(0.1, 0.2), rng.cm(0.18, 0.4));
  it.attributes = someOf(rng, {"glass", "ceramic", "white", "blue"}, 0.5);
  return it;
}
Item painting(Rng& rng, double w_lo = 0.4, double w_hi = 1.2) {
  const double w = rng.cm(w_lo, w_hi);
  Item it = item("painting", w, rng.cm(0.02, 0.05),
                 rng.cm(std::max(0.3, 0.5 * w), std::min(1.0, 1.1 * w)));
  // Not "picture": data/corpus_labels.tsv reads that label as a picture frame.
  if (rng.chance(0.25))
    it.label = rng.pick(std::vector<std::string>{"poster", "canvas", "artwork"});
  return it;
}
Item wallClock(Rng& rng) {
  Item it = item("clock", 0, rng.cm(0.04, 0.06), 0);
  it.w = it.h = rng.cm(0.25, 0.4);
  it.surfaces = {it.h};
  return it;
}
Item mirror(Rng& rng) {
  Item it = item("mirror", rng.cm(0.45, 0.9), rng.cm(0.02, 0.04), rng.cm(0.6, 1.0));
  return it;
}
Item ceilingLamp(Rng& rng) {
  return roundItem("ceiling lamp", rng.cm(0.25, 0.5), rng.cm(0.08, 0.25));
}
Item pendantLamp(Rng& rng) {
  Item it = roundItem(rng.chance(0.3) ? "chandelier" : "pendant lamp", rng.cm(0.35, 0.7),
                      rng.cm(0.45, 0.9));
  return it;
}
Item floorLamp(Rng& rng) { return roundItem("floor lamp", rng.cm(0.28, 0.45), rng.cm(1.45, 1.8)); }
Item tableLamp(Rng& rng) {
  Item it = roundItem("table lamp", rng.cm(0.2, 0.38), rng.cm(0.32, 0.6));
  it.attributes = someOf(rng, kColours, 0.3);
  return it;
}
Item rug(Rng& rng, double w_lo, double w_hi, double d_lo, double d_hi) {
  Item it = item("rug", rng.cm(w_lo, w_hi), rng.cm(d_lo, d_hi), 0.01);
  it.has_front = false;
  it.inset_x = it.inset_back = it.inset_front = 0.02;
  it.attributes = someOf(rng, {"red", "blue", "beige", "gray", "wool", "patterned"}, 0.6);
  return it;
}
Item armchair(Rng& rng) {
  Item it = item("armchair", rng.cm(0.72, 0.9), rng.cm(0.75, 0.9), rng.cm(0.78, 0.98));
  it.surfaces = {rng.cm(0.4, 0.46)};
  it.attributes = someOf(rng, kFabricColours, 0.5);
  return it;
}
Item sideTable(Rng& rng) {
  Item it = item("side table", rng.cm(0.4, 0.55), rng.cm(0.4, 0.55), rng.cm(0.48, 0.62));
  it.attributes = someOf(rng, kWoodColours, 0.3);
  return it;
}
Item diningChair(double w, double d, double h) {
  Item it = item("dining chair", w, d, h);
  it.surfaces = {0.46};
  return it;
}
Item mug(Rng& rng) {
  Item it = roundItem("mug", rng.cm(0.08, 0.1), rng.cm(0.09, 0.11));
  it.attributes = someOf(rng, kColours, 0.4);
  return it;
}
Item trashCan(Rng& rng) { return roundItem("trash can", rng.cm(0.22, 0.32), rng.cm(0.28, 0.42)); }
Item box(Rng& rng) {
  Item it = item("box", rng.cm(0.3, 0.55), rng.cm(0.25, 0.4), rng.cm(0.15, 0.3));
  it.attributes = someOf(rng, {"cardboard", "white", "wicker"}, 0.4);
  return it;
}

// ---------------------------------------------------------------------------------------------
// Groups that recur in several room types.

/// Books standing on shelf `surface` of `parent` (a bookcase or a shelf), left to right, with
/// gaps, sometimes a box, vase or plant between them. Returns how many objects went on it.
int fillShelf(Builder& b, int parent, int surface, double fill) {
  const Placed& p = b.at(parent);
  const Item& q = p.item;
  const bool top = surface + 1 == static_cast<int>(q.surfaces.size());
  const double clearance = top ? 0.35 : q.surfaces[surface + 1] - q.surfaces[surface] - 0.03;
  double x = -q.w / 2 + q.inset_x + b.rng.uniform(0.0, 0.15);
  const double x_end = x + (q.w - 2 * q.inset_x) * fill;
  int placed = 0;
  while (x < x_end) {
    if (b.rng.chance(0.07)) {  // an ornament
      Item it =
          b.rng.chance(0.5) ? vase(b.rng) : (b.rng.chance(0.5) ? box(b.rng) : smallPlant(b.rng));
      it.h = std::min(it.h, std::floor(clearance * 100) / 100);
      it.d = std::min(it.d, std::floor((q.d - q.inset_back - q.inset_front - 0.01) * 100) / 100);
      if (!it.has_front) it.w = std::min(it.w, it.d);  // round things stay round
      it.surfaces = {it.h};
      const double y = -q.d / 2 + q.inset_front + it.d / 2 + 0.01;
      if (b.on(parent, surface, it, {x + it.w / 2, y}, 0) >= 0) ++placed;
      x += it.w + b.rng.uniform(0.02, 0.15);
      continue;
    }
    Item book = standingBook(b.rng, clearance);
    book.d = std::min(book.d, std::floor((q.d - q.inset_back - q.inset_front - 0.01) * 100) / 100);
    const double slack = q.d - q.inset_back - q.inset_front - book.d;
    const double y =
        -q.d / 2 + q.inset_front + book.d / 2 + b.rng.uniform(0.0, std::min(0.03, slack));
    if (b.on(parent, surface, book, {x + book.w / 2, y}, 0) >= 0) ++placed;
    x += book.w + (b.rng.chance(0.85) ? 0.002 : b.rng.uniform(0.03, 0.12));
  }
  return placed;
}

/// A bookcase against a wall with books on some of its shelves and maybe something on top.
int addBookcase(Builder& b) {
  const int i = b.atWallRandom(bookcase(b.rng));
  if (i < 0) return -1;
  const int shelves = static_cast<int>(b.at(i).item.surfaces.size()) - 1;
  for (int s = 0; s < shelves; ++s) {
    if (b.rng.chance(0.5)) fillShelf(b, i, s, b.rng.uniform(0.15, 0.75));
  }
  if (b.rng.chance(0.35)) {
    b.onTop(i,
            b.rng.chance(0.5) ? smallPlant(b.rng) : (b.rng.chance(0.5) ? vase(b.rng) : box(b.rng)));
  }
  return i;
}

/// A shelf on a wall with books or ornaments on it.
int addWallShelf(Builder& b) {
  Item shelf = item("shelves", b.rng.pick(std::vector<double>{0.6, 0.8, 0.9, 1.0, 1.2}),
                    b.rng.cm(0.18, 0.26), b.rng.cm(0.02, 0.04));
  shelf.inset_x = 0.01, shelf.inset_back = 0.005, shelf.inset_front = 0.0;
  withLabel(shelf, "wall shelf");
  const int i = b.onWallRandom(shelf, 1.2, 1.7);
  if (i >= 0) fillShelf(b, i, 0, b.rng.uniform(0.3, 0.8));
  return i;
}

/// Pictures, mirrors and clocks on free walls.
void decorateWalls(Builder& b, int paintings, double mirror_chance, double clock_chance) {
  for (int k = 0; k < paintings; ++k) b.onWallRandom(painting(b.rng), 1.0, 1.5);
  if (b.rng.chance(mirror_chance)) b.onWallRandom(mirror(b.rng), 0.9, 1.3);
  if (b.rng.chance(clock_chance)) b.onWallRandom(wallClock(b.rng), 1.6, 1.95);
}

/// A ceiling light near the middle of the room.
void addCeilingLight(Builder& b, double chance) {
  if (!b.rng.chance(chance)) return;
  const V2 centre = (b.room.min + b.room.max) * 0.5;
  for (int t = 0; t < 10; ++t) {
    const V2 pos = centre + V2{b.rng.uniform(-0.4, 0.4), b.rng.uniform(-0.4, 0.4)};
    if (b.onCeiling(ceilingLamp(b.rng), pos, 0) >= 0) return;
  }
}

/// A floor plant in a corner.
void addFloorPlant(Builder& b, double chance) {
  if (b.rng.chance(chance)) b.inCorner(floorPlant(b.rng));
}

/// A desk against a wall with a chair in front of it facing it, and what people put on desks.
/// Returns the desk, or -1 when it does not fit.
int addDeskWithChair(Builder& b, bool prefer_window, bool office) {
  Item desk = item("desk", b.rng.pick(std::vector<double>{1.0, 1.2, 1.2, 1.4, 1.4, 1.6}),
                   b.rng.pick(std::vector<double>{0.6, 0.7, 0.7, 0.8}), b.rng.cm(0.72, 0.76));
  desk.attributes = someOf(b.rng, kWoodColours, 0.6);
  desk.inset_x = desk.inset_back = desk.inset_front = 0.02;
  const bool chair_is_office = office || b.rng.chance(0.4);
  Item chair =
      chair_is_office
          ? item("office chair", b.rng.cm(0.58, 0.68), b.rng.cm(0.58, 0.68), b.rng.cm(0.92, 1.15))
          : diningChair(b.rng.cm(0.42, 0.48), b.rng.cm(0.46, 0.54), b.rng.cm(0.82, 0.95));
  if (chair_is_office) chair.surfaces = {b.rng.cm(0.44, 0.52)};
  chair.attributes = someOf(b.rng, {"black", "gray", "blue", "fabric", "leather"}, 0.4);
  for (int t = 0; t < 30; ++t) {
    const size_t mark = b.size();
    auto accept = [&](int edge) { return !prefer_window || b.hasWindow(edge) || t > 15; };
    const int d = b.atWallRandom(desk, accept, 0.01, 10);
    if (d < 0) continue;
    const double lateral = b.rng.uniform(-0.15, 0.15) * (desk.w - 0.6);
    const double gap = b.rng.uniform(0.06, 0.3);
    // Room behind the chair to pull it out, then the chair.
    const Placed& desk_placed = b.at(d);
    const V2 behind =
        desk_placed.pos + rotate({lateral, -(desk.d / 2 + gap + chair.d + 0.25)}, desk_placed.yaw);
    const bool room_behind = b.isFree(behind, desk_placed.yaw, chair.w, 0.4, 0.02, 0.6);
    const int c = room_behind ? b.nearObject(d, chair, {lateral, -(desk.d / 2 + gap + chair.d / 2)},
                                             kPi + b.rng.uniform(-0.2, 0.2))
                              : -1;
    if (c < 0) {
      b.truncate(mark);
      continue;
    }
    // What is on the desk, in the frame of the person sitting in front of it (+X their right).
    const double xc = std::clamp(lateral, -desk.w / 2 + 0.3, desk.w / 2 - 0.3);
    const double back = desk.d / 2 - desk.inset_back, front = -desk.d / 2 + desk.inset_front;
    const double setup = b.rng.uniform();
    if (setup < 0.65) {
      const bool two = b.rng.chance(0.25) && desk.w >= 1.4;
      Item monitor =
          item("monitor", b.rng.cm(0.5, 0.62), b.rng.cm(0.17, 0.22), b.rng.cm(0.38, 0.5));
      monitor.attributes = someOf(b.rng, {"black", "black", "white", "gray"}, 0.4);
      const double my = back - monitor.d / 2 - b.rng.uniform(0.0, 0.08);
      if (two) {
        b.on(d, 0, monitor, {xc - monitor.w / 2 - 0.01, my}, 0.15);
        b.on(d, 0, monitor, {xc + monitor.w / 2 + 0.01, my}, -0.15);
      } else {
        b.on(d, 0, monitor, {xc + b.rng.uniform(-0.05, 0.05), my}, b.rng.uniform(-0.1, 0.1));
      }
      Item keyboard = item("keyboard", b.rng.cm(0.42, 0.46), b.rng.cm(0.13, 0.16), 0.03);
      const double ky = front + keyboard.d / 2 + b.rng.uniform(0.06, 0.15);
      b.on(d, 0, keyboard, {xc, ky}, b.rng.uniform(-0.05, 0.05));
      Item mouse = item("computer mouse", 0.06, b.rng.cm(0.1, 0.12), 0.04);
      b.on(d, 0, mouse,
           {xc + keyboard.w / 2 + b.rng.uniform(0.06, 0.12), ky + b.rng.uniform(-0.03, 0.03)},
           b.rng.uniform(-0.2, 0.2));
    } else if (setup < 0.9) {
      Item laptop =
          item("laptop", b.rng.cm(0.32, 0.38), b.rng.cm(0.23, 0.26), b.rng.cm(0.21, 0.24));
      laptop.attributes = someOf(b.rng, {"metal", "black", "gray"}, 0.4);
      b.on(d, 0, laptop, {xc, front + laptop.d / 2 + b.rng.uniform(0.08, 0.2)},
           b.rng.uniform(-0.15, 0.15));
      if (b.rng.chance(0.5)) {
        b.on(d, 0, item("computer mouse", 0.06, 0.1, 0.04),
             {xc + laptop.w / 2 + b.rng.uniform(0.08, 0.15), front + 0.25}, 0);
      }
    } else {
      // Paper work: a few books, one on another.
      const int base = b.onRandom(d, 0, lyingBook(b.rng), b.rng.uniform(-0.3, 0.3));
      if (base >= 0 && b.rng.chance(0.6)) {
        Item second = lyingBook(b.rng);
        second.w = std::min(second.w, b.at(base).item.w),
        second.d = std::min(second.d, b.at(base).item.d);
        b.on(base, 0, second, {0, 0}, b.rng.uniform(-0.1, 0.1));
      }
    }
    if (b.rng.chance(0.55)) {
      Item lamp = roundItem("desk lamp", b.rng.cm(0.14, 0.2), b.rng.cm(0.35, 0.5));
      lamp.attributes = someOf(b.rng, kColours, 0.3);
      const double side = b.rng.sign();
      b.on(d, 0, lamp,
           {side * (desk.w / 2 - desk.inset_x - lamp.w / 2 - 0.02), back - lamp.d / 2 - 0.02}, 0);
    }
    if (b.rng.chance(0.5)) b.onRandom(d, 0, mug(b.rng), 0);
    if (b.rng.chance(0.3)) b.onRandom(d, 0, roundItem("pen holder", 0.08, 0.11), 0);
    if (b.rng.chance(0.25)) b.onRandom(d, 0, lyingBook(b.rng), b.rng.uniform(-0.5, 0.5));
    if (b.rng.chance(0.15))
      b.onRandom(d, 0, item("telephone", 0.2, 0.18, 0.09), b.rng.uniform(-0.4, 0.4));
    if (b.rng.chance(0.15)) b.onRandom(d, 0, smallPlant(b.rng), 0);
    return d;
  }
  return -1;
}

/// A table with chairs around it, each facing it, and optionally a setting at each place.
/// The table stands on `on_rug` when that is >= 0. Returns the table, or -1.
struct TableSet {
  int table = -1;
  std::vector<int> chairs;
  std::vector<V2> edges;  ///< per chair: the point of the table's edge in front of it (table frame)
  std::vector<V2> towards;  ///< per chair: unit direction from the chair to the table (table frame)
};

TableSet addTableWithChairs(Builder& b, const Item& table, V2 centre, double yaw, bool round,
                            int per_long_side, int at_ends, int around, double occupancy,
                            int on_rug, size_t min_chairs = 2) {
  TableSet set;
  const size_t mark = b.size();
  set.table = on_rug >= 0
                  ? b.on(on_rug, 0, table, rotate(centre - b.at(on_rug).pos, -b.at(on_rug).yaw),
                         yaw - b.at(on_rug).yaw)
                  : b.onFloor(table, centre, yaw);
  if (set.table < 0) return set;
  const Placed& t = b.at(set.table);
  const Item chair = diningChair(b.rng.cm(0.42, 0.5), b.rng.cm(0.46, 0.55), b.rng.cm(0.82, 0.98));
  struct Slot {
    V2 local;          // chair centre in the table's frame before the pull-out gap
    V2 towards_table;  // unit direction from the chair to the table, table frame
  };
  std::vector<Slot> slots;
  if (round) {
    const double start = b.rng.uniform(0, 2 * kPi);
    for (int k = 0; k < around; ++k) {
      const double a = start + 2 * kPi * k / around;
      const V2 out{std::cos(a), std::sin(a)};
      slots.push_back({out * (table.w / 2), out * -1});
    }
  } else {
    for (int k = 0; k < per_long_side; ++k) {
      const double x = -table.w / 2 + table.w * (k + 0.5) / per_long_side;
      slots.push_back({{x, -table.d / 2}, {0, 1}});
      slots.push_back({{x, table.d / 2}, {0, -1}});
    }
    if (at_ends >= 1) slots.push_back({{-table.w / 2, 0}, {1, 0}});
    if (at_ends >= 2) slots.push_back({{table.w / 2, 0}, {-1, 0}});
  }
  for (const Slot& slot : slots) {
    if (!b.rng.chance(occupancy)) continue;
    const double gap = b.rng.chance(0.8) ? b.rng.uniform(0.04, 0.15) : b.rng.uniform(0.15, 0.35);
    const V2 local = slot.local - slot.towards_table * (gap + chair.d / 2);
    const V2 world = t.pos + rotate(local, t.yaw);
    const V2 out = rotate(slot.towards_table, t.yaw) * -1;
    const double chair_yaw =
        yawFacing(rotate(slot.towards_table, t.yaw)) + b.rng.uniform(-0.12, 0.12);
    // Room behind it to pull it out and sit down.
    if (!b.isFree(world + out * (chair.d / 2 + 0.15), chair_yaw, chair.w, 0.3, 0.02, 0.6)) continue;
    const int c = on_rug >= 0
                      ? b.on(on_rug, 0, chair, rotate(world - b.at(on_rug).pos, -b.at(on_rug).yaw),
                             chair_yaw - b.at(on_rug).yaw)
                      : b.onFloor(chair, world, chair_yaw);
    if (c >= 0) {
      set.chairs.push_back(c);
      set.edges.push_back(slot.local);
      set.towards.push_back(slot.towards_table);
    }
  }
  if (set.chairs.size() < std::max<size_t>(2, min_chairs)) {
    b.truncate(mark);
    set = {};
  }
  return set;
}

/// A plate in front of each chair, with a glass or cup to the diner's right.
void setPlaces(Builder& b, const TableSet& set, double chance) {
  for (size_t k = 0; k < set.chairs.size(); ++k) {
    if (!b.rng.chance(chance)) continue;
    const V2 towards = set.towards[k], edge = set.edges[k];
    const V2 right{towards.y, -towards.x};  // the diner's right
    const Item plate = roundItem("plate", b.rng.cm(0.24, 0.28), 0.025);
    const V2 plate_at = edge + towards * (plate.w / 2 + b.rng.uniform(0.04, 0.08));
    const int p = b.on(set.table, 0, plate, plate_at, 0);
    if (p < 0) continue;
    if (b.rng.chance(0.2))
      b.on(p, 0, roundItem("bowl", b.rng.cm(0.13, 0.16), b.rng.cm(0.05, 0.07)), {0, 0}, 0);
    if (b.rng.chance(0.65)) {
      const Item drink = b.rng.chance(0.7)
                             ? roundItem("glass", b.rng.cm(0.07, 0.08), b.rng.cm(0.1, 0.16))
                             : roundItem("cup", 0.08, b.rng.cm(0.07, 0.09));
      b.on(set.table, 0, drink, plate_at + towards * 0.1 + right * (plate.w / 2 + 0.05), 0);
    }
  }
}

/// Things in the middle of a dining table: a cake on a plate, a vase, candles, a bottle, a bowl.
void centrePieces(Builder& b, int table, bool cake) {
  if (cake) {
    const int plate =
        b.onRandom(table, 0, roundItem("plate", b.rng.cm(0.3, 0.34), 0.02), 0, 40, 0.3);
    if (plate >= 0)
      b.on(plate, 0, roundItem("cake", b.rng.cm(0.2, 0.26), b.rng.cm(0.08, 0.12)), {0, 0}, 0);
  }
  if (b.rng.chance(0.45)) b.onRandom(table, 0, vase(b.rng), 0, 40, 0.4);
  const int candles = b.rng.chance(0.3) ? b.rng.integer(1, 3) : 0;
  for (int k = 0; k < candles; ++k)
    b.onRandom(table, 0, roundItem("candle", b.rng.cm(0.04, 0.07), b.rng.cm(0.12, 0.25)), 0, 40,
               0.5);
  if (b.rng.chance(0.35)) {
    const Item bottle = b.rng.chance(0.6)
                            ? roundItem("wine bottle", 0.08, b.rng.cm(0.29, 0.32))
                            : roundItem("bottle", b.rng.cm(0.07, 0.09), b.rng.cm(0.22, 0.3));
    b.onRandom(table, 0, bottle, 0, 40, 0.5);
  }
  if (b.rng.chance(0.3))
    b.onRandom(table, 0, roundItem("bowl", b.rng.cm(0.16, 0.24), b.rng.cm(0.07, 0.1)), 0, 40, 0.5);
  if (b.rng.chance(0.2)) {
    const int plate =
        b.onRandom(table, 0, roundItem("plate", b.rng.cm(0.26, 0.3), 0.02), 0, 40, 0.5);
    if (plate >= 0) {
      for (int k = 0; k < 3; ++k)
        b.onRandom(plate, 0, roundItem(b.rng.chance(0.6) ? "apple" : "fruit", 0.07, 0.07), 0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Room types. Each returns false when its required furniture did not fit.

bool buildOffice(Builder& b) {
  b.addDoor(0.9, 0.9);
  const int windows = b.rng.integer(1, 2);
  for (int k = 0; k < windows; ++k) b.addWindow(b.rng.cm(0.9, 1.6), b.rng.cm(0.85, 0.95), 2.2);
  const int desk = addDeskWithChair(b, b.rng.chance(0.5), true);
  if (desk < 0) return false;
  const double area = (b.room.max.x - b.room.min.x) * (b.room.max.y - b.room.min.y);
  if (area > 14 && b.rng.chance(0.5)) addDeskWithChair(b, false, true);
  // Beside the desk: a filing cabinet (maybe with a printer), a bin.
  if (b.rng.chance(0.55)) {
    Item cabinet = item("filing cabinet", b.rng.cm(0.4, 0.47), b.rng.cm(0.5, 0.62),
                        b.rng.chance(0.7) ? b.rng.cm(0.62, 0.72) : b.rng.cm(1.0, 1.32));
    cabinet.attributes = someOf(b.rng, {"metal", "gray", "white", "black"}, 0.4);
    int f = b.besideAtWall(desk, cabinet, b.rng.sign(), b.rng.uniform(0.02, 0.2));
    if (f < 0) f = b.atWallRandom(cabinet);
    if (f >= 0 && b.rng.chance(0.5)) {
      b.onTop(f, item("printer", b.rng.cm(0.38, 0.44), b.rng.cm(0.3, 0.36), b.rng.cm(0.18, 0.26)));
    } else if (f >= 0 && b.rng.chance(0.4)) {
      b.onTop(f, smallPlant(b.rng));
    }
  }
  if (b.rng.chance(0.6)) {
    const Item bin = trashCan(b.rng);
    if (b.besideAtWall(desk, bin, b.rng.sign(), b.rng.uniform(0.03, 0.15)) < 0) b.inCorner(bin);
  }
  const int bookcases = b.rng.chance(0.75) ? b.rng.integer(1, area > 12 ? 3 : 2) : 0;
  for (int k = 0; k < bookcases; ++k) addBookcase(b);
  if (b.rng.chance(0.3)) addWallShelf(b);
  if (area > 11 && b.rng.chance(0.35)) {
    const int a = b.atWallRandom(armchair(b.rng));
    if (a >= 0 && b.rng.chance(0.6)) {
      const int s = b.besideAtWall(a, sideTable(b.rng), b.rng.sign(), 0.05);
      if (s >= 0 && b.rng.chance(0.6)) b.onTop(s, tableLamp(b.rng));
    }
  }
  addFloorPlant(b, 0.45);
  if (b.rng.chance(0.35)) {
    Item board = item("whiteboard", b.rng.cm(0.9, 1.8), 0.03, b.rng.cm(0.6, 1.2));
    b.onWallRandom(board, 0.85, 1.0);
  }
  decorateWalls(b, b.rng.integer(0, 2), 0.05, 0.4);
  if (b.rng.chance(0.2)) {
    const V2 centre = (b.room.min + b.room.max) * 0.5;
    b.onFloor(rug(b.rng, 1.2, 1.8, 0.8, 1.2),
              centre + V2{b.rng.uniform(-0.3, 0.3), b.rng.uniform(-0.3, 0.3)},
              b.rng.pick(std::vector<double>{0, kPi / 2}));
  }
  addCeilingLight(b, 0.5);
  return true;
}

bool buildDiningRoom(Builder& b) {
  b.addDoor(0.9, 0.9);
  for (int k = b.rng.integer(1, 2); k > 0; --k)
    b.addWindow(b.rng.cm(1.0, 1.8), b.rng.cm(0.8, 0.95), 2.2);
  const double room_w = b.room.max.x - b.room.min.x, room_d = b.room.max.y - b.room.min.y;
  const double along_room = room_w >= room_d ? 0 : kPi / 2;
  // The table: long, round or square.
  const double kind = b.rng.uniform();
  Item table;
  bool round = false;
  int per_side = 0, ends = 0, around = 0;
  if (kind < 0.55) {
    table = item("dining table", b.rng.pick(std::vector<double>{1.4, 1.6, 1.6, 1.8, 2.0}),
                 b.rng.cm(0.8, 1.0), b.rng.cm(0.73, 0.77));
    per_side = table.w >= 1.8 ? 3 : b.rng.integer(2, 3);
    ends = b.rng.integer(0, 2);
  } else if (kind < 0.8) {
    table = roundItem("dining table", b.rng.cm(0.9, 1.25), b.rng.cm(0.73, 0.77));
    table.attributes = {"round"};
    round = true;
    around = table.w >= 1.1 ? b.rng.integer(4, 6) : b.rng.integer(3, 4);
  } else {
    const double side = b.rng.cm(0.8, 1.0);
    table = item("dining table", side, side, b.rng.cm(0.73, 0.77));
    per_side = 1;
    ends = b.rng.integer(0, 2);
  }
  table.inset_x = table.inset_back = table.inset_front = 0.02;
  if (!round) table.attributes = someOf(b.rng, kWoodColours, 0.6);
  TableSet set;
  for (int t = 0; t < 24 && set.table < 0; ++t) {
    const V2 centre =
        (b.room.min + b.room.max) * 0.5 + V2{b.rng.uniform(-0.4, 0.4), b.rng.uniform(-0.4, 0.4)};
    const double yaw =
        along_room + (b.rng.chance(0.5) ? 0 : kPi) + (b.rng.chance(0.15) ? kPi / 2 : 0);
    int under = -1;
    const size_t mark = b.size();
    if (b.rng.chance(0.3)) {
      Item carpet = rug(b.rng, table.w + 1.3, table.w + 1.8, table.d + 1.3, table.d + 1.7);
      under = b.onFloor(carpet, centre, yaw);
    }
    // Most seats filled at first; fewer only when the room will not have more.
    const int seats = round ? around : 2 * per_side + ends;
    const size_t wanted = t < 14 ? static_cast<size_t>(std::lround(0.7 * seats)) : 2;
    set = addTableWithChairs(b, table, centre, yaw, round, per_side, ends, around, 0.85, under,
                             wanted);
    if (set.table < 0) b.truncate(mark);
  }
  if (set.table < 0) return false;
  setPlaces(b, set, b.rng.pick(std::vector<double>{0.0, 0.5, 1.0, 1.0}));
  centrePieces(b, set.table, b.rng.chance(0.55));
  if (b.rng.chance(0.7)) {
    const Placed& t = b.at(set.table);
    b.onCeiling(pendantLamp(b.rng), t.pos, t.yaw);
  }
  // Along the walls.
  if (b.rng.chance(0.65)) {
    Item sideboard =
        item("sideboard", b.rng.cm(1.2, 2.0), b.rng.cm(0.4, 0.5), b.rng.cm(0.78, 0.92));
    sideboard.attributes = someOf(b.rng, kWoodColours, 0.5);
    sideboard.inset_x = sideboard.inset_back = sideboard.inset_front = 0.02;
    const int s = b.atWallRandom(sideboard);
    if (s >= 0) {
      if (b.rng.chance(0.5)) b.onTop(s, vase(b.rng));
      if (b.rng.chance(0.4)) b.onTop(s, tableLamp(b.rng));
      if (b.rng.chance(0.35)) {
        const int tray = b.onTop(s, item("tray", b.rng.cm(0.4, 0.5), b.rng.cm(0.28, 0.34), 0.03));
        if (tray >= 0) {
          for (int k = b.rng.integer(1, 4); k > 0; --k)
            b.onTop(tray, roundItem("glass", 0.07, b.rng.cm(0.1, 0.15)));
        }
      }
      if (b.rng.chance(0.3))
        b.onTop(s, roundItem("bowl", b.rng.cm(0.18, 0.28), b.rng.cm(0.07, 0.12)));
      if (b.rng.chance(0.3)) b.onTop(s, roundItem("candle", 0.06, b.rng.cm(0.15, 0.3)));
      if (b.rng.chance(0.55))
        b.onWallAbove(s, painting(b.rng, 0.5, 1.2), b.rng.uniform(-0.1, 0.1),
                      b.rng.uniform(0.2, 0.4));
    }
  }
  if (b.rng.chance(0.35)) {
    Item cabinet =
        item("display cabinet", b.rng.cm(0.8, 1.1), b.rng.cm(0.38, 0.45), b.rng.cm(1.7, 2.0));
    cabinet.surfaces = {0.1, 0.1 + (cabinet.h - 0.14) / 4, 0.1 + 2 * (cabinet.h - 0.14) / 4,
                        0.1 + 3 * (cabinet.h - 0.14) / 4, cabinet.h};
    for (double& s : cabinet.surfaces) s = std::round(s * 1000) / 1000;
    cabinet.inset_x = cabinet.inset_back = cabinet.inset_front = 0.03;
    const int c = b.atWallRandom(cabinet);
    if (c >= 0) {
      for (int s = 1; s < 4; ++s) {
        for (int k = b.rng.integer(1, 4); k > 0; --k) {
          const double pick = b.rng.uniform();
          const Item thing = pick < 0.4    ? roundItem("plate", 0.26, 0.03)
                             : pick < 0.75 ? roundItem("glass", 0.07, b.rng.cm(0.1, 0.16))
                                           : roundItem("bowl", b.rng.cm(0.13, 0.2), 0.07);
          b.onRandom(c, s, thing, 0);
        }
      }
    }
  }
  addFloorPlant(b, 0.4);
  decorateWalls(b, b.rng.integer(0, 2), 0.2, 0.25);
  return true;
}

bool buildLivingRoom(Builder& b) {
  b.addDoor(0.9, 0.9);
  for (int k = b.rng.integer(1, 2); k > 0; --k)
    b.addWindow(b.rng.cm(1.0, 2.0), b.rng.cm(0.85, 0.95), 2.3);
  Item sofa = item("sofa", b.rng.cm(1.8, 2.4), b.rng.cm(0.85, 0.98), b.rng.cm(0.78, 0.9));
  sofa.surfaces = {b.rng.cm(0.4, 0.46)};
  sofa.inset_x = 0.18, sofa.inset_back = 0.22, sofa.inset_front = 0.05;
  sofa.attributes = someOf(b.rng, kFabricColours, 0.6);
  if (b.rng.chance(0.2)) sofa.label = "couch";
  // The sofa against a wall that has another wall facing it 2.6 to 5.5 m away.
  int s = -1, across = -1;
  for (int t = 0; t < 60 && across < 0; ++t) {
    s = b.atWallRandom(sofa, {}, 0.01, 5);
    if (s < 0) continue;
    across = b.oppositeEdge(b.at(s).edge, b.at(s).pos);
    const double distance =
        across < 0 ? 0 : dot(b.at(s).pos - b.room.edges[across].a, b.room.edges[across].normal);
    if (across < 0 || distance < 2.6 || distance > 5.5) {
      b.truncate(b.size() - 1);
      across = -1, s = -1;
    }
  }
  if (s < 0) return false;
  const Placed sofa_placed = b.at(s);
  const V2 front = frontOf(sofa_placed.yaw);
  const Edge& wall = b.room.edges[across];
  const double tv_along = dot(sofa_placed.pos - wall.a, wall.dir) + b.rng.uniform(-0.15, 0.15);
  // The TV across from the sofa, facing it: on a stand, or on the wall over a low one.
  Item stand = item("tv stand", b.rng.cm(1.2, 1.8), b.rng.cm(0.38, 0.46), b.rng.cm(0.42, 0.56));
  stand.surfaces = {0.1, stand.h};
  stand.inset_x = stand.inset_back = stand.inset_front = 0.02;
  stand.attributes = someOf(b.rng, kWoodColours, 0.5);
  Item tv =
      item("television", std::min(b.rng.cm(0.95, 1.45), stand.w - 0.1), b.rng.cm(0.2, 0.27), 0);
  tv.h = std::round(tv.w * 0.6 * 100) / 100;
  tv.surfaces = {tv.h};
  if (b.rng.chance(0.2)) tv.label = "tv";
  const bool mounted = b.rng.chance(0.25);
  int st = -1, tv_index = -1;
  if (!mounted || b.rng.chance(0.6)) {
    st = b.atWall(stand, across, tv_along, 0.01);
    if (st < 0) st = b.atWall(stand, across, tv_along + b.rng.sign() * 0.5, 0.01);
  }
  if (mounted) {
    Item flat = tv;
    flat.d = b.rng.cm(0.05, 0.08);
    const double bottom =
        st >= 0 ? b.at(st).item.h + b.rng.uniform(0.25, 0.45) : b.rng.cm(0.9, 1.1);
    tv_index = b.onWall(flat, across, st >= 0 ? b.at(st).along : tv_along, bottom);
  } else if (st >= 0) {
    tv_index = b.on(st, 1, tv, {0, 0.02}, 0);
  }
  if (tv_index < 0) return false;
  if (st >= 0 && b.rng.chance(0.4)) {
    b.on(st, 0,
         item("game console", b.rng.cm(0.28, 0.4), b.rng.cm(0.22, 0.3), b.rng.cm(0.05, 0.09)),
         {b.rng.uniform(-0.3, 0.3), 0}, 0);
  }
  if (st >= 0 && b.rng.chance(0.25)) {
    const Item speaker =
        item("speaker", b.rng.cm(0.18, 0.25), b.rng.cm(0.22, 0.3), b.rng.cm(0.8, 1.0));
    b.besideAtWall(st, speaker, 1, 0.1);
    b.besideAtWall(st, speaker, -1, 0.1);
  }
  // In front of the sofa: a rug with the coffee table on it.
  const double sofa_to_tv = dot(sofa_placed.pos - wall.a, wall.normal) - sofa_placed.item.d / 2;
  int carpet = -1;
  if (b.rng.chance(0.7)) {
    Item r = rug(b.rng, 1.6, 2.4, 1.2, std::max(1.2, std::min(1.8, sofa_to_tv - 0.8)));
    const double gap = b.rng.uniform(0.05, 0.25);
    carpet = b.onFloor(r, sofa_placed.pos + front * (sofa_placed.item.d / 2 + gap + r.d / 2),
                       sofa_placed.yaw);
  }
  int coffee = -1;
  if (b.rng.chance(0.9)) {
    Item table =
        b.rng.chance(0.8)
            ? item("coffee table", b.rng.cm(0.9, 1.3), b.rng.cm(0.5, 0.7), b.rng.cm(0.38, 0.46))
            : roundItem("coffee table", b.rng.cm(0.7, 0.9), b.rng.cm(0.38, 0.45));
    if (!table.has_front)
      table.attributes = {"round"};
    else
      table.attributes = someOf(b.rng, {"wood", "glass", "white", "black"}, 0.5);
    table.inset_x = table.inset_back = table.inset_front = 0.02;
    const double distance = sofa_placed.item.d / 2 + b.rng.uniform(0.35, 0.5) + table.d / 2;
    const V2 at = sofa_placed.pos + front * distance +
                  V2{b.rng.uniform(-0.05, 0.05), b.rng.uniform(-0.05, 0.05)};
    if (carpet >= 0) {
      coffee = b.on(carpet, 0, table, rotate(at - b.at(carpet).pos, -b.at(carpet).yaw),
                    b.rng.uniform(-0.05, 0.05));
      if (coffee < 0) coffee = b.on(carpet, 0, table, {0, 0}, 0);  // in the middle of the rug
    } else {
      coffee = b.onFloor(table, at, sofa_placed.yaw);
    }
    if (coffee >= 0) {
      if (b.rng.chance(0.6))
        b.onTop(coffee, item("remote control", 0.05, b.rng.cm(0.17, 0.21), 0.02),
                b.rng.uniform(-0.5, 0.5));
      if (b.rng.chance(0.4)) {
        Item magazine = item("newspaper", 0.21, 0.28, 0.01);
        withLabel(magazine, "magazine");
        b.onTop(coffee, magazine, b.rng.uniform(-0.4, 0.4));
      }
      if (b.rng.chance(0.3)) b.onTop(coffee, mug(b.rng));
      if (b.rng.chance(0.3)) b.onTop(coffee, vase(b.rng));
      if (b.rng.chance(0.3)) b.onTop(coffee, lyingBook(b.rng), b.rng.uniform(-0.5, 0.5));
      if (b.rng.chance(0.2)) b.onTop(coffee, roundItem("bowl", b.rng.cm(0.18, 0.26), 0.08));
      if (b.rng.chance(0.2)) b.onTop(coffee, roundItem("candle", 0.07, b.rng.cm(0.08, 0.15)));
    }
  }
  // Cushions on the sofa seat, against its back.
  for (int k = b.rng.chance(0.7) ? b.rng.integer(1, 3) : 0; k > 0; --k) {
    Item cushion = item("pillow", b.rng.cm(0.38, 0.46), b.rng.cm(0.12, 0.16), 0);
    cushion.h =
        std::min(b.rng.cm(0.34, 0.4), sofa_placed.item.h - sofa_placed.item.surfaces[0] - 0.02);
    cushion.surfaces = {cushion.h};
    withLabel(cushion, "cushion");
    cushion.attributes = someOf(b.rng, kColours, 0.5);
    const double y = sofa_placed.item.d / 2 - sofa_placed.item.inset_back - cushion.d / 2;
    const double span = sofa_placed.item.w / 2 - sofa_placed.item.inset_x - cushion.w / 2;
    for (int t = 0; t < 10; ++t) {
      if (b.on(s, 0, cushion, {b.rng.uniform(-span, span), y}, 0) >= 0) break;
    }
  }
  // Armchairs beside the coffee table, turned towards it.
  const V2 focus = coffee >= 0 ? b.at(coffee).pos : sofa_placed.pos + front * 1.2;
  const double reach = std::max(carpet >= 0 ? b.at(carpet).item.w / 2 : 0.0,
                                coffee >= 0 ? b.at(coffee).item.w / 2 + 0.35 : 0.8);
  const int armchairs = b.rng.chance(0.6) ? (b.rng.chance(0.3) ? 2 : 1) : 0;
  const double first_side = b.rng.sign();
  const V2 side_dir = rotate({1, 0}, sofa_placed.yaw);
  for (int k = 0; k < armchairs; ++k) {
    const Item chair = armchair(b.rng);
    const double side = k == 0 ? first_side : -first_side;
    for (int t = 0; t < 8; ++t) {
      const V2 at = focus +
                    side_dir * (side * (reach + 0.08 + chair.d / 2 + b.rng.uniform(0, 0.2))) +
                    front * b.rng.uniform(-0.3, 0.3);
      const double yaw = yawFacing(focus - at) + b.rng.uniform(-0.35, 0.35);
      if (b.onFloor(chair, at, yaw) >= 0) break;
    }
  }
  // Beside the sofa: a side table with a lamp, a floor lamp.
  const double lamp_side = b.rng.sign();
  if (b.rng.chance(0.5)) {
    const int t = b.besideAtWall(s, sideTable(b.rng), lamp_side, b.rng.uniform(0.03, 0.1));
    if (t >= 0 && b.rng.chance(0.75)) b.onTop(t, tableLamp(b.rng));
    if (t >= 0 && b.rng.chance(0.2)) b.onTop(t, lyingBook(b.rng), 0.3);
  }
  if (b.rng.chance(0.5)) {
    if (b.besideAtWall(s, floorLamp(b.rng), -lamp_side, b.rng.uniform(0.05, 0.2)) < 0)
      b.inCorner(floorLamp(b.rng));
  }
  // Pictures over the sofa, in a row.
  if (b.rng.chance(0.65)) {
    const int n = b.rng.integer(1, 3);
    const Item picture = painting(b.rng, 0.35, n == 1 ? 1.4 : 0.6);
    const double spacing = picture.w + b.rng.uniform(0.08, 0.2);
    const double gap = b.rng.uniform(0.18, 0.35);
    for (int k = 0; k < n; ++k) b.onWallAbove(s, picture, (k - (n - 1) / 2.0) * spacing, gap);
  }
  if (b.rng.chance(0.5)) addBookcase(b);
  if (b.rng.chance(0.15)) {
    Item loveseat = item("loveseat", b.rng.cm(1.3, 1.6), b.rng.cm(0.8, 0.9), b.rng.cm(0.78, 0.88));
    loveseat.surfaces = {0.44};
    b.atWallRandom(loveseat);
  }
  addFloorPlant(b, 0.55);
  decorateWalls(b, b.rng.integer(0, 2), 0.2, 0.3);
  addCeilingLight(b, 0.6);
  return true;
}

bool buildBedroom(Builder& b) {
  b.addDoor(0.9, 0.9);
  for (int k = b.rng.integer(1, 2); k > 0; --k)
    b.addWindow(b.rng.cm(0.9, 1.6), b.rng.cm(0.85, 0.95), 2.2);
  const bool double_bed = b.rng.chance(0.7);
  Item bed = item("bed",
                  double_bed ? b.rng.pick(std::vector<double>{1.4, 1.6, 1.6, 1.8})
                             : b.rng.pick(std::vector<double>{0.9, 0.9, 1.0}),
                  b.rng.pick(std::vector<double>{2.0, 2.0, 2.1}), 0);
  const double mattress = b.rng.cm(0.45, 0.56);
  const bool headboard = b.rng.chance(0.5);
  bed.h = headboard ? b.rng.cm(0.9, 1.15) : mattress;
  bed.surfaces = {mattress};
  bed.inset_x = 0.03, bed.inset_back = headboard ? 0.06 : 0.02, bed.inset_front = 0.03;
  bed.attributes = someOf(b.rng, {"wood", "white", "gray", "blue", "fabric"}, 0.4);
  int bed_index = -1;
  for (int t = 0; t < 40 && bed_index < 0; ++t) {
    const int edge = b.rng.integer(0, static_cast<int>(b.room.edges.size()) - 1);
    const Edge& e = b.room.edges[edge];
    if (e.length < bed.w + 0.1) continue;
    double along = e.length / 2 + b.rng.uniform(-0.3, 0.3);
    if (!double_bed && b.rng.chance(0.5))
      along = b.rng.chance(0.5) ? bed.w / 2 + 0.02 : e.length - bed.w / 2 - 0.02;
    bed_index = b.atWall(bed, edge, along, 0.01);
  }
  if (bed_index < 0) return false;
  const Placed placed_bed = b.at(bed_index);
  // Nightstands beside the head of the bed, lamps on them.
  const int stands = double_bed ? (b.rng.chance(0.75) ? 2 : 1) : (b.rng.chance(0.8) ? 1 : 0);
  Item stand = item("nightstand", b.rng.cm(0.4, 0.55), b.rng.cm(0.35, 0.45), b.rng.cm(0.45, 0.62));
  stand.attributes = someOf(b.rng, kWoodColours, 0.4);
  stand.inset_x = stand.inset_back = stand.inset_front = 0.02;
  const double first = b.rng.sign();
  const bool lamps = b.rng.chance(0.8);
  for (int k = 0; k < stands; ++k) {
    const int n =
        b.besideAtWall(bed_index, stand, k == 0 ? first : -first, b.rng.uniform(0.02, 0.08));
    if (n < 0) continue;
    if (lamps) {
      Item lamp = tableLamp(b.rng);
      lamp.w = lamp.d = std::min(lamp.w, 0.3);
      b.on(n, 0, lamp, {0, stand.d / 2 - stand.inset_back - lamp.d / 2 - 0.01}, 0);
    }
    if (b.rng.chance(0.4)) {
      Item clock = item("clock", b.rng.cm(0.1, 0.15), b.rng.cm(0.05, 0.08), b.rng.cm(0.08, 0.11));
      withLabel(clock, "alarm clock");
      b.onTop(n, clock, b.rng.uniform(-0.3, 0.3));
    }
    if (b.rng.chance(0.3)) b.onTop(n, lyingBook(b.rng), b.rng.uniform(-0.4, 0.4));
    if (b.rng.chance(0.15)) b.onTop(n, roundItem("glass", 0.07, 0.12));
  }
  // Pillows at the head, a blanket at the foot.
  const int pillows = double_bed ? 2 : 1;
  Item pillow = item("pillow", double_bed ? b.rng.cm(0.5, 0.65) : b.rng.cm(0.5, 0.6),
                     b.rng.cm(0.35, 0.45), b.rng.cm(0.1, 0.16));
  pillow.attributes = someOf(b.rng, {"white", "white", "gray", "blue"}, 0.4);
  const double head_y = bed.d / 2 - bed.inset_back - pillow.d / 2 - 0.01;
  for (int k = 0; k < pillows; ++k) {
    const double x = pillows == 1 ? 0 : (k == 0 ? -1 : 1) * (bed.w / 4 + 0.01);
    b.on(bed_index, 0, pillow, {x, head_y}, 0);
  }
  if (b.rng.chance(0.25)) {
    Item cushion = item("pillow", 0.4, 0.15, 0.35);
    withLabel(cushion, "cushion");
    cushion.h = std::min(0.35, bed.h - mattress > 0.4 ? 0.35 : 0.2);
    cushion.d = 0.12;
    b.on(bed_index, 0, cushion, {b.rng.uniform(-0.1, 0.1), head_y - pillow.d / 2 - 0.1}, 0);
  }
  if (b.rng.chance(0.3)) {
    Item blanket = item("blanket", bed.w - 0.1, b.rng.cm(0.4, 0.55), b.rng.cm(0.03, 0.06));
    b.on(bed_index, 0, blanket, {0, -bed.d / 2 + bed.inset_front + blanket.d / 2 + 0.02}, 0);
  }
  if (b.rng.chance(0.55)) {
    b.onWallAbove(bed_index, painting(b.rng, 0.5, std::min(1.4, bed.w)), b.rng.uniform(-0.05, 0.05),
                  b.rng.uniform(0.2, 0.45));
  }
  // Storage along the other walls.
  if (b.rng.chance(0.85)) {
    Item wardrobe = item("wardrobe", b.rng.pick(std::vector<double>{0.9, 1.0, 1.2, 1.5, 1.8, 2.0}),
                         b.rng.cm(0.55, 0.62), b.rng.cm(1.9, 2.2));
    wardrobe.attributes = someOf(b.rng, kWoodColours, 0.5);
    wardrobe.inset_x = wardrobe.inset_back = wardrobe.inset_front = 0.03;
    const int w = b.atWallRandom(wardrobe);
    if (w >= 0 && b.rng.chance(0.3)) b.onTop(w, box(b.rng));
  }
  if (b.rng.chance(0.55)) {
    Item dresser = item("dresser", b.rng.cm(0.8, 1.3), b.rng.cm(0.42, 0.52), b.rng.cm(0.75, 0.95));
    dresser.attributes = someOf(b.rng, kWoodColours, 0.5);
    dresser.inset_x = dresser.inset_back = dresser.inset_front = 0.02;
    const int d = b.atWallRandom(dresser);
    if (d >= 0) {
      if (b.rng.chance(0.5)) b.onWallAbove(d, mirror(b.rng), 0, b.rng.uniform(0.12, 0.3));
      if (b.rng.chance(0.4))
        b.onTop(d, item("picture frame", b.rng.cm(0.13, 0.22), 0.06, b.rng.cm(0.18, 0.26)),
                b.rng.uniform(-0.3, 0.3));
      if (b.rng.chance(0.3)) b.onTop(d, smallPlant(b.rng));
      if (b.rng.chance(0.3)) b.onTop(d, tableLamp(b.rng));
      if (b.rng.chance(0.25)) b.onTop(d, box(b.rng));
    }
  }
  if (b.rng.chance(0.3)) addDeskWithChair(b, true, false);
  // Rug at the foot or beside the bed.
  if (b.rng.chance(0.5)) {
    const V2 foot = frontOf(placed_bed.yaw);
    Item r = rug(b.rng, 1.2, std::max(1.3, bed.w + 0.6), 0.7, 1.2);
    if (b.onFloor(r, placed_bed.pos + foot * (bed.d / 2 + b.rng.uniform(0.05, 0.3) + r.d / 2),
                  placed_bed.yaw) < 0) {
      const Item side_rug = rug(b.rng, 1.2, 1.8, 0.6, 0.8);
      const V2 side = rotate({1, 0}, placed_bed.yaw) * b.rng.sign();
      b.onFloor(side_rug, placed_bed.pos + side * (bed.w / 2 + 0.05 + side_rug.d / 2) + foot * 0.3,
                placed_bed.yaw + kPi / 2);
    }
  }
  if (b.rng.chance(0.25)) b.inCorner(armchair(b.rng));
  if (b.rng.chance(0.25))
    b.inCorner(roundItem("laundry basket", b.rng.cm(0.38, 0.48), b.rng.cm(0.45, 0.6)));
  if (b.rng.chance(0.2))
    b.inCorner(item("chair", b.rng.cm(0.42, 0.5), b.rng.cm(0.45, 0.52), b.rng.cm(0.8, 0.95)));
  addFloorPlant(b, 0.3);
  decorateWalls(b, b.rng.integer(0, 1), 0.25, 0.2);
  addCeilingLight(b, 0.6);
  return true;
}

bool buildKitchen(Builder& b) {
  b.addDoor(0.9, 0.9);
  // The main run of units along the longest wall without the door, the sink under a window.
  int run_edge = -1;
  double longest = 0;
  for (int i = 0; i < static_cast<int>(b.room.edges.size()); ++i) {
    const bool door = std::count(b.door_edges.begin(), b.door_edges.end(), i) > 0;
    const double length = b.room.edges[i].length - (door ? 1.2 : 0);
    if (length > longest) longest = length, run_edge = i;
  }
  const bool window = b.rng.chance(0.6);
  if (window) b.addWindow(b.rng.cm(0.9, 1.4), b.rng.cm(1.0, 1.1), 2.2, run_edge);
  struct Unit {
    Item item;
    std::string role;  // base, sink, stove, fridge, dishwasher, tall
  };
  auto base = [&](double w) {
    Item it = item("base cabinet", w, 0.6, 0.9);
    it.inset_x = 0.02, it.inset_back = 0.02, it.inset_front = 0.03;
    return Unit{it, "base"};
  };
  std::vector<Unit> units;
  const bool fridge_first = b.rng.chance(0.5);
  Unit fridge{item("refrigerator", b.rng.cm(0.6, 0.75), b.rng.cm(0.63, 0.72), b.rng.cm(1.75, 2.0)),
              "fridge"};
  fridge.item.attributes = someOf(b.rng, {"white", "metal", "black"}, 0.5);
  if (fridge_first) units.push_back(fridge);
  units.push_back(base(b.rng.pick(std::vector<double>{0.4, 0.5, 0.6})));
  Unit stove{item("stove", 0.6, 0.6, 0.9), "stove"};
  stove.item.inset_x = stove.item.inset_back = stove.item.inset_front = 0.03;
  Unit sink{item("kitchen sink", b.rng.pick(std::vector<double>{0.8, 0.9, 1.0}), 0.6, 0.9), "sink"};
  sink.item.inset_x = sink.item.inset_back = 0.02, sink.item.inset_front = 0.03;
  const bool stove_first = b.rng.chance(0.5);
  units.push_back(stove_first ? stove : sink);
  units.push_back(base(b.rng.pick(std::vector<double>{0.6, 0.8})));
  units.push_back(stove_first ? sink : stove);
  const Unit dishwasher{item("dishwasher", 0.6, 0.6, 0.9), "dishwasher"};
  const bool want_dishwasher = b.rng.chance(0.6);
  if (want_dishwasher) units.push_back(dishwasher);
  for (int k = b.rng.integer(1, 3); k > 0; --k)
    units.push_back(base(b.rng.pick(std::vector<double>{0.4, 0.6, 0.8})));
  if (!fridge_first) units.push_back(fridge);
  // Lay the run from one end; units that do not fit are left out, the fridge kept if possible.
  const Edge& e = b.room.edges[run_edge];
  const bool from_start = b.rng.chance(0.5);
  double cursor = 0.01;
  std::vector<int> bases, placed_units;
  int stove_index = -1, sink_index = -1, fridge_index = -1, dishwasher_index = -1;
  for (const Unit& unit : units) {
    // Where a unit does not fit (a door, a window over a tall unit), skip ahead along the wall.
    int i = -1;
    double at = cursor;
    for (; at + unit.item.w <= e.length - 0.01 && i < 0; at += 0.1) {
      const double along = from_start ? at + unit.item.w / 2 : e.length - at - unit.item.w / 2;
      i = b.atWall(unit.item, run_edge, along, 0.01);
      if (i >= 0) break;
    }
    if (i < 0) continue;
    cursor = at + unit.item.w;
    placed_units.push_back(i);
    if (unit.role == "base") bases.push_back(i);
    if (unit.role == "stove") stove_index = i;
    if (unit.role == "sink") sink_index = i;
    if (unit.role == "fridge") fridge_index = i;
    if (unit.role == "dishwasher") dishwasher_index = i;
  }
  if (stove_index < 0 || sink_index < 0) return false;
  // A second run on the next wall round the corner (an L-shaped kitchen).
  if (b.rng.chance(0.45)) {
    const int next = from_start ? (run_edge + static_cast<int>(b.room.edges.size()) - 1) %
                                      static_cast<int>(b.room.edges.size())
                                : (run_edge + 1) % static_cast<int>(b.room.edges.size());
    const Edge& n = b.room.edges[next];
    double c2 = 0.02 + (fridge_first ? fridge.item.d : 0.6);  // clear of the first run's depth
    std::vector<Unit> second;
    if (want_dishwasher && dishwasher_index < 0) second.push_back(dishwasher);
    for (int k = b.rng.integer(2, 4); k > 0; --k) {
      second.push_back(b.rng.chance(0.15) ? Unit{item("kitchen cabinet", 0.6, 0.6, 2.1), "tall"}
                                          : base(b.rng.pick(std::vector<double>{0.4, 0.6, 0.8})));
    }
    for (const Unit& unit : second) {
      if (c2 + unit.item.w > n.length - 0.01) break;
      // The next edge ends (from_start) or begins at the corner it shares with the run.
      const double along = from_start ? n.length - c2 - unit.item.w / 2 : c2 + unit.item.w / 2;
      const int i = b.atWall(unit.item, next, along, 0.01);
      if (i < 0) break;
      c2 += unit.item.w;
      if (unit.role == "base") bases.push_back(i);
    }
  }
  // A fridge that did not fit in the run stands against another wall.
  if (fridge_index < 0) fridge_index = b.atWallRandom(fridge.item);
  if (fridge_index < 0) return false;
  // Wall cabinets over the base units and the sink, a hood over the stove.
  const double upper_bottom = b.rng.cm(1.42, 1.52);
  const double upper_h = std::min(b.rng.cm(0.6, 0.75), b.room.height_m - upper_bottom - 0.1);
  const bool uppers = b.rng.chance(0.85);
  for (int i : bases) {
    if (!uppers) break;
    const Placed& u = b.at(i);
    if (b.rng.chance(0.15)) continue;
    Item upper =
        item("wall cabinet", u.item.w, b.rng.pick(std::vector<double>{0.32, 0.35}), upper_h);
    if (b.onWallAbove(i, upper, 0, upper_bottom - u.item.h) >= 0) continue;
  }
  if (uppers && b.rng.chance(0.5)) {
    const Placed& u = b.at(sink_index);
    b.onWallAbove(sink_index, item("wall cabinet", u.item.w, 0.35, upper_h), 0,
                  upper_bottom - u.item.h);
  }
  if (b.rng.chance(0.7)) {
    b.onWallAbove(stove_index, item("range hood", 0.6, b.rng.cm(0.42, 0.5), b.rng.cm(0.3, 0.45)), 0,
                  b.rng.uniform(0.65, 0.75));
  }
  // On the counter.
  auto on_some_base = [&](const Item& it, double yaw) {
    for (int t = 0; t < 6 && !bases.empty(); ++t) {
      if (b.onRandom(b.rng.pick(bases), 0, it, yaw, 15) >= 0) return true;
    }
    return false;
  };
  if (b.rng.chance(0.6))
    on_some_base(item("microwave", b.rng.cm(0.45, 0.5), b.rng.cm(0.35, 0.4), b.rng.cm(0.26, 0.3)),
                 0);
  if (b.rng.chance(0.6))
    on_some_base(item("kettle", b.rng.cm(0.2, 0.23), b.rng.cm(0.15, 0.17), b.rng.cm(0.22, 0.26)),
                 b.rng.uniform(-0.5, 0.5));
  if (b.rng.chance(0.4))
    on_some_base(item("toaster", b.rng.cm(0.27, 0.32), b.rng.cm(0.16, 0.2), b.rng.cm(0.18, 0.21)),
                 0);
  if (b.rng.chance(0.4))
    on_some_base(
        item("coffee maker", b.rng.cm(0.2, 0.28), b.rng.cm(0.25, 0.3), b.rng.cm(0.3, 0.38)), 0);
  if (b.rng.chance(0.4))
    on_some_base(item("chopping board", b.rng.cm(0.35, 0.45), b.rng.cm(0.22, 0.3), 0.02),
                 b.rng.uniform(-0.3, 0.3));
  if (b.rng.chance(0.3))
    on_some_base(item("knife block", 0.12, b.rng.cm(0.15, 0.2), b.rng.cm(0.22, 0.3)), 0);
  if (b.rng.chance(0.25)) on_some_base(smallPlant(b.rng), 0);
  if (b.rng.chance(0.25)) on_some_base(roundItem("bottle", 0.08, b.rng.cm(0.25, 0.32)), 0);
  if (b.rng.chance(0.3))
    on_some_base(roundItem("bowl", b.rng.cm(0.18, 0.26), b.rng.cm(0.08, 0.12)), 0);
  if (b.rng.chance(0.5)) {
    const Item pot = b.rng.chance(0.6) ? roundItem("pot", b.rng.cm(0.2, 0.28), b.rng.cm(0.12, 0.18))
                                       : roundItem("pan", b.rng.cm(0.24, 0.3), 0.06);
    b.onTop(stove_index, pot);
  }
  if (b.rng.chance(0.4)) {
    Item soap = roundItem("soap", 0.07, b.rng.cm(0.15, 0.19));
    withLabel(soap, "soap dispenser");
    const Item& s = b.at(sink_index).item;
    b.on(sink_index, 0, soap,
         {b.rng.sign() * (s.w / 2 - s.inset_x - 0.05), s.d / 2 - s.inset_back - 0.05}, 0);
  }
  // A table with chairs, or an island with stools, in larger kitchens.
  const V2 centre = (b.room.min + b.room.max) * 0.5;
  const double roll = b.rng.uniform();
  if (roll < 0.5) {
    Item table = b.rng.chance(0.7) ? item("dining table", b.rng.cm(0.9, 1.3), b.rng.cm(0.7, 0.85),
                                          b.rng.cm(0.73, 0.76))
                                   : roundItem("dining table", b.rng.cm(0.8, 1.0), 0.75);
    if (!table.has_front) table.attributes = {"round"};
    if (b.rng.chance(0.4)) table.label = "kitchen table";
    table.inset_x = table.inset_back = table.inset_front = 0.02;
    for (int t = 0; t < 25; ++t) {
      // Away from the run: shift the centre off the run wall.
      const V2 at = centre + e.normal * b.rng.uniform(0.2, 0.6) +
                    V2{b.rng.uniform(-0.4, 0.4), b.rng.uniform(-0.4, 0.4)};
      const double yaw = yawFacing(e.normal) + (b.rng.chance(0.5) ? 0 : kPi / 2);
      const int ends = b.rng.integer(0, 2), around = b.rng.integer(2, 4);
      const size_t wanted = t < 12 ? static_cast<size_t>(table.has_front ? 2 + ends : around) : 2;
      const TableSet set =
          addTableWithChairs(b, table, at, yaw, !table.has_front, 1, ends, around, 0.9, -1, wanted);
      if (set.table < 0) continue;
      setPlaces(b, set, b.rng.pick(std::vector<double>{0.0, 0.0, 0.5}));
      if (b.rng.chance(0.3)) b.onRandom(set.table, 0, vase(b.rng), 0);
      if (b.rng.chance(0.3))
        b.onRandom(set.table, 0, roundItem("bowl", b.rng.cm(0.18, 0.24), 0.08), 0);
      if (b.rng.chance(0.15)) centrePieces(b, set.table, true);
      break;
    }
  } else if (roll < 0.72) {
    Item island = item("kitchen island", b.rng.cm(1.2, 1.8), b.rng.cm(0.8, 0.95), 0.9);
    island.inset_x = island.inset_back = island.inset_front = 0.03;
    for (int t = 0; t < 25; ++t) {
      const size_t mark = b.size();
      const V2 at = centre + e.normal * b.rng.uniform(0.0, 0.5) +
                    V2{b.rng.uniform(-0.3, 0.3), b.rng.uniform(-0.3, 0.3)};
      // The island's front faces away from the run, where the stools stand.
      const int i = b.onFloor(island, at, yawFacing(e.normal));
      if (i < 0) continue;
      int stools = 0;
      const int n = island.w >= 1.5 ? 3 : 2;
      for (int k = 0; k < n; ++k) {
        const Item stool = roundItem("bar stool", b.rng.cm(0.36, 0.42), b.rng.cm(0.65, 0.78));
        const double x = -island.w / 2 + island.w * (k + 0.5) / n;
        if (b.nearObject(i, stool, {x, -(island.d / 2 + 0.05 + stool.d / 2)}, kPi) >= 0) ++stools;
      }
      if (stools < 2) {
        b.truncate(mark);
        continue;
      }
      if (b.rng.chance(0.5)) b.onTop(i, roundItem("bowl", b.rng.cm(0.2, 0.28), 0.1));
      if (b.rng.chance(0.5)) b.onCeiling(pendantLamp(b.rng), b.at(i).pos, b.at(i).yaw);
      break;
    }
  }
  if (b.rng.chance(0.6)) b.inCorner(trashCan(b.rng));
  if (b.rng.chance(0.4)) b.onWallRandom(wallClock(b.rng), 1.7, 1.95);
  if (b.rng.chance(0.25)) b.onWallRandom(painting(b.rng, 0.3, 0.7), 1.2, 1.5);
  addCeilingLight(b, 0.6);
  return true;
}

bool buildBathroom(Builder& b) {
  b.addDoor(0.8, 0.75);
  if (b.rng.chance(0.6)) b.addWindow(b.rng.cm(0.5, 0.9), b.rng.cm(1.2, 1.4), 2.1);
  const double area = (b.room.max.x - b.room.min.x) * (b.room.max.y - b.room.min.y);
  // Bathing: a tub in a corner along a wall, or a shower in a corner, or both in big rooms.
  int tub = -1, shower = -1;
  const bool want_tub = b.rng.chance(area > 4.5 ? 0.75 : 0.45);
  if (want_tub) {
    Item bathtub = item("bathtub", b.rng.pick(std::vector<double>{1.5, 1.6, 1.7, 1.8}),
                        b.rng.cm(0.7, 0.8), b.rng.cm(0.52, 0.6));
    bathtub.inset_x = bathtub.inset_back = bathtub.inset_front = 0.02;
    bathtub.attributes = someOf(b.rng, {"white", "white", "ceramic"}, 0.4);
    for (int t = 0; t < 40 && tub < 0; ++t) {
      const int edge = b.rng.integer(0, static_cast<int>(b.room.edges.size()) - 1);
      const double length = b.room.edges[edge].length;
      if (length < bathtub.w + 0.02) continue;
      tub =
          b.atWall(bathtub, edge,
                   b.rng.chance(0.5) ? bathtub.w / 2 + 0.01 : length - bathtub.w / 2 - 0.01, 0.01);
    }
  }
  if (tub < 0 || (area > 6 && b.rng.chance(0.4))) {
    const double side = b.rng.pick(std::vector<double>{0.8, 0.9, 0.9, 1.0});
    shower = b.inCorner(item("shower", side, side, b.rng.cm(2.0, 2.1)));
  }
  if (tub < 0 && shower < 0) return false;
  // The toilet with its paper holder and brush.
  Item toilet = item("toilet", b.rng.cm(0.36, 0.4), b.rng.cm(0.62, 0.7), b.rng.cm(0.72, 0.8));
  toilet.attributes = someOf(b.rng, {"white", "ceramic"}, 0.3);
  const int wc = b.atWallRandom(toilet, {}, 0.01, 120);
  if (wc < 0) return false;
  const double paper_side = b.rng.sign();
  {
    const Placed& w = b.at(wc);
    const Item holder = item("toilet paper holder", b.rng.cm(0.13, 0.16), 0.09, 0.1);
    b.onWall(holder, w.edge,
             w.along - paper_side * (toilet.w / 2 + b.rng.uniform(0.1, 0.2) + holder.w / 2),
             b.rng.cm(0.6, 0.75));
  }
  if (b.rng.chance(0.5))
    b.besideAtWall(wc, roundItem("toilet brush", 0.1, b.rng.cm(0.35, 0.42)), -paper_side, 0.08);
  // The washbasin: on the wall or a vanity unit, a mirror or a mirror cabinet above.
  int basin = -1;
  const bool vanity = b.rng.chance(0.45);
  if (vanity) {
    Item unit = item("vanity", b.rng.pick(std::vector<double>{0.6, 0.8, 1.0, 1.2}),
                     b.rng.cm(0.45, 0.5), b.rng.cm(0.82, 0.88));
    unit.inset_x = 0.03, unit.inset_back = 0.02, unit.inset_front = 0.03;
    basin = b.atWallRandom(unit, {}, 0.01, 120);
  }
  if (basin < 0) {
    Item washbasin =
        item("washbasin", b.rng.cm(0.45, 0.6), b.rng.cm(0.35, 0.45), b.rng.cm(0.15, 0.2));
    washbasin.inset_x = 0.02, washbasin.inset_back = 0.01, washbasin.inset_front = 0.02;
    const double bottom = b.rng.cm(0.65, 0.7);
    for (int t = 0; t < 80 && basin < 0; ++t) {
      const int edge = b.rng.integer(0, static_cast<int>(b.room.edges.size()) - 1);
      const double length = b.room.edges[edge].length;
      if (length < washbasin.w + 0.3) continue;
      // The floor below it and in front of it must be free for a person standing at it.
      const double along = b.rng.uniform(washbasin.w / 2 + 0.1, length - washbasin.w / 2 - 0.1);
      const Edge& e = b.room.edges[edge];
      const double free_d = 0.55 + washbasin.d;
      if (!b.isFree(e.a + e.dir * along + e.normal * (free_d / 2), yawFacing(e.normal), washbasin.w,
                    free_d, 0.02, 0.6))
        continue;
      basin = b.onWall(washbasin, edge, along, bottom);
    }
  }
  if (basin < 0) return false;
  {
    const Placed& w = b.at(basin);
    const double top = w.z + w.item.h;
    const int edge = w.support == "wall" ? w.wall : w.edge;
    if (b.rng.chance(0.8)) {
      Item m = mirror(b.rng);
      m.w = std::min(m.w, w.item.w + 0.2);
      m.h = std::min(m.h, 0.8);
      b.onWall(m, edge, w.along, top + b.rng.uniform(0.2, 0.35));
    } else {
      Item cabinet = item("bathroom cabinet", std::min(0.6, w.item.w + 0.1), b.rng.cm(0.12, 0.18),
                          b.rng.cm(0.5, 0.7));
      withLabel(cabinet, "medicine cabinet");
      b.onWall(cabinet, edge, w.along, top + b.rng.uniform(0.3, 0.45));
    }
    const double back = w.item.d / 2 - w.item.inset_back - 0.045;
    if (b.rng.chance(0.6)) {
      Item soap = roundItem("soap", 0.07, b.rng.cm(0.12, 0.18));
      if (b.rng.chance(0.6)) withLabel(soap, "soap dispenser");
      b.on(basin, 0, soap, {w.item.w / 2 - w.item.inset_x - 0.04, back}, 0);
    }
    if (b.rng.chance(0.4))
      b.on(basin, 0, roundItem("cup", 0.07, 0.1), {-(w.item.w / 2 - w.item.inset_x - 0.04), back},
           0);
  }
  // A mat in front of the tub or shower.
  if (b.rng.chance(0.6)) {
    const int by = tub >= 0 ? tub : shower;
    const Placed& t = b.at(by);
    Item mat = item("bath mat", b.rng.cm(0.5, 0.8), b.rng.cm(0.4, 0.55), 0.01);
    mat.has_front = false;
    b.onFloor(mat,
              t.pos + frontOf(t.yaw) * (t.item.d / 2 + 0.03 + mat.d / 2) +
                  rotate({b.rng.uniform(-0.2, 0.2), 0}, t.yaw),
              t.yaw);
  }
  if (tub >= 0 && b.rng.chance(0.3)) {
    const Placed& t = b.at(tub);
    b.on(tub, 0, roundItem("bottle", 0.06, b.rng.cm(0.18, 0.24)),
         {t.item.w / 2 - t.item.inset_x - 0.04, t.item.d / 2 - t.item.inset_back - 0.04}, 0);
  }
  // On the walls and the floor that is left.
  if (b.rng.chance(0.7))
    b.onWallRandom(item("towel rack", b.rng.cm(0.45, 0.65), 0.1, b.rng.cm(0.05, 0.08)), 0.9, 1.2);
  if (b.rng.chance(0.3)) {
    Item radiator = item("radiator", b.rng.cm(0.45, 0.6), 0.1, b.rng.cm(0.8, 1.2));
    if (b.rng.chance(0.6)) withLabel(radiator, "towel radiator");
    b.onWallRandom(radiator, 0.15, 0.25);
  }
  if (b.rng.chance(0.3)) {
    Item cabinet =
        item("bathroom cabinet", b.rng.cm(0.3, 0.45), b.rng.cm(0.3, 0.35), b.rng.cm(0.8, 1.6));
    cabinet.inset_x = cabinet.inset_back = cabinet.inset_front = 0.02;
    const int c = b.atWallRandom(cabinet);
    if (c >= 0 && b.rng.chance(0.6))
      b.onTop(c, item("towel", b.rng.cm(0.25, 0.3), b.rng.cm(0.2, 0.25), b.rng.cm(0.06, 0.1)));
  }
  if (b.rng.chance(0.25)) {
    const int m = b.atWallRandom(item("washing machine", 0.6, 0.6, 0.85));
    if (m >= 0 && b.rng.chance(0.5)) b.onTop(m, roundItem("laundry basket", 0.4, 0.3));
  } else if (b.rng.chance(0.4)) {
    b.inCorner(roundItem("laundry basket", b.rng.cm(0.35, 0.45), b.rng.cm(0.45, 0.6)));
  }
  if (b.rng.chance(0.25)) {
    Item shelf = item("shelves", b.rng.cm(0.4, 0.6), 0.15, 0.02);
    withLabel(shelf, "wall shelf");
    shelf.inset_x = 0.01, shelf.inset_back = 0.005, shelf.inset_front = 0;
    const int s = b.onWallRandom(shelf, 1.3, 1.6);
    if (s >= 0) {
      for (int k = b.rng.integer(1, 3); k > 0; --k)
        b.onTop(s, roundItem("bottle", 0.06, b.rng.cm(0.12, 0.2)));
    }
  }
  if (b.rng.chance(0.35)) b.inCorner(roundItem("trash can", 0.22, 0.28));
  if (b.rng.chance(0.2)) b.inCorner(smallPlant(b.rng));
  addCeilingLight(b, 0.5);
  return true;
}

// ---------------------------------------------------------------------------------------------
// Output.

double round3(double v) { return std::round(v * 1000) / 1000 + 0.0; }
double round4(double v) { return std::round(v * 10000) / 10000 + 0.0; }

std::string idFor(const std::string& category, std::map<std::string, int>& counts) {
  std::string id = category;
  std::replace(id.begin(), id.end(), ' ', '-');
  return id + "-" + std::to_string(++counts[category]);
}

kb::SceneObject sceneObject(const Placed& p, const std::vector<std::string>& ids, size_t i) {
  kb::SceneObject o;
  o.id = ids[i];
  o.category = p.item.category;
  o.label = p.item.label;
  o.attributes = p.item.attributes;
  o.position_m = {round3(p.pos.x), round3(p.pos.y), round3(p.z)};
  o.yaw_rad = round4(wrapAngle(p.yaw));
  o.size_m = {round3(p.item.w), round3(p.item.d), round3(p.item.h)};
  o.has_front = p.item.has_front;
  o.support_parent = p.support == "object" ? ids[static_cast<size_t>(p.parent)] : p.support;
  if (p.support == "object") o.support_surface = p.surface;
  if (p.support == "wall") o.wall_index = p.wall;
  o.attachment = p.support == "wall"      ? kb::Side::Back
                 : p.support == "ceiling" ? kb::Side::Top
                                          : kb::Side::Bottom;
  return o;
}

/// A camera in a corner at eye height, looking at the middle of the room: the first corner,
/// from one the seed picks, where the eye is inside the room and not inside furniture.
kb::Camera cornerCamera(const Builder& b, uint64_t seed) {
  const std::vector<V2>& poly = b.room.polygon;
  const V2 mid = (b.room.min + b.room.max) * 0.5;
  V2 eye = mid;
  for (size_t k = 0; k < poly.size(); ++k) {
    const V2 corner = poly[(seed + k) % poly.size()];
    const V2 candidate = corner + (mid - corner) * (0.3 / norm(mid - corner));
    const bool blocked = std::any_of(b.objects.begin(), b.objects.end(), [&](const Placed& p) {
      return p.z < 1.7 && p.z + p.item.h > 1.5 && insideRect(candidate, b.footprint(p), 0.05);
    });
    if (insidePolygon(candidate, poly, 0) && !blocked) {
      eye = candidate;
      break;
    }
  }
  return {{round3(eye.x), round3(eye.y), 1.6}, {round3(mid.x), round3(mid.y), 0.8}, {0, 0, 1}, 60};
}

kb::Scene sceneOf(const std::string& id, const std::string& type, const Builder& b, uint64_t seed) {
  kb::Scene scene;
  scene.id = id;
  scene.scene_type = type;
  scene.room.name = b.room.name;
  for (const V2& p : b.room.polygon) scene.room.polygon.push_back({round3(p.x), round3(p.y)});
  scene.room.height_m = b.room.height_m;
  std::map<std::string, int> counts;
  std::vector<std::string> ids;
  for (const Placed& p : b.objects) ids.push_back(idFor(p.item.category, counts));
  for (size_t i = 0; i < b.objects.size(); ++i)
    scene.objects.push_back(sceneObject(b.objects[i], ids, i));
  scene.camera = cornerCamera(b, seed);
  scene.provenance.generator = "tools/make_default_scenes.cpp";
  scene.provenance.seed = static_cast<long long>(seed);
  scene.provenance.condition = "authored";
  return scene;
}

struct SceneType {
  std::string type, file_stem;
  std::vector<std::string> room_names;
  double w_lo, w_hi, d_lo, d_hi, l_shape;
  std::function<bool(Builder&)> build;
  int count;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_default_scenes <output folder>\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::error_code error;
  std::filesystem::create_directories(out, error);
  const std::vector<SceneType> types = {
      {"office",
       "office",
       {"office", "study", "home office"},
       2.8,
       4.8,
       2.6,
       4.2,
       0.15,
       buildOffice,
       9},
      {"dining room",
       "dining-room",
       {"dining room", "dining area"},
       3.4,
       5.2,
       3.2,
       4.6,
       0.1,
       buildDiningRoom,
       9},
      {"living room",
       "living-room",
       {"living room", "lounge", "sitting room"},
       4.0,
       6.2,
       3.6,
       5.4,
       0.25,
       buildLivingRoom,
       9},
      {"bedroom",
       "bedroom",
       {"bedroom", "master bedroom", "guest room", "kid's room"},
       3.0,
       4.8,
       3.0,
       4.4,
       0.1,
       buildBedroom,
       9},
      {"kitchen", "kitchen", {"kitchen"}, 3.0, 4.8, 2.7, 4.2, 0.15, buildKitchen, 9},
      {"bathroom",
       "bathroom",
       {"bathroom", "washroom", "en-suite"},
       1.8,
       3.2,
       1.9,
       3.4,
       0.0,
       buildBathroom,
       9},
  };
  int written = 0;
  for (size_t t = 0; t < types.size(); ++t) {
    const SceneType& type = types[t];
    for (int k = 1; k <= type.count; ++k) {
      bool done = false;
      for (int attempt = 0; attempt < 500 && !done; ++attempt) {
        const uint64_t seed = 100000 * (t + 1) + 1000 * k + attempt;
        Rng rng(seed);
        Room room = drawRoom(rng, rng.pick(type.room_names), type.w_lo, type.w_hi, type.d_lo,
                             type.d_hi, type.l_shape);
        Builder builder(std::move(room), rng);
        if (!type.build(builder)) continue;
        char stem[64];
        std::snprintf(stem, sizeof stem, "%s-%02d", type.file_stem.c_str(), k);
        std::ofstream file(out / (std::string(stem) + ".json"), std::ios::binary);
        file << kb::writeScene(sceneOf(stem, type.type, builder, seed));
        if (!file) {
          std::fprintf(stderr, "cannot write %s\n", (out / stem).c_str());
          return 1;
        }
        std::printf("%s: %zu objects (seed %llu)\n", stem, builder.objects.size(),
                    static_cast<unsigned long long>(seed));
        ++written;
        done = true;
      }
      if (!done) {
        std::fprintf(stderr, "%s %d: no layout found\n", type.type.c_str(), k);
        return 1;
      }
    }
  }
  std::printf("%d scenes written to %s\n", written, out.c_str());
  return 0;
}
