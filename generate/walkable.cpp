// The walkable floor as a 1 cm raster: a byte per cell for the eroded room, a coverer count
// per cell, and a component label per free cell. Obstacles are rasterised only over their own
// bounds, so the cost is the room's cell count plus the objects' grown footprints.
#include "generate/walkable.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace generate {

namespace {

/// Distance from a floor point to an oriented box's footprint (0 inside). [m]
double footprintDistance(const kb::OrientedBox& b, double x, double y) {
  const kb::Vec3 l = b.toLocal({x, y, b.bottom_centre.z});
  const double dx = std::max(std::abs(l.x) - b.size.x / 2, 0.0);
  const double dy = std::max(std::abs(l.y) - b.size.y / 2, 0.0);
  return std::hypot(dx, dy);
}

struct Grid {
  double x0 = 0, y0 = 0, cell = 0.01;
  int nx = 0, ny = 0;
  std::vector<unsigned char> room;   // inside the eroded room
  std::vector<unsigned short> covered;  // obstacles covering the cell
  std::vector<int> label;            // component of a free cell, -1 otherwise

  size_t at(int i, int j) const { return static_cast<size_t>(j) * nx + i; }
  double cx(int i) const { return x0 + (i + 0.5) * cell; }
  double cy(int j) const { return y0 + (j + 0.5) * cell; }
  bool free(size_t k) const { return room[k] && covered[k] == 0; }
  /// Cell index range [i0, i1] x [j0, j1] covering a world rectangle, clamped.
  void range(double xa, double ya, double xb, double yb, int& i0, int& j0, int& i1, int& j1) const {
    i0 = std::max(0, static_cast<int>(std::floor((xa - x0) / cell)));
    j0 = std::max(0, static_cast<int>(std::floor((ya - y0) / cell)));
    i1 = std::min(nx - 1, static_cast<int>(std::floor((xb - x0) / cell)));
    j1 = std::min(ny - 1, static_cast<int>(std::floor((yb - y0) / cell)));
  }
};

bool isObstacle(const BoxObject& o, const WalkableOptions& opt) {
  const double centre = o.box.bottom() + o.box.size.z / 2;
  if (centre >= opt.obstacle_max_centre_m) return false;
  const bool flat_cover = o.box.size.z <= opt.floor_covering_max_m && o.box.bottom() <= 0.01;
  return !flat_cover;
}

Grid rasteriseRoom(const SceneGeometry& g, const WalkableOptions& opt) {
  Grid grid;
  grid.cell = opt.cell_m;
  double xa = 1e300, ya = 1e300, xb = -1e300, yb = -1e300;
  for (const kb::Vec2& p : g.room) {
    xa = std::min(xa, p.x), ya = std::min(ya, p.y), xb = std::max(xb, p.x), yb = std::max(yb, p.y);
  }
  grid.x0 = xa, grid.y0 = ya;
  grid.nx = std::max(1, static_cast<int>(std::ceil((xb - xa) / grid.cell)));
  grid.ny = std::max(1, static_cast<int>(std::ceil((yb - ya) / grid.cell)));
  const size_t n = static_cast<size_t>(grid.nx) * grid.ny;
  grid.room.assign(n, 0);
  grid.covered.assign(n, 0);
  grid.label.assign(n, -1);
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const kb::Vec2 c{grid.cx(i), grid.cy(j)};
      grid.room[grid.at(i, j)] = kb::contains(g.room, c) &&
                                 kb::boundaryDistance(g.room, c) >= opt.walker_radius_m;
    }
  }
  return grid;
}

