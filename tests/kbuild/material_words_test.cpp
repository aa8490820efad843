// Material words: the vocabulary reader and whole-word matching in names, tags and material
// names.
#include "kbuild/material_words.h"

#include <gtest/gtest.h>

#include "kbuild/test_meshes.h"

namespace kbuild {
namespace {

const std::string kMaterialsPath = std::string(SCENESEER_DATA_DIR) + "/materials.tsv";

MaterialVocabulary realVocabulary() {
  auto v = MaterialVocabulary::load(kMaterialsPath);
  EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().message);
  return v.ok() ? std::move(v).value() : MaterialVocabulary{};
}

using Words = std::vector<std::string>;

TEST(MaterialWords, RealVocabularyHasTheCanonicalMaterials) {
  MaterialVocabulary v = realVocabulary();
  for (const char* material : {"wood", "metal", "glass", "fabric", "leather", "plastic", "stone",
                               "ceramic", "wicker", "paper"}) {
    EXPECT_EQ(v.canonical(material), material);
  }
  EXPECT_EQ(v.canonical("Oak"), "wood");
  EXPECT_EQ(v.canonical("wooden"), "wood");
  EXPECT_EQ(v.canonical("aluminum"), "metal");
  EXPECT_EQ(v.canonical("aluminium"), "metal");
  EXPECT_EQ(v.canonical("porcelain"), "ceramic");
  EXPECT_EQ(v.canonical("rattan"), "wicker");
  EXPECT_EQ(v.canonical("marble"), "stone");
  EXPECT_EQ(v.canonical("cushions"), "fabric");
  EXPECT_EQ(v.canonical("glasses"), "glass");
  EXPECT_FALSE(v.canonical("table"));
}

TEST(MaterialWords, FindsWholeWordsInNamesAndTags) {
  MaterialVocabulary v = realVocabulary();
  EXPECT_EQ(materialWords(v, "Wooden teak table", {}, {}), Words{"wood"});
  EXPECT_EQ(materialWords(v, "Glass table", {"Dining"}, {}), Words{"glass"});
  EXPECT_EQ(materialWords(v, "Iron bed", {"Double"}, {}), Words{"metal"});
  EXPECT_EQ(materialWords(v, "Chair with cushion", {"Seat"}, {}), Words{"fabric"});
  EXPECT_EQ(materialWords(v, "Rattan sofa", {}, {}), Words{"wicker"});
  EXPECT_EQ(materialWords(v, "Concrete bench", {}, {}), Words{"stone"});
  EXPECT_EQ(materialWords(v, "Table", {"Blend Swap", "Plastic"}, {}), Words{"plastic"});
  EXPECT_TRUE(materialWords(v, "Sunglasses", {}, {}).empty());  // not "glass"
  EXPECT_TRUE(materialWords(v, "Woodpecker", {}, {}).empty());
  EXPECT_TRUE(materialWords(v, "Sofa 3 seats", {"Couch"}, {}).empty());
}

TEST(MaterialWords, SplitsMaterialNamesOnNonLettersAndCamelCase) {
  EXPECT_EQ(splitMaterialName("Wood_Oak_1"), (Words{"wood", "oak"}));
  EXPECT_EQ(splitMaterialName("metal_chrome"), (Words{"metal", "chrome"}));
  EXPECT_EQ(splitMaterialName("DarkWood02"), (Words{"dark", "wood"}));
  EXPECT_EQ(splitMaterialName("__54_54_54"), Words{});
  MaterialVocabulary v = realVocabulary();
  EXPECT_EQ(materialWords(v, "Chair", {}, {"Wood_Oak_1", "metal_chrome", "Material.001"}),
            (Words{"wood", "metal"}));
  EXPECT_EQ(materialWords(v, "Lamp", {}, {"lampshadeFabric", "BaseMetal"}),
            (Words{"fabric", "metal"}));
}

TEST(MaterialWords, OrdersByFirstAppearanceWithoutRepeats) {
  MaterialVocabulary v = realVocabulary();
  EXPECT_EQ(materialWords(v, "Oak and glass table", {"Wood", "Steel"},
                          {"glass_top", "wood_legs", "leather_seat"}),
            (Words{"wood", "glass", "metal", "leather"}));
}

kb::Mesh twoBoxes(const char* big_name, float big_opacity, const char* small_name) {
  kb::Mesh mesh;
  mesh.materials.push_back(test::plainMaterial(big_name, {0.5f, 0.4f, 0.3f}));
  mesh.materials[0].opacity = big_opacity;
  mesh.materials.push_back(test::plainMaterial(small_name, {0.7f, 0.7f, 0.7f}));
  test::appendBox(mesh, {-0.5, -0.2, 0}, {0.5, 0.2, 2}, 0);
  test::appendBox(mesh, {-0.01, -0.01, 0}, {0.01, 0.01, 0.02}, 1);  // a screw
  return mesh;
}

TEST(MaterialWords, GlassNeedsASeeThroughMaterial) {
  const MaterialVocabulary v = realVocabulary();
  EXPECT_EQ(materialWords(v, "Bookcase", {}, twoBoxes("Wood_glass_shelf", 1.0f, "x"), false), (Words{"wood"}));
  EXPECT_EQ(materialWords(v, "Bookcase", {}, twoBoxes("Wood_glass_shelf", 0.3f, "x"), false), (Words{"wood", "glass"}));
  EXPECT_EQ(materialWords(v, "Glass bookcase", {}, twoBoxes("paint", 1.0f, "x"), false), (Words{}));
}

TEST(MaterialWords, TinyPartsAndLivingNamesDoNotCount) {
  const MaterialVocabulary v = realVocabulary();
  EXPECT_EQ(materialWords(v, "Cupboard", {}, twoBoxes("paint_white", 1.0f, "chrome_screw"), false), (Words{}));
  EXPECT_EQ(materialWords(v, "Copper beech", {}, twoBoxes("leaves", 1.0f, "x"), true), (Words{}));
  EXPECT_EQ(materialWords(v, "Copper lamp", {}, twoBoxes("leaves", 1.0f, "x"), false), (Words{"metal"}));
}

TEST(MaterialWords, ParsesInlineVocabulary) {
  auto v = MaterialVocabulary::parse("# c\nwood\toak, Pine\n\nmetal\tsteel\n", "inline");
  ASSERT_TRUE(v.ok()) << v.error().message;
  EXPECT_EQ(v->materials(), (Words{"wood", "metal"}));
  EXPECT_EQ(v->canonical("pine"), "wood");
  EXPECT_EQ(v->canonical("metal"), "metal");
}

TEST(MaterialWords, RejectsMalformedVocabularyNamingTheLine) {
  auto no_tab = MaterialVocabulary::parse("wood\toak\nmetal steel\n", "m.tsv");
  ASSERT_FALSE(no_tab.ok());
  EXPECT_NE(no_tab.error().message.find("m.tsv:2:"), std::string::npos) << no_tab.error().message;
  auto twice = MaterialVocabulary::parse("wood\toak\nmetal\toak\n", "m.tsv");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().message.find("m.tsv:2:"), std::string::npos);
  EXPECT_NE(twice.error().message.find("'oak' already denotes 'wood'"), std::string::npos);
  auto phrase = MaterialVocabulary::parse("metal\tstainless steel\n", "m.tsv");
  ASSERT_FALSE(phrase.ok());
  EXPECT_NE(phrase.error().message.find("m.tsv:1:"), std::string::npos);
  auto repeated = MaterialVocabulary::parse("wood\toak\nwood\tpine\n", "m.tsv");
  EXPECT_FALSE(repeated.ok());
  EXPECT_FALSE(MaterialVocabulary::load("/nonexistent/materials.tsv").ok());
}

}  // namespace
}  // namespace kbuild
