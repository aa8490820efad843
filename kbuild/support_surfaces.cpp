// findSupportSurfaces: vertical ray sampling, per-ray classification of crossings, region
// growing (see support_surfaces.h for the method and its reasons).
//
// Workload: about 820 catalog models of up to ~200k triangles, each analysed once per import
// on one of two cores. Costs are the BVH build, the part analysis (linear) and one Embree
// traversal per grid cell (every crossing collected by a filter, not by re-casting), so a
// typical model takes a few milliseconds.
#include "kbuild/support_surfaces.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "kbuild/polygon_hull.h"
#include "kb/raycast.h"
#include "mesh_parts.h"

namespace kbuild {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
using kb::kPi;
// Crossings of one part closer than this along a ray are one crossing (doubled faces, edges).
constexpr double kSameCrossing_m = 1e-4;
// A vertical ray can only meet a vertical triangle edge-on; such grazing hits are noise.
constexpr double kGrazingNormalZ = 1e-3;

// The XY sampling grid: cells tile the footprint exactly, rays go through cell centres.
struct Grid {
  double x0 = 0, y0 = 0;  // corner of cell (0, 0)
  double cx = 0, cy = 0;  // cell size along X and Y
  int nx = 0, ny = 0;
  double centreX(int i) const { return x0 + (i + 0.5) * cx; }
  double centreY(int j) const { return y0 + (j + 0.5) * cy; }
  size_t cellCount() const { return static_cast<size_t>(nx) * static_cast<size_t>(ny); }
};

Grid makeGrid(const kb::Box3& box, const SurfaceOptions& options) {
  kb::Vec3 size = box.size();
  double longer = std::max(size.x, size.y);
  double cell = longer / std::max(1, options.target_cells_along);
  cell = std::clamp(cell, options.min_cell_m, std::max(options.min_cell_m, options.max_cell_m));
  constexpr double kMaxCellsAlong = 1024;
  cell = std::max(cell, longer / kMaxCellsAlong);
  Grid grid;
  grid.nx = std::max(1, static_cast<int>(std::ceil(size.x / cell - 1e-9)));
  grid.ny = std::max(1, static_cast<int>(std::ceil(size.y / cell - 1e-9)));
  grid.cx = size.x / grid.nx;
  grid.cy = size.y / grid.ny;
  grid.x0 = box.min.x;
  grid.y0 = box.min.y;
  return grid;
}

// A support sample: one grid cell's crossing with free air above.
struct Sample {
  uint32_t cell;
  double z;
  double gap;  // free height above, infinity when open
};

// One crossing of a ray, as the classification sees it.
struct Crossing {
  double z;
  double normal_z;
  uint32_t part;
  bool two_sided = false;  // met twice with opposite normals (a doubled face)
  bool underside = false;
};

// Classifies the crossings of one vertical ray and appends its support samples. Keeps
// per-part scratch state between rays to avoid reallocation.
class ColumnClassifier {
 public:
  ColumnClassifier(const MeshParts& parts, const SurfaceOptions& options)
      : parts_(parts),
        options_(options),
        cos_max_slope_(std::cos(std::clamp(options.max_slope_deg, 0.0, 89.0) * kPi / 180.0)),
        count_(parts.partCount(), 0),
        inside_(parts.partCount(), 0) {}

