// Simple models the project authors itself for common indoor categories the Sweet Home 3D
// catalogs lack or cover badly (monitors, computer mice and keyboards, books, paintings,
// mirrors, pillows, sandwiches, small bowls, a computer tower, a floor lamp...).
//
// Each model is built from boxes, cylinders and tubes with believable proportions and plain
// colours, flat-shaded, and comes with a catalog entry like any imported model, so that the
// importer treats it the same way (analysis, GLB, KB record). The set is fixed: same ids, same
// geometry on every run.
#pragma once

#include <string>
#include <vector>

#include "kbuild/catalog_entry.h"
#include "kb/mesh.h"

namespace kbuild {

struct ProceduralModel {
  /// id "proc:<name>" (e.g. "proc:book-red"), source Procedural, creator "sceneseer
  /// project", license "CC0-1.0"; width/depth/height are the mesh's extents, up_axis "z" and
  /// front_axis "-y" (the mesh is already canonical), elevation set for wall pieces.
  CatalogEntry entry;
  /// Already canonical: metres, +Z up, front -Y, origin at the bottom centre of its bounding
  /// box. Flat shading: every face has its own vertices; normals per vertex, no UVs; one
  /// material index per triangle; every part is a closed surface.
  kb::Mesh mesh;
  /// A category of data/taxonomy.tsv (name, not synonym).
  std::string category;
};

/// The project's procedural models, in a fixed order.
std::vector<ProceduralModel> proceduralModels();

}  // namespace kbuild
