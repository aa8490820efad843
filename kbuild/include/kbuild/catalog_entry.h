// One model as a catalog describes it, before its mesh is loaded: the common output of the
// Sweet Home 3D catalog reader and of the user-folder manifest reader.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kb/model_record.h"

namespace kbuild {

struct CatalogEntry {
  std::string id;            ///< Catalog id ("Scopia#bed1"); for folders, the manifest's id.
  std::string name;          ///< "Desk lamp".
  std::string category;      ///< The catalog's category ("Living room", "Lights"...).
  std::vector<std::string> tags;
  std::string creator;
  std::string license;
  std::string model_entry;   ///< Path of the OBJ/glTF inside the archive or folder.
  kb::ModelSource source = kb::ModelSource::Sh3fCatalog;
  std::string source_path;   ///< The .sh3f file or the folder.
  int line = 0;              ///< Line of the entry's first key in the properties or manifest.

  /// Target size: width along X, depth along Y (the source's Z), height along the up axis.
  /// [Units: m] Zero means "keep the mesh's own size" (folder models without a size).
  double width_m = 0, depth_m = 0, height_m = 0;
  double elevation_m = 0;
  /// Height where things dropped on top rest, or negative when the catalog gives none. [m]
  double drop_on_top_m = -1;
  /// Row-major 3x3 rotation applied to the source mesh (in its own +Y-up frame) first.
  std::optional<std::array<double, 9>> model_rotation;
  bool door_or_window = false;
  bool movable = true;
  /// For folders: the source mesh's up axis ("y" or "z") and front ("+z", "-y", ...).
  std::string up_axis = "y";
  std::string front_axis = "+z";
};

}  // namespace kbuild