/// Calls f(cell index) for every cell within `radius` of the box's footprint.
template <typename F>
void forFootprintCells(const Grid& grid, const kb::OrientedBox& b, double radius, F f) {
  const double reach = std::hypot(b.size.x, b.size.y) / 2 + radius;
  int i0, j0, i1, j1;
  grid.range(b.bottom_centre.x - reach, b.bottom_centre.y - reach, b.bottom_centre.x + reach,
             b.bottom_centre.y + reach, i0, j0, i1, j1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (footprintDistance(b, grid.cx(i), grid.cy(j)) <= radius) f(grid.at(i, j));
}

/// Labels the 4-connected free components; returns the largest's label and cell count.
std::pair<int, size_t> labelComponents(Grid& grid, size_t& free_cells) {
  int next = 0, best = -1;
  size_t best_size = 0;
  free_cells = 0;
  std::vector<size_t> stack;
  for (size_t k = 0; k < grid.room.size(); ++k) {
    if (!grid.free(k) || grid.label[k] >= 0) continue;
    size_t size = 0;
    grid.label[k] = next;
    stack.push_back(k);
    while (!stack.empty()) {
      const size_t c = stack.back();
      stack.pop_back();
      ++size;
      const int i = static_cast<int>(c % grid.nx), j = static_cast<int>(c / grid.nx);
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; ++d) {
        const int a = i + di[d], b = j + dj[d];
        if (a < 0 || b < 0 || a >= grid.nx || b >= grid.ny) continue;
        const size_t m = grid.at(a, b);
        if (grid.free(m) && grid.label[m] < 0) {
          grid.label[m] = next;
          stack.push_back(m);
        }
      }
    }
    free_cells += size;
    if (size > best_size) best_size = size, best = next;
    ++next;
  }
  return {best, best_size};
}

/// Objects that may stand in front of `i` without blocking it (and it in front of them).
bool mayStandAt(const SceneGeometry& g, const std::vector<FloorRole>& roles, size_t seat,
                size_t other) {
  const BoxObject& s = g.objects[seat];
  const BoxObject& t = g.objects[other];
  if (roles[seat] == FloorRole::Seat && (roles[other] == FloorRole::Table || roles[other] == FloorRole::Desk)) {
    if (kb::footprintGap(s.box, t.box) <= 0) return true;
    const kb::Vec2 f = frontDirection(s.box);
    const kb::Vec3 a = boxCentre(s.box), b = boxCentre(t.box);
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
    if (len < 1e-9) return true;
    const double cosine = (f.x * dx + f.y * dy) / len;
    return cosine >= std::cos(45.0 * kb::kPi / 180) && kb::footprintGap(s.box, t.box) <= 0.6;
  }
  if (roles[seat] == FloorRole::Nightstand && roles[other] == FloorRole::Bed) {
    return kb::footprintGap(s.box, t.box) <= 0.5;
  }
  return false;
}

bool exempt(const SceneGeometry& g, const std::vector<FloorRole>& roles, size_t a, size_t b) {
  return a == b || mayStandAt(g, roles, a, b) || mayStandAt(g, roles, b, a);
}

/// Usable share of the strip outside side `side` (0 front -Y, 1 left -X, 2 right +X).
double stripShare(const Grid& grid, const SceneGeometry& g, const std::vector<FloorRole>& roles,
                  const std::vector<char>& obstacle, int largest, size_t self, int side,
                  const WalkableOptions& opt) {
  const kb::OrientedBox& b = g.objects[self].box;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  // Local outward normal and the side's half width.
  const double nxl = side == 0 ? 0 : (side == 1 ? -1 : 1), nyl = side == 0 ? -1 : 0;
  const double half = side == 0 ? b.size.x / 2 : b.size.y / 2;
  const double reach = side == 0 ? b.size.y / 2 : b.size.x / 2;
  const double d0 = reach + opt.strip_offset_m, d1 = d0 + opt.strip_depth_m;
  kb::OrientedBox strip;
  const double mid = (d0 + d1) / 2;
  strip.bottom_centre = {b.bottom_centre.x + c * nxl * mid - s * nyl * mid,
                         b.bottom_centre.y + s * nxl * mid + c * nyl * mid, 0};
  strip.yaw_rad = b.yaw_rad;
  strip.size = side == 0 ? kb::Vec3{2 * half, opt.strip_depth_m, 1}
                         : kb::Vec3{opt.strip_depth_m, 2 * half, 1};
  size_t total = 0, usable = 0;
  forFootprintCells(grid, strip, 0, [&](size_t k) {
    ++total;
    if (!grid.room[k]) return;
    if (largest >= 0 && grid.label[k] == largest) {
      ++usable;
      return;
    }
    if (grid.label[k] >= 0) return;  // free, but cut off from the main floor
    const double x = grid.cx(static_cast<int>(k % grid.nx)), y = grid.cy(static_cast<int>(k / grid.nx));
    for (size_t o = 0; o < g.objects.size(); ++o) {
      if (!obstacle[o] || footprintDistance(g.objects[o].box, x, y) > opt.walker_radius_m) continue;
      if (!exempt(g, roles, self, o)) return;
    }
    ++usable;
  });
  return total > 0 ? static_cast<double>(usable) / total : 0;
}

