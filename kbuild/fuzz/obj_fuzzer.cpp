// libFuzzer target for the OBJ loader: the input up to the first NUL byte is the OBJ file,
// the rest its material library (model.mtl), both served from memory through a FileSource.
// Checks that loading never crashes or hangs, that an error has a message, and that a loaded
// mesh's indices are in range. Built by scripts/fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <map>
#include <string>

#include "kbuild/file_source.h"
#include "kbuild/obj_loader.h"

namespace {

class MemorySource : public kbuild::FileSource {
 public:
  explicit MemorySource(std::map<std::string, std::string> files) : files_(std::move(files)) {}
  kb::Result<std::vector<unsigned char>> read(const std::string& path) const override {
    auto normal = kbuild::normaliseSourcePath(path);
    auto it = normal ? files_.find(*normal) : files_.end();
    if (it == files_.end()) return kb::fail("no file '" + path + "' in memory");
    return std::vector<unsigned char>(it->second.begin(), it->second.end());
  }
  bool exists(const std::string& path) const override {
    auto normal = kbuild::normaliseSourcePath(path);
    return normal && files_.count(*normal);
  }
  std::string describe() const override { return "memory"; }

 private:
  std::map<std::string, std::string> files_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  MemorySource source({{"model.obj", input.substr(0, nul)},
                       {"model.mtl", nul == std::string::npos ? "" : input.substr(nul + 1)}});
  std::vector<std::string> warnings;
  auto mesh = kbuild::loadObj(source, "model.obj", &warnings);
  if (!mesh) {
    if (mesh.error().message.empty()) std::abort();
    return 0;
  }
  const size_t vertices = mesh->positions.size() / 3;
  for (uint32_t index : mesh->indices) {
    if (index >= vertices) std::abort();
  }
  return 0;
}
