// Names of the enumerations in model_record.h, as stored in the KB and printed by the tools.
#include "kb/model_record.h"

namespace kb {

namespace {
constexpr const char* kSideNames[] = {"bottom", "top", "front", "back", "left", "right"};
}

const char* sideName(Side side) { return kSideNames[static_cast<int>(side)]; }

std::optional<Side> sideFromName(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kSideNames[i]) return static_cast<Side>(i);
  }
  return std::nullopt;
}

const char* modelSourceName(ModelSource source) {
  switch (source) {
    case ModelSource::Sh3fCatalog: return "sh3f";
    case ModelSource::Folder: return "folder";
    case ModelSource::Procedural: return "procedural";
  }
  return "unknown";
}

}  // namespace kb
