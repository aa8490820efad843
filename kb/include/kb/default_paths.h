// Where the tools find things when the user does not say: the default KB, the curated data
// folder, and the Sweet Home 3D catalogs. Environment variables override the compiled-in
// defaults so that an installed tool can be pointed elsewhere without flags.
#pragma once

#include <string>

namespace kb {

/// $SCENESEER_KB if set, else the KB the set-up builds (build/kb/default.kb).
std::string defaultKbPath();
/// $SCENESEER_DATA if set, else the project's data/ folder.
std::string dataDir();
/// Folder of the Debian sweethome3d-furniture catalogs.
std::string defaultCatalogDir();
/// The project version, e.g. "0.1.0".
std::string projectVersion();

}  // namespace kb
