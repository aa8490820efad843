// Category mapping: the rules on small inline taxonomies, the real catalog names against the
// real data/ tables, the override table reader and the default exclusions.
#include "kbuild/category_mapper.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "kb/taxonomy_file.h"
#include "kb/wordnet.h"

namespace kbuild {
namespace {

namespace fs = std::filesystem;
using How = CategoryMatch::How;

const std::string kDataDir = SCENESEER_DATA_DIR;
const char* kCatalogDir = "/usr/share/sweethome3d/furniture";

const WordNet* wordNetOrNull() {
  auto wn = WordNet::instance();
  return wn.ok() ? wn.value() : nullptr;
}

kb::Taxonomy realTaxonomy() {
  auto t = kb::loadTaxonomyFile(kDataDir + "/taxonomy.tsv");
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  return t.ok() ? std::move(t).value() : kb::Taxonomy{};
}

std::unordered_map<std::string, std::string> realOverrides() {
  auto o = loadNameOverrides(kDataDir + "/model_names.tsv");
  EXPECT_TRUE(o.ok()) << (o.ok() ? "" : o.error().message);
  return o.ok() ? std::move(o).value() : std::unordered_map<std::string, std::string>{};
}

// A small tree written inline, for the rules themselves.
kb::Taxonomy smallTaxonomy() {
  auto t = kb::parseTaxonomy(
      "furniture\tobject\t\n"
      "table\tfurniture\t\n"
      "dining table\ttable\tkitchen table\n"
      "coffee table\ttable\t\n"
      "nightstand\ttable\tbedside table\n"
      "seating\tfurniture\tseat\n"
      "sofa\tseating\tcouch\n"
      "lighting\tobject\t\n"
      "lamp\tlighting\t\n"
      "desk lamp\tlamp\t\n"
      "toy\tobject\ttoys\n"
      "teddy bear\ttoy\tteddy\n"
      "tableware\tobject\t\n"
      "bowl\ttableware\t\n"
      "glass\ttableware\tdrinking glass\n"
      "musical instrument\tobject\t\n"
      "vehicle\tobject\t\n"
      "car\tvehicle\t\n"
      "exterior\tobject\toutdoor\n"
      "tree\texterior\t\n"
      "decoration\tobject\t\n"
      "plant\tdecoration\t\n",
      "inline");
  EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message);
  return t.ok() ? std::move(t).value() : kb::Taxonomy{};
}

// --- The rules, on the small tree, without WordNet. ---

TEST(CategoryMapper, OverrideWinsOverEveryOtherRule) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {{"sofa 3 seats", "sofa"}, {"Desk Lamp", "table"}}, nullptr);
  CategoryMatch m = mapper.map("Sofa 3 SEATS", {}, "Living room");
  EXPECT_EQ(m.category, "sofa");
  EXPECT_EQ(m.how, How::Override);
  EXPECT_EQ(mapper.map("desk  lamp", {}, "").category, "table");
}

TEST(CategoryMapper, LongestPhraseWinsThenTheRightmost) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  EXPECT_EQ(mapper.map("Desk lamp", {}, "").category, "desk lamp");  // not "lamp"
  EXPECT_EQ(mapper.map("Table lamp", {}, "").category, "lamp");      // head noun on the right
  EXPECT_EQ(mapper.map("Lamp table", {}, "").category, "table");
  CategoryMatch m = mapper.map("Old wooden coffee table 2", {}, "");
  EXPECT_EQ(m.category, "coffee table");
  EXPECT_EQ(m.how, How::Curated);
  EXPECT_NE(m.note.find("coffee table"), std::string::npos);
}

TEST(CategoryMapper, DropsComplementsAfterWithCommaAndAnd) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  EXPECT_EQ(mapper.map("Bowl with salad", {}, "").category, "bowl");
  EXPECT_EQ(mapper.map("Glass, bowl and lamp", {}, "").category, "glass");
  EXPECT_EQ(mapper.map("Glass and bowl", {}, "").category, "glass");
}

