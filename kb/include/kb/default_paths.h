// Where the tools find things when the user does not say: the default KB, the curated data
// folder, the Sweet Home 3D catalogs, and the share folder of an installed SceneSeer.
// Environment variables override everything, so a tool can always be pointed elsewhere
// without flags.
//
// Two layouts. A tool that runs from an installed prefix (its folder's ../share/sceneseer
// holds data/taxonomy.tsv) uses that share folder, wherever the prefix was moved to. Anything
// else (the build tree, the tests) uses the paths CMake compiled in, as before: the source
// tree's data/ and the build's kb/default.kb. docs/tools.md ("Default paths") states the rules.
#pragma once

#include <string>

namespace kb {

/// PREFIX/share/sceneseer when the running program is installed (found from /proc/self/exe;
/// the folder holds data/, schema/ and, when it was built, studio/), else "".
std::string installedShareDir();

/// The KB a tool uses without --kb: $SCENESEER_KB if set; else, in the build tree, the KB the
/// set-up builds (build/kb/default.kb); else, for an installed tool, the first of
/// $XDG_DATA_HOME/sceneseer/default.kb (~/.local/share/... when XDG_DATA_HOME is unset) and
/// PREFIX/share/sceneseer/default.kb that exists, or the XDG path when neither does (where
/// `kbuild models` then writes it).
std::string defaultKbPath();
/// The tools' --help footer: "Default KB: PATH", how to override it, and the rule an installed
/// tool follows.
std::string defaultKbHelp();
/// $SCENESEER_DATA if set; else PREFIX/share/sceneseer/data for an installed tool; else the
/// project's data/ folder when it exists; else the data folder of the configured install
/// prefix (a program of its own that links the installed library).
std::string dataDir();
/// Folder of the Debian sweethome3d-furniture catalogs ($SCENESEER_CATALOGS overrides).
std::string defaultCatalogDir();
/// The project version from CMake, e.g. "0.1.0".
std::string projectVersion();
/// What `TOOL --version` prints: "TOOL (SceneSeer) 0.1.0" and, a line each, the data folder
/// and the default KB the tool would use (no newline at the end).
std::string versionText(const std::string& tool);

}  // namespace kb
