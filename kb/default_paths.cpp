// Default paths: environment first, then the installed layout found from the running
// program's own location (/proc/self/exe), then the build and source paths CMake compiled in.
// The same object code serves the build tree and an installed prefix (cmake --install copies
// the binaries), so the choice is made at run time.
#include "kb/default_paths.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace kb {

namespace fs = std::filesystem;

namespace {

std::string fromEnv(const char* name) {
  const char* value = std::getenv(name);
  return (value && *value) ? std::string(value) : std::string();
}

bool pathExists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// The folder of the running program, or "" when /proc is not there.
fs::path programDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

// $XDG_DATA_HOME/sceneseer, or ~/.local/share/sceneseer.
fs::path userDataDir() {
  std::string xdg = fromEnv("XDG_DATA_HOME");
  if (!xdg.empty()) return fs::path(xdg) / "sceneseer";
  std::string home = fromEnv("HOME");
  return fs::path(home.empty() ? "." : home) / ".local/share/sceneseer";
}

}  // namespace

std::string installedShareDir() {
  static const std::string share = [] {
    fs::path dir = programDir();
    if (dir.empty()) return std::string();
    fs::path candidate = (dir / SCENESEER_BIN_TO_SHARE).lexically_normal();
    return pathExists(candidate / "data" / "taxonomy.tsv") ? candidate.string() : std::string();
  }();
  return share;
}

std::string defaultKbPath() {
  if (std::string env = fromEnv("SCENESEER_KB"); !env.empty()) return env;
  const std::string share = installedShareDir();
  if (share.empty()) return SCENESEER_DEFAULT_KB;
  fs::path user = userDataDir() / "default.kb";
  if (pathExists(user)) return user.string();
  fs::path shared = fs::path(share) / "default.kb";
  return pathExists(shared) ? shared.string() : user.string();
}

std::string defaultKbHelp() {
  return "Default KB: " + defaultKbPath() +
         " (override with --kb or $SCENESEER_KB; an installed tool uses "
         "$XDG_DATA_HOME/sceneseer/default.kb, else PREFIX/share/sceneseer/default.kb when only "
         "that exists; docs/tools.md, Default paths)";
}

std::string dataDir() {
  if (std::string env = fromEnv("SCENESEER_DATA"); !env.empty()) return env;
  if (std::string share = installedShareDir(); !share.empty()) return share + "/data";
  if (pathExists(SCENESEER_DATA_DIR)) return SCENESEER_DATA_DIR;
  return SCENESEER_INSTALL_SHARE_DIR "/data";
}

std::string defaultCatalogDir() {
  std::string env = fromEnv("SCENESEER_CATALOGS");
  return env.empty() ? std::string("/usr/share/sweethome3d/furniture") : env;
}

std::string projectVersion() { return SCENESEER_VERSION; }

std::string versionText(const std::string& tool) {
  return tool + " (SceneSeer) " + projectVersion() + "\ndata: " + dataDir() +
         "\ndefault KB: " + defaultKbPath();
}

}  // namespace kb