TEST(CategoryMapper, ReducesPluralHeadNounsWithoutWordNet) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  EXPECT_EQ(mapper.map("Coffee tables", {}, "").category, "coffee table");
  EXPECT_EQ(mapper.map("Glasses", {}, "").category, "glass");
  EXPECT_EQ(mapper.map("Teddies", {}, "").category, "teddy bear");
}

TEST(CategoryMapper, TagOrCatalogWordMakesTheNameSpecific) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  CategoryMatch dining = mapper.map("Black table", {"Dining", "Dinner"}, "Living room");
  EXPECT_EQ(dining.category, "dining table");
  EXPECT_NE(dining.note.find("Dining"), std::string::npos);
  EXPECT_EQ(mapper.map("Table", {"Nightstand"}, "").category, "nightstand");
  EXPECT_EQ(mapper.map("Table", {}, "Kitchen").category, "dining table");
  // Two tags pointing at different subcategories refine nothing.
  EXPECT_EQ(mapper.map("Table", {"Coffee", "Nightstand"}, "").category, "table");
  // Refinement only ever goes down the tree.
  EXPECT_EQ(mapper.map("Desk lamp", {"Lighting"}, "").category, "desk lamp");
}

TEST(CategoryMapper, SpecificTagNamesAnUnknownName) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  CategoryMatch m = mapper.map("Fluffy", {"Blend Swap", "Teddy"}, "Bedroom");
  EXPECT_EQ(m.category, "teddy bear");
  EXPECT_EQ(m.how, How::Curated);
  EXPECT_NE(m.note.find("tag 'Teddy'"), std::string::npos);
}

TEST(CategoryMapper, GroupTagIsOnlyAFallback) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  CategoryMatch m = mapper.map("Zorblax", {"Toy"}, "Bedroom");
  EXPECT_EQ(m.category, "toy");
  EXPECT_EQ(m.how, How::CatalogFallback);
  EXPECT_NE(m.note.find("Toy"), std::string::npos);
}

TEST(CategoryMapper, CatalogCategoryIsTheLastFallback) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  CategoryMatch m = mapper.map("Zorblax 3000", {}, "Lights");
  EXPECT_EQ(m.category, "lamp");
  EXPECT_EQ(m.how, How::CatalogFallback);
  EXPECT_NE(m.note.find("Lights"), std::string::npos);
  EXPECT_EQ(mapper.map("Zorblax", {}, "Vehicles").category, "vehicle");
}

TEST(CategoryMapper, ReportsAnUnknownName) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, nullptr);
  CategoryMatch m = mapper.map("Zorblax 3000", {"Blend Swap"}, "Miscellaneous");
  EXPECT_EQ(m.category, "object");
  EXPECT_EQ(m.how, How::Unknown);
  EXPECT_NE(m.note.find("Zorblax 3000"), std::string::npos);
  EXPECT_NE(m.note.find("model_names.tsv"), std::string::npos);
  EXPECT_EQ(mapper.map("", {}, "").how, How::Unknown);
  EXPECT_EQ(mapper.map("3000 !!", {}, "").how, How::Unknown);
}

TEST(CategoryMapper, OverrideToAMissingCategoryFallsThroughAndSaysSo) {
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {{"blue lamp", "spaceship"}}, nullptr);
  CategoryMatch m = mapper.map("Blue lamp", {}, "");
  EXPECT_EQ(m.category, "lamp");
  EXPECT_NE(m.note.find("spaceship"), std::string::npos);
}

TEST(CategoryMapper, WordNetAddsTheHeadNounUnderItsFirstKnownHypernym) {
  const WordNet* wn = wordNetOrNull();
  if (wn == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent (install wordnet-base)";
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, wn);
  CategoryMatch m = mapper.map("Xylophone", {"Blend Swap", "Toy", "Music", "Game"}, "Bedroom");
  EXPECT_EQ(m.category, "xylophone");
  EXPECT_EQ(m.how, How::WordNet);
  EXPECT_NE(m.note.find("musical instrument"), std::string::npos) << m.note;
  ASSERT_NE(t.find("xylophone"), nullptr);
  EXPECT_EQ(t.find("xylophone")->origin, "wordnet");
  EXPECT_EQ(t.find("xylophone")->wordnet, "xylophone.n.01");
  EXPECT_EQ(t.parent("xylophone"), "musical instrument");
  // The same name later is still reported as WordNet's, not as curated.
  CategoryMatch again = mapper.map("Xylophones", {}, "Bedroom");
  EXPECT_EQ(again.category, "xylophone");
  EXPECT_EQ(again.how, How::WordNet);
}

