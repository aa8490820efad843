// What the KB knows about one 3D model: identity, provenance, size, canonical frame and the
// results of geometry analysis (support surfaces, attachment side, colour and material words).
//
// The record is the contract between kbuild (which fills it from a catalog and mesh analysis)
// and every KB reader (which gets it back from SQLite). All lengths are metres in the model's
// canonical frame (see geometry.h): origin at the bottom centre, +Z up, front towards -Y.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "kb/geometry.h"

namespace kb {

/// A side of a model's bounding box, in the canonical frame (front = -Y, right = +X).
enum class Side { Bottom, Top, Front, Back, Left, Right };

/// "bottom", "top", ...; and back. sideFromName returns nullopt for an unknown word.
const char* sideName(Side side);
std::optional<Side> sideFromName(const std::string& name);

/// An upward-facing horizontal region where things can rest (a table top, a shelf, a seat).
struct SupportSurface {
  /// 0 for the lowest surface of the model, increasing upwards.
  int order = 0;
  /// Height of the surface above the model's bottom. [Units: m]
  double height_m = 0;
  /// Outline in the model's XY plane, counter-clockwise. [Units: m]
  Polygon2 polygon;
  /// Area actually covered by the region (can be less than the polygon's). [Units: m^2]
  double area_m2 = 0;
  /// Free height above the surface, up to the model's own geometry; infinity when open above.
  double clearance_m = std::numeric_limits<double>::infinity();
  /// True when the model's own geometry covers the surface (a shelf inside a bookcase).
  bool interior = false;
};

/// Where a model came from.
enum class ModelSource { Sh3fCatalog, Folder, Procedural };
const char* modelSourceName(ModelSource source);

struct ModelRecord {
  std::string id;        ///< Stable id, e.g. "sh3f:Scopia#bed1" or "proc:book".
  std::string name;      ///< Catalog name, e.g. "Desk lamp".
  std::string category;  ///< Leaf category in the project taxonomy, e.g. "desk lamp".
  std::string category_how;      ///< How the category was found: override, curated, wordnet...
  std::string catalog_category;  ///< The source catalog's own category ("Lights"), may be empty.
  std::vector<std::string> tags;
  std::string creator;
  std::string license;
  ModelSource source = ModelSource::Sh3fCatalog;
  std::string source_path;  ///< Catalog file or folder the model came from.
  std::string content_hash; ///< Hash of every input byte the record was derived from.

  /// Extent along X (width), Y (depth), Z (height) in the canonical frame. [Units: m]
  Vec3 size_m;
  /// Catalog elevation of the bottom above the floor (wall cabinets, washbasins). [Units: m]
  double elevation_m = 0;
  bool door_or_window = false;

  std::vector<SupportSurface> surfaces;  ///< Ordered bottom to top.
  Side attachment = Side::Bottom;        ///< The side that touches the model's support.
  bool wall_piece = false;               ///< Hangs on or is set into a wall.
  std::vector<std::string> colours;      ///< Colour words, most area first.
  std::vector<std::string> materials;    ///< Material words (wood, metal, glass...).

  std::string mesh_path;  ///< GLB in the model store, relative to the KB file's folder.
  Box3 bbox;              ///< Bounding box of the canonical mesh. [Units: m]
  int triangle_count = 0;  ///< Of the stored mesh, after repair.

  /// The mesh repair at import (kbuild/mesh_repair.h): triangles as loaded, vertices welded,
  /// degenerate and duplicate faces dropped, faces flipped to agree with their neighbours,
  /// and faces kept as separate geometry because the halfedge structure refused them.
  int source_triangle_count = 0;
  int vertices_welded = 0;
  int faces_dropped = 0;
  int faces_flipped = 0;
  int nonmanifold_faces = 0;

  /// The decimated GLB collision tests use, relative to the KB file's folder; empty when the
  /// mesh is light enough to serve itself. Its bounds equal the mesh's.
  std::string collision_mesh_path;
  /// Triangles of the mesh collision tests use (triangle_count when there is no separate one).
  int collision_triangle_count = 0;

  /// The check of the model against its category's corpus priors (kbuild, model_check.h):
  /// the category its name gave, the verdict ("" unchecked, "ok", "recategorised", "kept
  /// out") and why. Kept-out models are never offered by searches or category listings.
  std::string named_category;
  std::string fit;
  std::string fit_note;
  bool keptOut() const { return fit == "kept out"; }
};

}  // namespace kb
