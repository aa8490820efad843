// libFuzzer target for the model folder manifest: any bytes as models.json in a scratch
// folder that also holds a.obj, so that entries naming it get past the file check. Checks
// that reading never crashes or hangs, that an error has a message, and that every entry read
// has an id and a file. Built by scripts/fuzz.sh.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "kbuild/folder_manifest.h"

namespace {

const std::string& scratch() {
  static const std::string dir = [] {
    char pattern[] = "/tmp/manifest-fuzz-XXXXXX";
    if (!mkdtemp(pattern)) std::abort();
    std::ofstream(std::string(pattern) + "/a.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    return std::string(pattern);
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(scratch() + "/models.json", std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  kbuild::ImportIssues issues;
  auto entries = kbuild::readFolderManifest(scratch(), issues);
  if (!entries) {
    if (entries.error().message.empty()) std::abort();
    return 0;
  }
  for (const kbuild::CatalogEntry& e : *entries) {
    if (e.id.empty() || e.model_entry.empty()) std::abort();
  }
  return 0;
}