TEST(CategoryMapper, WordNetSynonymMapsToTheCategoryItself) {
  const WordNet* wn = wordNetOrNull();
  if (wn == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent (install wordnet-base)";
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, wn);
  CategoryMatch m = mapper.map("Settee", {}, "Living room");  // WordNet: settee -> bench -> seat
  EXPECT_EQ(m.how, How::WordNet);
  EXPECT_TRUE(t.isA(m.category, "seating")) << m.category << ": " << m.note;
  CategoryMatch lounge = mapper.map("Lounge", {}, "Living room");  // synset {lounge, sofa, couch}
  EXPECT_EQ(lounge.category, "sofa") << lounge.note;
  EXPECT_EQ(lounge.how, How::WordNet);
}

TEST(CategoryMapper, WordNetReachingOnlyTheRootComesAfterTheFallbacks) {
  const WordNet* wn = wordNetOrNull();
  if (wn == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent (install wordnet-base)";
  kb::Taxonomy t = smallTaxonomy();
  CategoryMapper mapper(t, {}, wn);
  EXPECT_EQ(mapper.map("Screwdriver", {}, "Lights").category, "lamp");
  CategoryMatch m = mapper.map("Screwdriver", {}, "Miscellaneous");
  EXPECT_EQ(m.category, "screwdriver");
  EXPECT_EQ(m.how, How::WordNet);
  EXPECT_EQ(t.parent("screwdriver"), "object");
}

// --- Real names of the Sweet Home 3D catalogs against the real tables. ---

class RealCatalogNames : public ::testing::Test {
 protected:
  void SetUp() override {
    taxonomy_ = realTaxonomy();
    mapper_ = std::make_unique<CategoryMapper>(taxonomy_, realOverrides(), wordNetOrNull());
  }
  CategoryMatch map(const std::string& name, const std::vector<std::string>& tags = {},
                    const std::string& catalog = "Living room") {
    return mapper_->map(name, tags, catalog);
  }
  kb::Taxonomy taxonomy_;
  std::unique_ptr<CategoryMapper> mapper_;
};

TEST_F(RealCatalogNames, DeskLampIsALamp) {
  CategoryMatch m = map("Desk lamp", {}, "Lights");
  EXPECT_EQ(m.category, "desk lamp");
  EXPECT_EQ(m.how, How::Curated);
  EXPECT_TRUE(taxonomy_.isA(m.category, "lamp"));
}

TEST_F(RealCatalogNames, TablesAndShelves) {
  EXPECT_EQ(map("Coffee table").category, "coffee table");
  EXPECT_EQ(map("Bookcase", {"Shelves", "Bookshelf"}).category, "bookcase");
  EXPECT_EQ(map("Full bookcase", {"Bookshelf", "Shelves"}).category, "bookcase");
  EXPECT_EQ(map("Round table", {"Blend Swap"}).category, "dining table");
  EXPECT_EQ(map("Table", {"Dining", "Dinner"}).category, "dining table");
  EXPECT_EQ(map("Wooden teak table", {}, "Office").category, "table");
  CategoryMatch bedside = map("Bedside table", {"Blend Swap", "Nightstand"}, "Bedroom");
  EXPECT_EQ(bedside.category, "nightstand");
  EXPECT_EQ(bedside.how, How::Curated);
}

TEST_F(RealCatalogNames, SofasAndChairs) {
  CategoryMatch three = map("Sofa 3 seats", {"Couch"});
  EXPECT_EQ(three.category, "sofa");
  EXPECT_EQ(three.how, How::Override);
  EXPECT_EQ(map("Couch", {"Blend Swap", "Sofa"}).category, "sofa");
  EXPECT_EQ(map("Corner sofa", {"Blend Swap", "Couch", "Seat"}).category, "corner sofa");
  EXPECT_EQ(map("Chair with cushion", {"Blend Swap", "Seat"}).category, "chair");
  EXPECT_EQ(map("Chair", {"Seat"}, "Office").category, "office chair");
  EXPECT_EQ(map("Bar stool", {"Chair", "Seat"}).category, "bar stool");
}

TEST_F(RealCatalogNames, ElectronicsAndTableware) {
  EXPECT_EQ(map("Wall flat TV", {"Electronics", "Appliance", "Television"}).category, "television");
  EXPECT_EQ(map("TV 16:9").category, "television");
  EXPECT_EQ(map("Apple iMac 2004", {"Computer", "Desktop", "PC"}, "Office").category,
            "desktop computer");
  EXPECT_EQ(map("Laptop", {"Blend Swap", "Computer"}, "Office").category, "laptop");
  EXPECT_EQ(map("Bowl with salad", {"Food"}, "Kitchen").category, "bowl");
  EXPECT_EQ(map("Plate, glasses and cutlery", {"Fork", "Knife"}, "Kitchen").category, "plate");
  EXPECT_EQ(map("Coffee mug", {}, "Kitchen").category, "mug");
  EXPECT_EQ(map("Fridge", {"Refrigerator"}, "Kitchen").category, "refrigerator");
  EXPECT_EQ(map("Sink", {"Blend Swap", "Cabinet", "Basin"}, "Kitchen").category, "kitchen sink");
  EXPECT_EQ(map("Washbasin", {}, "Bathroom").category, "washbasin");
  EXPECT_EQ(map("Double window 3 panes", {"Haussmann"}, "Doors and windows").category, "window");
}

TEST_F(RealCatalogNames, XylophoneComesFromWordNet) {
  if (wordNetOrNull() == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent";
  CategoryMatch m = map("Xylophone", {"Blend Swap", "Toy", "Music", "Game"}, "Bedroom");
  EXPECT_EQ(m.category, "xylophone");
  EXPECT_EQ(m.how, How::WordNet);
  EXPECT_TRUE(taxonomy_.isA("xylophone", "musical instrument"));
  EXPECT_FALSE(m.note.empty());
}

TEST_F(RealCatalogNames, WordNetWordsMustShareTheCategorysSense) {
  if (wordNetOrNull() == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent";
  // A chessman is a "man", the game piece; the category "man" is the person.
  CategoryMatch chessman = map("Chessman", {}, "Miscellaneous");
  EXPECT_EQ(chessman.how, How::WordNet);
  EXPECT_FALSE(taxonomy_.isA(chessman.category, "person")) << chessman.note;
  // A lamp's chain meets the lighting group through its WordNet sense.
  CategoryMatch light = map("Light source", {}, "Miscellaneous");
  EXPECT_TRUE(taxonomy_.isA(light.category, "lighting")) << light.note;
}

TEST_F(RealCatalogNames, ResultsDoNotDependOnWhatWordNetAddedBefore) {
  if (wordNetOrNull() == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent";
  CategoryMatch before = map("Key chain", {}, "Miscellaneous");
  CategoryMatch chain = map("Chain", {}, "Miscellaneous");  // WordNet adds "chain"
  ASSERT_EQ(chain.how, How::WordNet);
  ASSERT_TRUE(taxonomy_.contains("chain"));
  CategoryMatch after = map("Key chain", {}, "Miscellaneous");
  EXPECT_EQ(before.category, "keys");
  EXPECT_EQ(after.category, before.category);
  EXPECT_EQ(after.how, before.how);
  CategoryMatch again = map("Chains", {}, "Miscellaneous");
  EXPECT_EQ(again.category, "chain");
  EXPECT_EQ(again.how, How::WordNet);
}

TEST_F(RealCatalogNames, PeopleVehiclesAndExteriorAreExcludedButPlantsKept) {
  auto excluded = [&](const std::string& name, const std::vector<std::string>& tags,
                      const std::string& catalog) {
    return isExcludedByDefault(map(name, tags, catalog), catalog, taxonomy_);
  };
  EXPECT_TRUE(excluded("Sitting female", {"Human"}, "Characters"));
  EXPECT_TRUE(excluded("Bulldog", {"Animal"}, "Characters"));
  EXPECT_TRUE(excluded("Smart car", {"SCPTS"}, "Vehicles"));
  EXPECT_TRUE(excluded("Palm tree", {"Outdoor", "Garden"}, "Exterior"));
  EXPECT_TRUE(excluded("Bench", {"Outdoor"}, "Exterior"));
  EXPECT_TRUE(excluded("Street lamp", {"Outdoor"}, "Lights"));  // under exterior
  EXPECT_TRUE(excluded("Fence", {"Blend Swap", "Railing"}, "Miscellaneous"));
  EXPECT_TRUE(excluded("Round swimming pool", {}, "Miscellaneous"));
  EXPECT_FALSE(excluded("Ficus", {"Tree", "Patio", "Plant"}, "Living room"));
  EXPECT_FALSE(excluded("Bonsai tree", {"Plant"}, "Living room"));
  EXPECT_FALSE(excluded("Christmas tree", {"Decoration"}, "Living room"));
  EXPECT_FALSE(excluded("Bamboo", {"Tree", "Outdoor", "Garden"}, "Exterior"));  // a plant
  EXPECT_FALSE(excluded("Car model", {"Toy"}, "Bedroom"));
  EXPECT_FALSE(excluded("Desk lamp", {}, "Lights"));
}

TEST(CategoryMapperData, OverridesNameOnlyCategoriesOfTheTaxonomy) {
  kb::Taxonomy t = realTaxonomy();
  auto overrides = realOverrides();
  EXPECT_GE(overrides.size(), 10u);
  EXPECT_EQ(overrides.count("apple imac 2004"), 1u);
  kb::Status s = checkNameOverrides(overrides, t);
  EXPECT_TRUE(s.ok()) << s.error().message;
}

// Reads name, tags and category of every entry of a catalog's PluginFurnitureCatalog
// properties (ISO-8859-1 with \uXXXX escapes) through `unzip -p`.
struct CatalogName {
  std::string name, category;
  std::vector<std::string> tags;
};

void appendUtf8(std::string& out, unsigned code) {
  if (code < 0x80) {
    out += static_cast<char>(code);
  } else if (code < 0x800) {
    out += static_cast<char>(0xC0 | (code >> 6));
    out += static_cast<char>(0x80 | (code & 0x3F));
  } else {
    out += static_cast<char>(0xE0 | (code >> 12));
    out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (code & 0x3F));
  }
}

std::string decodeProperty(const std::string& raw) {
  std::string out;
  for (size_t i = 0; i < raw.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(raw[i]);
    if (c == '\\' && i + 5 < raw.size() + 0 && raw[i + 1] == 'u') {
      appendUtf8(out, static_cast<unsigned>(std::stoul(raw.substr(i + 2, 4), nullptr, 16)));
      i += 5;
    } else if (c == '\\' && i + 1 < raw.size()) {
      out += raw[++i];
    } else {
      appendUtf8(out, c);  // ISO-8859-1 byte
    }
  }
  return out;
}

std::vector<CatalogName> readCatalog(const fs::path& sh3f) {
  std::string command = "unzip -p '" + sh3f.string() + "' PluginFurnitureCatalog.properties";
  FILE* pipe = popen(command.c_str(), "r");
  std::string text;
  if (pipe != nullptr) {
    char buffer[65536];
    size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
    pclose(pipe);
  }
  std::map<int, CatalogName> entries;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    size_t hash = line.find('#'), equals = line.find('=');
    if (hash == std::string::npos || equals == std::string::npos || hash > equals) continue;
    std::string key = line.substr(0, hash);
    int index = std::atoi(line.substr(hash + 1, equals - hash - 1).c_str());
    std::string value = decodeProperty(line.substr(equals + 1));
    if (key == "name") entries[index].name = value;
    if (key == "category") entries[index].category = value;
    if (key == "tags") {
      std::istringstream tags(value);
      std::string tag;
      while (std::getline(tags, tag, ',')) entries[index].tags.push_back(tag);
    }
  }
  std::vector<CatalogName> out;
  for (auto& [index, entry] : entries) {
    if (!entry.name.empty()) out.push_back(std::move(entry));
  }
  return out;
}

TEST(CategoryMapperCatalogs, NoIndoorNameOfTheRealCatalogsIsUnknown) {
  std::vector<fs::path> catalogs;
  if (fs::is_directory(kCatalogDir)) {
    for (const auto& entry : fs::directory_iterator(kCatalogDir)) {
      if (entry.path().extension() == ".sh3f") catalogs.push_back(entry.path());
    }
  }
  if (catalogs.empty()) GTEST_SKIP() << "SKIPPED: no Sweet Home 3D catalogs in " << kCatalogDir;
  std::sort(catalogs.begin(), catalogs.end());

  kb::Taxonomy taxonomy = realTaxonomy();
  CategoryMapper mapper(taxonomy, realOverrides(), wordNetOrNull());
  std::map<How, int> counts;
  int entries = 0;
  std::ostringstream report;
  for (const fs::path& catalog : catalogs) {
    std::vector<CatalogName> names = readCatalog(catalog);
    EXPECT_FALSE(names.empty()) << "could not read " << catalog << " (is unzip installed?)";
    for (const CatalogName& n : names) {
      ++entries;
      CategoryMatch m = mapper.map(n.name, n.tags, n.category);
      ++counts[m.how];
      EXPECT_TRUE(taxonomy.contains(m.category)) << n.name;
      EXPECT_FALSE(m.note.empty()) << n.name;
      bool excluded = isExcludedByDefault(m, n.category, taxonomy);
      if (!excluded) {
        EXPECT_NE(m.how, How::Unknown) << catalog.filename() << ": " << n.name << ": " << m.note;
      }
      if (m.how != How::Override && m.how != How::Curated) {
        report << "  " << howName(m.how) << (excluded ? " (excluded)" : "") << "\t"
               << catalog.stem().string() << "\t" << n.category << "\t" << n.name << " -> "
               << m.category << "\t" << m.note << "\n";
      }
    }
  }
  EXPECT_GT(entries, 500);
  std::cout << "[ mapping  ] " << entries << " entries:";
  for (auto [how, n] : counts) std::cout << " " << howName(how) << " " << n;
  std::cout << "\n" << report.str();
}

TEST(NameOverridesFile, RejectsMalformedLinesNamingTheLine) {
  fs::path dir = fs::temp_directory_path() / "sceneseer_name_overrides_test";
  fs::create_directories(dir);
  auto write = [&](const std::string& text) {
    std::ofstream(dir / "names.tsv") << text;
    return loadNameOverrides((dir / "names.tsv").string());
  };
  auto good = write("# comment\nSofa 3 seats\tsofa\n\nApple  iMac\tDesktop Computer\n");
  ASSERT_TRUE(good.ok()) << good.error().message;
  EXPECT_EQ(good->at("sofa 3 seats"), "sofa");
  EXPECT_EQ(good->at("apple imac"), "desktop computer");

  auto no_tab = write("Sofa 3 seats sofa\n");
  ASSERT_FALSE(no_tab.ok());
  EXPECT_NE(no_tab.error().message.find("names.tsv:1:"), std::string::npos);
  auto three = write("\nSofa\tsofa\textra\n");
  ASSERT_FALSE(three.ok());
  EXPECT_NE(three.error().message.find("names.tsv:2:"), std::string::npos);
  auto twice = write("Sofa\tsofa\nSOFA\tcouch\n");
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().message.find("names.tsv:2:"), std::string::npos);
  EXPECT_NE(twice.error().message.find("line 1"), std::string::npos);
  auto empty = write("\tsofa\n");
  EXPECT_FALSE(empty.ok());
  EXPECT_FALSE(loadNameOverrides((dir / "missing.tsv").string()).ok());
  fs::remove_all(dir);
}

TEST(NameOverridesFile, CheckListsCategoriesTheTaxonomyLacks) {
  kb::Taxonomy t = smallTaxonomy();
  kb::Status s = checkNameOverrides({{"a", "sofa"}, {"b", "spaceship"}, {"c", "couch"}}, t);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("'b' -> 'spaceship'"), std::string::npos);
  EXPECT_EQ(s.error().message.find("'a'"), std::string::npos);
}

}  // namespace
}  // namespace kbuild