  void classify(const std::vector<kb::RayHit>& hits, double origin_z, uint32_t cell,
                std::vector<Sample>& samples) {
    // Crossings top to bottom, grazing hits dropped, repeated crossings of a part merged.
    crossings_.clear();
    for (const kb::RayHit& hit : hits) {
      if (std::abs(hit.normal_z) < kGrazingNormalZ) continue;
      Crossing c{origin_z - hit.distance_m, hit.normal_z, parts_.triangle_part[hit.triangle]};
      bool repeated = false;
      for (size_t j = crossings_.size(); j-- > 0;) {
        if (crossings_[j].z - c.z >= kSameCrossing_m) break;
        if (crossings_[j].part == c.part) {
          if ((crossings_[j].normal_z > 0) != (c.normal_z > 0)) crossings_[j].two_sided = true;
          repeated = true;
          break;
        }
      }
      if (!repeated) crossings_.push_back(c);
    }
    // A closed part crossed an even number of times alternates in / out along the ray.
    for (const Crossing& c : crossings_) {
      if (count_[c.part]++ == 0) touched_.push_back(c.part);
    }

    int inside_count = 0;
    for (size_t k = 0; k < crossings_.size(); ++k) {
      Crossing& c = crossings_[k];
      const bool air_above = inside_count == 0;
      const double gap = k == 0 ? kInfinity : crossings_[k - 1].z - c.z;
      const bool parity = parts_.part_closed[c.part] && count_[c.part] % 2 == 0;
      bool top = false;
      if (parity) {
        if (inside_[c.part] == 0) {
          inside_[c.part] = 1;
          ++inside_count;
          top = air_above;
        } else {
          inside_[c.part] = 0;
          --inside_count;
        }
      } else {
        top = air_above && !c.underside;
      }
      if (!top) continue;
      if (std::abs(c.normal_z) >= cos_max_slope_ && gap >= options_.min_clearance_m) {
        samples.push_back(Sample{cell, c.z, gap});
      }
      // A sheet just below the top of something is that slab's underside; so is a sheet
      // somewhat further below a top sheet when the two face opposite ways (the two sides of
      // one shell, whichever way it is wound; stacked shelves face the same way).
      if (k + 1 < crossings_.size()) {
        Crossing& below = crossings_[k + 1];
        const bool below_parity = parts_.part_closed[below.part] && count_[below.part] % 2 == 0;
        const double thickness = c.z - below.z;
        const bool facing_apart =
            !parity && !c.two_sided && !below.two_sided && (c.normal_z > 0) != (below.normal_z > 0);
        if (!below_parity && (thickness <= options_.slab_thickness_m ||
                              (facing_apart && thickness <= options_.max_shell_thickness_m))) {
          below.underside = true;
        }
      }
    }

    for (uint32_t part : touched_) {
      count_[part] = 0;
      inside_[part] = 0;
    }
    touched_.clear();
  }

 private:
  const MeshParts& parts_;
  const SurfaceOptions& options_;
  double cos_max_slope_;
  std::vector<uint32_t> count_;
  std::vector<uint8_t> inside_;
  std::vector<uint32_t> touched_;
  std::vector<Crossing> crossings_;
};

double median(std::vector<double>& values) {
  if (values.empty()) return 0;
  size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  double lower = *std::max_element(values.begin(), values.begin() + mid);
  if (std::isinf(upper)) return upper;  // half or more open: treat as open
  return 0.5 * (lower + upper);
}

double diameter(const kb::Polygon2& polygon) {
  double best = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    for (size_t j = i + 1; j < polygon.size(); ++j) {
      double dx = polygon[i].x - polygon[j].x, dy = polygon[i].y - polygon[j].y;
      best = std::max(best, dx * dx + dy * dy);
    }
  }
  return std::sqrt(best);
}

}  // namespace

