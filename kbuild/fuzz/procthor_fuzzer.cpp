// libFuzzer target for the ProcTHOR readers: the input's first line is an asset database
// (asset-database.json), the rest houses in JSON Lines; when the first line is no database,
// the whole input is read as houses over a fixed small database. Checks that reading never
// crashes or hangs and that an error has a message. Built by scripts/fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "kbuild/procthor_reader.h"

namespace {

const kbuild::ProcthorAssets& fixedAssets() {
  static const kbuild::ProcthorAssets assets = [] {
    auto parsed = kbuild::ProcthorAssets::parse(
        R"({"DiningTable": [{"assetId": "Table_1", "boundingBox": {"x": 1.2, "y": 0.75, "z": 0.8}}],)"
        R"( "Laptop": [{"assetId": "Laptop_1", "boundingBox": {"x": 0.3, "y": 0.02, "z": 0.2}}]})",
        "fixed-assets.json");
    if (!parsed) std::abort();
    return std::move(parsed).value();
  }();
  return assets;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t newline = input.find('\n');
  kbuild::ImportIssues issues;
  auto assets = kbuild::ProcthorAssets::parse(input.substr(0, newline), "fuzz-assets.json");
  if (!assets && assets.error().message.empty()) std::abort();
  if (assets && newline != std::string::npos) {
    (void)kbuild::readProcthorJsonl(input.substr(newline + 1), "fuzz.jsonl", *assets, issues);
  } else {
    (void)kbuild::readProcthorJsonl(input, "fuzz.jsonl", fixedAssets(), issues);
  }
  return 0;
}
