// A small KB with real GLB meshes for generate's tests: coloured boxes standing in for a dining
// table (with a support surface on top), a chair, a cup, a plate, a lamp and a painting, a
// taxonomy with a synonym, and a size prior for chairs. Written through SQL (kb/kb_fixture.h)
// and kb's model-store writer (kb/gltf.h), so the tests need neither kbuild nor the Debian
// catalogs.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"

namespace gentest {

/// Writes a GLB holding one box of the given canonical size (width, depth, height) with its
/// bottom centre at the origin, in the given base colour (+Y up, as the model store).
void writeBoxGlb(const std::string& path, kb::Vec3 size, std::array<double, 3> colour);

/// One box of a multi-part model: its bottom centre and size in the canonical frame. [m]
struct BoxPart {
  kb::Vec3 bottom_centre;
  kb::Vec3 size;
};
/// Writes a GLB of several boxes (a desk: a top and four legs), one material.
void writePartsGlb(const std::string& path, const std::vector<BoxPart>& parts,
                   std::array<double, 3> colour);

/// Model ids of the fixture KB.
inline constexpr const char* kTable = "test:table";  ///< dining table 1.2 x 0.8 x 0.75, brown
inline constexpr const char* kChair = "test:chair";  ///< chair 0.5 x 0.5 x 0.9, red
inline constexpr const char* kCup = "test:cup";      ///< cup 0.1 x 0.1 x 0.1, white
inline constexpr const char* kPlate = "test:plate";  ///< plate 0.25 x 0.25 x 0.02, white
inline constexpr const char* kLamp = "test:lamp";    ///< desk lamp 0.2 x 0.2 x 0.4, red, metal
inline constexpr const char* kPainting = "test:painting";  ///< painting 0.8 x 0.03 x 0.6, blue

/// Writes the fixture KB into `dir` (models/ beside it) and returns its path.
std::string writeModelKb(const std::string& dir);

/// Opens the fixture KB written into a fresh temporary folder.
struct ModelKb {
  kbtest::TempDir dir;
  std::unique_ptr<kb::KnowledgeBase> kb;
  ModelKb();
};

}  // namespace gentest