kb::Result<std::vector<kb::SupportSurface>> findSupportSurfaces(const kb::Mesh& canonical_mesh,
                                                                const SurfaceOptions& options) {
  auto caster = kb::RayCaster::build(canonical_mesh);
  if (!caster) return kb::fail("support surfaces: " + caster.error().message);
  std::vector<kb::SupportSurface> surfaces;
  if (canonical_mesh.triangleCount() == 0) return surfaces;
  const kb::Box3 box = canonical_mesh.bounds();
  const kb::Vec3 size = box.size();
  if (!(size.x > 0) || !(size.y > 0)) return surfaces;

  // Sample: one downward ray per grid cell, crossings classified into support samples.
  const MeshParts parts = findMeshParts(canonical_mesh);
  const Grid grid = makeGrid(box, options);
  const double margin = 0.05 + 0.01 * size.z;
  const double origin_z = box.max.z + margin;
  const double max_dist = size.z + 2 * margin;
  std::vector<Sample> samples;
  std::vector<uint32_t> cell_begin(grid.cellCount() + 1, 0);
  {
    ColumnClassifier classifier(parts, options);
    std::vector<kb::RayHit> hits;
    for (int j = 0; j < grid.ny; ++j) {
      for (int i = 0; i < grid.nx; ++i) {
        uint32_t cell = static_cast<uint32_t>(j * grid.nx + i);
        cell_begin[cell] = static_cast<uint32_t>(samples.size());
        caster->allHits({grid.centreX(i), grid.centreY(j), origin_z}, {0, 0, -1}, max_dist, hits);
        classifier.classify(hits, origin_z, cell, samples);
      }
    }
    cell_begin[grid.cellCount()] = static_cast<uint32_t>(samples.size());
  }

  // Group: flood fill over cells within a few steps, linking samples of similar height.
  const double cell_min = std::min(grid.cx, grid.cy);
  const int reach = 1 + static_cast<int>(std::floor(std::max(0.0, options.max_gap_m) / cell_min));
  std::vector<std::pair<int, int>> offsets;
  for (int dj = -reach; dj <= reach; ++dj) {
    for (int di = -reach; di <= reach; ++di) {
      if ((di != 0 || dj != 0) && std::abs(di) + std::abs(dj) <= reach) offsets.push_back({di, dj});
    }
  }
  std::vector<uint8_t> visited(samples.size(), 0);
  std::vector<uint32_t> region, queue;
  std::vector<uint32_t> cell_stamp(grid.cellCount(), 0);
  std::vector<int> row_min(grid.ny), row_max(grid.ny);
  std::vector<uint32_t> row_stamp(grid.ny, 0);
  uint32_t stamp = 0;
  std::vector<double> heights, gaps;
  std::vector<kb::Vec2> corners;
  for (uint32_t seed = 0; seed < samples.size(); ++seed) {
    if (visited[seed]) continue;
    region.clear();
    queue.assign(1, seed);
    visited[seed] = 1;
    while (!queue.empty()) {
      uint32_t s = queue.back();
      queue.pop_back();
      region.push_back(s);
      int i = static_cast<int>(samples[s].cell % grid.nx);
      int j = static_cast<int>(samples[s].cell / grid.nx);
      for (auto [di, dj] : offsets) {
        int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= grid.nx || nj >= grid.ny) continue;
        uint32_t ncell = static_cast<uint32_t>(nj * grid.nx + ni);
        for (uint32_t t = cell_begin[ncell]; t < cell_begin[ncell + 1]; ++t) {
          if (!visited[t] && std::abs(samples[t].z - samples[s].z) <= options.height_tolerance_m) {
            visited[t] = 1;
            queue.push_back(t);
          }
        }
      }
    }

    // Measure: covered cells, outline from each row's extreme cells, medians.
    ++stamp;
    size_t cell_count = 0;
    heights.clear();
    gaps.clear();
    std::vector<int> rows;
    for (uint32_t s : region) {
      heights.push_back(samples[s].z);
      gaps.push_back(samples[s].gap);
      uint32_t cell = samples[s].cell;
      if (cell_stamp[cell] != stamp) {
        cell_stamp[cell] = stamp;
        ++cell_count;
      }
      int i = static_cast<int>(cell % grid.nx), j = static_cast<int>(cell / grid.nx);
      if (row_stamp[j] != stamp) {
        row_stamp[j] = stamp;
        row_min[j] = row_max[j] = i;
        rows.push_back(j);
      } else {
        row_min[j] = std::min(row_min[j], i);
        row_max[j] = std::max(row_max[j], i);
      }
    }
    const double area = static_cast<double>(cell_count) * grid.cx * grid.cy;
    if (area < options.min_area_m2) continue;
    const double height = median(heights) - box.min.z;
    if (height < options.min_height_m) continue;
    corners.clear();
    for (int j : rows) {
      double y_lo = grid.y0 + j * grid.cy, y_hi = y_lo + grid.cy;
      double x_lo = grid.x0 + row_min[j] * grid.cx, x_hi = grid.x0 + (row_max[j] + 1) * grid.cx;
      corners.push_back({x_lo, y_lo});
      corners.push_back({x_lo, y_hi});
      corners.push_back({x_hi, y_lo});
      corners.push_back({x_hi, y_hi});
    }
    kb::Polygon2 hull = convexHull(corners);
    double extent = diameter(hull);
    if (extent <= 0 || area / extent < options.min_width_m) continue;

    kb::SupportSurface surface;
    surface.height_m = height;
    surface.polygon = std::move(hull);
    surface.area_m2 = area;
    surface.clearance_m = median(gaps);
    surface.interior = std::isfinite(surface.clearance_m);
    surfaces.push_back(std::move(surface));
  }

  // Order bottom to top; at equal heights the larger first.
  std::sort(surfaces.begin(), surfaces.end(),
            [](const kb::SupportSurface& a, const kb::SupportSurface& b) {
              if (a.height_m != b.height_m) return a.height_m < b.height_m;
              return a.area_m2 > b.area_m2;
            });
  for (size_t k = 0; k < surfaces.size(); ++k) surfaces[k].order = static_cast<int>(k);
  return surfaces;
}

}  // namespace kbuild