/// stripShare on the floor as it is with the obstacles that `self` is exempt from taken away
/// (metrics.md: a seat and the table it serves do not block each other, so a pocket of floor
/// that only the desk cuts off is floor for the desk's chair); -1 when there are none.
double shareWithoutPartners(const Grid& grid, const SceneGeometry& g, const std::vector<FloorRole>& roles,
                            const std::vector<char>& obstacle, size_t self, int side,
                            const WalkableOptions& opt) {
  Grid alone = grid;
  bool any = false;
  for (size_t p = 0; p < g.objects.size(); ++p) {
    if (p == self || !obstacle[p] || !exempt(g, roles, self, p)) continue;
    any = true;
    forFootprintCells(alone, g.objects[p].box, opt.walker_radius_m, [&](size_t k) {
      if (alone.covered[k] > 0 && alone.covered[k] < 0xffff) --alone.covered[k];
    });
  }
  if (!any) return -1;
  size_t free_cells = 0;
  const int largest = labelComponents(alone, free_cells).first;
  return stripShare(alone, g, roles, obstacle, largest, self, side, opt);
}

void findDoorReach(const Grid& grid, const SceneGeometry& g, const std::vector<FloorRole>& roles,
                   int largest, WalkableFloor& out) {
  for (size_t o = 0; o < g.objects.size(); ++o) {
    if (roles[o] != FloorRole::Door) continue;
    out.has_door = true;
    bool reached = false;
    forFootprintCells(grid, g.objects[o].box, 0.35, [&](size_t k) {
      if (largest >= 0 && grid.label[k] == largest) reached = true;
    });
    if (reached) return;
  }
  out.door_reached = !out.has_door;
}

}  // namespace

WalkableFloor walkableFloor(const SceneGeometry& g, const std::vector<FloorRole>& roles,
                            const WalkableOptions& opt) {
  WalkableFloor out;
  const size_t n = g.objects.size();
  if (g.room.size() < 3 || roles.size() != n) {
    for (size_t i = 0; i < n && i < roles.size(); ++i)
      if (roles[i] == FloorRole::UsedFromFront || roles[i] == FloorRole::Desk ||
          roles[i] == FloorRole::Bed || roles[i] == FloorRole::Seat)
        out.access.push_back({static_cast<int>(i), 1, true});
    return out;
  }
  Grid grid = rasteriseRoom(g, opt);
  std::vector<char> obstacle(n, 0);
  for (size_t o = 0; o < n; ++o) {
    obstacle[o] = isObstacle(g.objects[o], opt);
    if (!obstacle[o]) continue;
    forFootprintCells(grid, g.objects[o].box, opt.walker_radius_m, [&](size_t k) {
      if (grid.covered[k] < 0xffff) ++grid.covered[k];
    });
  }
  size_t free_cells = 0;
  const auto [largest, largest_cells] = labelComponents(grid, free_cells);
  const double cell_area = opt.cell_m * opt.cell_m;
  out.free_area_m2 = free_cells * cell_area;
  out.largest_area_m2 = largest_cells * cell_area;
  out.navigability = free_cells > 0 ? static_cast<double>(largest_cells) / free_cells : 0;
  findDoorReach(grid, g, roles, largest, out);
  if (!out.door_reached) out.navigability = 0;

  for (size_t o = 0; o < n; ++o) {
    const FloorRole r = roles[o];
    if (r != FloorRole::UsedFromFront && r != FloorRole::Desk && r != FloorRole::Bed &&
        r != FloorRole::Seat)
      continue;
    if (g.objects[o].box.bottom() > 0.1) continue;  // not used from the floor
    double share = 0;
    const std::vector<int> sides = r == FloorRole::Bed ? std::vector<int>{1, 2} : std::vector<int>{0};
    for (int side : sides) share = std::max(share, stripShare(grid, g, roles, obstacle, largest, o, side, opt));
    for (size_t k = 0; k < sides.size() && share < 0.5; ++k)
      share = std::max(share, shareWithoutPartners(grid, g, roles, obstacle, o, sides[k], opt));
    out.access.push_back({static_cast<int>(o), share, share >= 0.5});
  }
  return out;
}

}  // namespace generate
