// Colour words: the vocabulary's nearest reference (pure and near colours), area weighting,
// texture means, transparency, and the vocabulary file's format.
#include "kbuild/colour_naming.h"

#include <gtest/gtest.h>
#include <stb/stb_image_write.h>

#include <fstream>

#include "kbuild/test_meshes.h"

namespace kbuild {
namespace {

std::array<float, 3> rgb255(int r, int g, int b) { return {r / 255.0f, g / 255.0f, b / 255.0f}; }

TEST(ColourVocabulary, PureColoursGetTheirOwnWords) {
  const ColourVocabulary vocabulary = ColourVocabulary::builtin();
  EXPECT_EQ(vocabulary.nearest(rgb255(255, 0, 0)), "red");
  EXPECT_EQ(vocabulary.nearest(rgb255(255, 165, 0)), "orange");
  EXPECT_EQ(vocabulary.nearest(rgb255(255, 255, 0)), "yellow");
  EXPECT_EQ(vocabulary.nearest(rgb255(0, 128, 0)), "green");
  EXPECT_EQ(vocabulary.nearest(rgb255(0, 0, 255)), "blue");
  EXPECT_EQ(vocabulary.nearest(rgb255(128, 0, 128)), "purple");
  EXPECT_EQ(vocabulary.nearest(rgb255(255, 192, 203)), "pink");
  EXPECT_EQ(vocabulary.nearest(rgb255(139, 69, 19)), "brown");
  EXPECT_EQ(vocabulary.nearest(rgb255(245, 222, 179)), "beige");
  EXPECT_EQ(vocabulary.nearest(rgb255(0, 0, 0)), "black");
  EXPECT_EQ(vocabulary.nearest(rgb255(255, 255, 255)), "white");
  EXPECT_EQ(vocabulary.nearest(rgb255(128, 128, 128)), "gray");
}

TEST(ColourVocabulary, NearColoursGetTheNearestWord) {
  const ColourVocabulary vocabulary = ColourVocabulary::builtin();
  EXPECT_EQ(vocabulary.nearest(rgb255(139, 0, 0)), "red");   // dark red
  EXPECT_EQ(vocabulary.nearest(rgb255(128, 0, 32)), "red");  // burgundy
  const std::string tan = vocabulary.nearest(rgb255(210, 180, 140));
  EXPECT_TRUE(tan == "beige" || tan == "brown") << tan;
  EXPECT_EQ(vocabulary.nearest(rgb255(0, 0, 128)), "blue");      // navy, not purple
  EXPECT_EQ(vocabulary.nearest(rgb255(93, 67, 45)), "brown");    // walnut
  EXPECT_EQ(vocabulary.nearest(rgb255(169, 169, 169)), "gray");  // dark gray (CSS)
  EXPECT_EQ(vocabulary.nearest({0.8f, 0.8f, 0.8f}), "white");    // exporters' white, Kd 0.8
  EXPECT_EQ(vocabulary.nearest(rgb255(54, 69, 79)), "gray");     // charcoal
  EXPECT_EQ(vocabulary.nearest(rgb255(15, 15, 18)), "black");
  EXPECT_EQ(vocabulary.nearest(rgb255(250, 250, 245)), "white");
  EXPECT_EQ(vocabulary.nearest(rgb255(34, 139, 34)), "green");   // forest green
  EXPECT_EQ(vocabulary.nearest(rgb255(255, 105, 180)), "pink");  // hot pink
}

TEST(ColourVocabulary, OutOfRangeChannelsAreClamped) {
  const ColourVocabulary vocabulary = ColourVocabulary::builtin();
  EXPECT_EQ(vocabulary.nearest({2.0f, -1.0f, -1.0f}), "red");
}

TEST(ColourVocabulary, DataFileMatchesTheBuiltInTable) {
  auto loaded = ColourVocabulary::load(std::string(SCENESEER_DATA_DIR) + "/colours.tsv");
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const ColourVocabulary builtin = ColourVocabulary::builtin();
  EXPECT_EQ(loaded->referenceCount(), builtin.referenceCount());
  EXPECT_EQ(loaded->words(), builtin.words());
  EXPECT_EQ(builtin.words().size(), 12u);
  for (int r = 0; r < 256; r += 17) {
    for (int g = 0; g < 256; g += 17) {
      for (int b = 0; b < 256; b += 17) {
        ASSERT_EQ(loaded->nearest(rgb255(r, g, b)), builtin.nearest(rgb255(r, g, b)))
            << r << " " << g << " " << b;
      }
    }
  }
}

TEST(ColourVocabulary, ParsesCommentsBlankLinesAndRepeatedWords) {
  auto vocabulary = ColourVocabulary::parse(
      "# a comment\n\nred\t255\t0\t0\r\nred\t128\t0\t0\nblue\t0\t0\t255\n", "inline");
  ASSERT_TRUE(vocabulary.ok()) << vocabulary.error().message;
  EXPECT_EQ(vocabulary->referenceCount(), 3u);
  EXPECT_EQ(vocabulary->words(), (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(vocabulary->nearest(rgb255(120, 10, 10)), "red");
}

TEST(ColourVocabulary, RejectsMalformedLinesWithTheirLocation) {
  auto spaces = ColourVocabulary::parse("red\t255\t0\t0\nblue 0 0 255\n", "colours.tsv");
  ASSERT_FALSE(spaces.ok());
  EXPECT_NE(spaces.error().message.find("colours.tsv:2:"), std::string::npos)
      << spaces.error().message;
  EXPECT_FALSE(ColourVocabulary::parse("red\t256\t0\t0\n", "x").ok());
  EXPECT_FALSE(ColourVocabulary::parse("red\t255\t0\n", "x").ok());
  EXPECT_FALSE(ColourVocabulary::parse("red\t255\t0\t0\t1\n", "x").ok());
  EXPECT_FALSE(ColourVocabulary::parse("\t255\t0\t0\n", "x").ok());
  EXPECT_FALSE(ColourVocabulary::parse("red\t2x5\t0\t0\n", "x").ok());
  auto empty = ColourVocabulary::parse("# nothing\n", "empty.tsv");
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("empty.tsv"), std::string::npos);
  auto missing = ColourVocabulary::load("/nonexistent/colours.tsv");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/colours.tsv"), std::string::npos);
}

// A mesh of boxes, one material per box.
kb::Mesh boxesWithMaterials(const std::vector<std::pair<kb::Vec3, kb::Material>>& boxes) {
  kb::Mesh mesh;
  double x = 0;
  for (size_t k = 0; k < boxes.size(); ++k) {
    mesh.materials.push_back(boxes[k].second);
    kb::Vec3 size = boxes[k].first;
    test::appendBox(mesh, {x, 0, 0}, {x + size.x, size.y, size.z}, static_cast<uint32_t>(k));
    x += size.x + 0.1;
  }
  return mesh;
}

TEST(NameColours, AreaWeightingPutsTheLargestColourFirstAndDropsSmallParts) {
  const ColourVocabulary vocabulary = ColourVocabulary::builtin();
  kb::Mesh mostly_white = boxesWithMaterials({
      {{1.0, 1.0, 1.0}, test::plainMaterial("white", {0.95f, 0.95f, 0.95f})},
      {{0.2, 0.2, 0.2}, test::plainMaterial("red", {0.8f, 0.1f, 0.1f})},
  });
  EXPECT_EQ(nameColours(mostly_white, vocabulary), (std::vector<std::string>{"white"}));

  kb::Mesh white_and_red = boxesWithMaterials({
      {{1.0, 1.0, 1.0}, test::plainMaterial("white", {0.95f, 0.95f, 0.95f})},
      {{0.8, 0.8, 0.8}, test::plainMaterial("red", {0.8f, 0.1f, 0.1f})},
  });
  EXPECT_EQ(nameColours(white_and_red, vocabulary), (std::vector<std::string>{"white", "red"}));
}

TEST(NameColours, MaterialsOfOneWordAddUp) {
  // Two browns of 30% each beat one 40% white.
  kb::Mesh mesh = boxesWithMaterials({
      {{0.4, 1.0, 1.0}, test::plainMaterial("white", {0.95f, 0.95f, 0.95f})},
      {{0.3, 1.0, 1.0}, test::plainMaterial("oak", rgb255(120, 70, 30))},
      {{0.3, 1.0, 1.0}, test::plainMaterial("walnut", rgb255(93, 67, 45))},
  });
  auto words = nameColours(mesh, ColourVocabulary::builtin());
  ASSERT_FALSE(words.empty());
  EXPECT_EQ(words.front(), "brown");
}

TEST(NameColours, AtMostThreeWordsAndAlwaysOneWhenNoneReachesTheShare) {
  std::vector<std::pair<kb::Vec3, kb::Material>> boxes;
  const char* names[] = {"red", "green", "blue", "yellow", "white", "black"};
  const std::array<float, 3> colours[] = {rgb255(255, 0, 0),     rgb255(0, 128, 0),
                                          rgb255(0, 0, 255),     rgb255(255, 255, 0),
                                          rgb255(255, 255, 255), rgb255(0, 0, 0)};
  for (int k = 0; k < 6; ++k) {
    boxes.push_back({{1.0 + 0.05 * (6 - k), 1.0, 1.0}, test::plainMaterial(names[k], colours[k])});
  }
  auto words = nameColours(boxesWithMaterials(boxes), ColourVocabulary::builtin());
  EXPECT_EQ(words, (std::vector<std::string>{"red"}));  // each ~17%: only the largest

  ColourNamingOptions options;
  options.min_share = 0.1;
  words = nameColours(boxesWithMaterials(boxes), ColourVocabulary::builtin(), options);
  EXPECT_EQ(words, (std::vector<std::string>{"red", "green", "blue"}));
}

TEST(NameColours, TextureMeanTintsTheBaseColour) {
  kb::Material textured = test::plainMaterial("wood", {1.0f, 1.0f, 1.0f});
  textured.texture_mean = rgb255(120, 70, 30);
  textured.has_texture_mean = true;
  kb::Mesh mesh = boxesWithMaterials({{{1, 1, 1}, textured}});
  EXPECT_EQ(nameColours(mesh, ColourVocabulary::builtin()), (std::vector<std::string>{"brown"}));
  mesh.materials[0].has_texture_mean = false;  // the mean is ignored when not set
  EXPECT_EQ(nameColours(mesh, ColourVocabulary::builtin()), (std::vector<std::string>{"white"}));
}

void appendPng(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<unsigned char>*>(context);
  out->insert(out->end(), static_cast<unsigned char*>(data), static_cast<unsigned char*>(data) + size);
}

TEST(NameColours, ATextureAtlasCountsOnlyTheTexelsTheUvsUse) {
  // A 64 x 16 atlas: the left quarter orange, the rest grey. The box's UVs all fall in the
  // orange quarter, so the box is orange although the texture's mean is grey.
  std::vector<unsigned char> pixels(64 * 16 * 3);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 64; ++x) {
      const bool orange = x < 16;
      unsigned char* p = &pixels[(y * 64 + x) * 3];
      p[0] = orange ? 240 : 128, p[1] = orange ? 130 : 128, p[2] = orange ? 30 : 128;
    }
  }
  std::vector<unsigned char> png;
  ASSERT_NE(stbi_write_png_to_func(appendPng, &png, 64, 16, 3, pixels.data(), 64 * 3), 0);
  kb::Material atlas = test::plainMaterial("atlas", {1.0f, 1.0f, 1.0f});
  atlas.texture_bytes = png;
  atlas.texture_mean = rgb255(156, 142, 126);  // the whole image's mean: greyish
  atlas.has_texture_mean = true;
  kb::Mesh mesh = boxesWithMaterials({{{1, 1, 1}, atlas}});
  mesh.uvs.clear();
  for (size_t i = 0; i < mesh.vertexCount(); ++i) {
    mesh.uvs.push_back(0.02f + 0.2f * static_cast<float>(i % 3) / 2);  // u in [0.02, 0.22]
    mesh.uvs.push_back(0.1f + 0.8f * static_cast<float>(i % 2));
  }
  EXPECT_EQ(nameColours(mesh, ColourVocabulary::builtin()), (std::vector<std::string>{"orange"}));
  mesh.uvs.clear();  // without UVs the whole image's mean is all there is
  EXPECT_NE(nameColours(mesh, ColourVocabulary::builtin()), (std::vector<std::string>{"orange"}));
}

TEST(NameVisibleColours, HiddenPartsDoNotCount) {
  // An orange cabinet with a black box inside it: by area both, to the eye orange only.
  kb::Mesh mesh;
  mesh.materials = {test::plainMaterial("shell", rgb255(240, 130, 30)), test::plainMaterial("inner", rgb255(20, 20, 20))};
  test::appendBox(mesh, {-0.5, -0.5, 0}, {0.5, 0.5, 1}, 0);
  test::appendBox(mesh, {-0.45, -0.45, 0.05}, {0.45, 0.45, 0.95}, 1);
  EXPECT_EQ(nameColours(mesh, ColourVocabulary::builtin()), (std::vector<std::string>{"orange", "black"}));
  EXPECT_EQ(nameVisibleColours(mesh, ColourVocabulary::builtin()), (std::vector<std::string>{"orange"}));
}

TEST(NameColours, GlassIsSkippedUnlessItIsAllThereIs) {
  kb::Material glass = test::plainMaterial("glass", rgb255(150, 200, 230));
  glass.opacity = 0.2f;
  kb::Mesh table = boxesWithMaterials({
      {{1.5, 1.5, 0.02}, glass},
      {{0.1, 0.1, 0.7}, test::plainMaterial("legs", rgb255(20, 20, 20))},
  });
  EXPECT_EQ(nameColours(table, ColourVocabulary::builtin()), (std::vector<std::string>{"black"}));
  kb::Mesh vase = boxesWithMaterials({{{0.2, 0.2, 0.4}, glass}});
  EXPECT_EQ(nameColours(vase, ColourVocabulary::builtin()), (std::vector<std::string>{"blue"}));
}

TEST(NameColours, MeshWithoutMaterialsOrAreaHasNoColours) {
  EXPECT_TRUE(nameColours(kb::Mesh{}, ColourVocabulary::builtin()).empty());
  kb::Mesh mesh = test::makeBox({1, 1, 1});
  mesh.materials.clear();
  EXPECT_TRUE(nameColours(mesh, ColourVocabulary::builtin()).empty());
}

}  // namespace
}  // namespace kbuild
