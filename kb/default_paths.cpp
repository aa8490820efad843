// Compiled-in defaults (from CMake) with environment overrides.
#include "kb/default_paths.h"

#include <cstdlib>

namespace kb {

namespace {
std::string fromEnv(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return (value && *value) ? std::string(value) : std::string(fallback);
}
}  // namespace

std::string defaultKbPath() { return fromEnv("SCENESEER_KB", SCENESEER_DEFAULT_KB); }
std::string dataDir() { return fromEnv("SCENESEER_DATA", SCENESEER_DATA_DIR); }
std::string defaultCatalogDir() {
  return fromEnv("SCENESEER_CATALOGS", "/usr/share/sweethome3d/furniture");
}
std::string projectVersion() { return SCENESEER_VERSION; }

}  // namespace kb
