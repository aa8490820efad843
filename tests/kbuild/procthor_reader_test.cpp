// Tests of the ProcTHOR reader: a tiny asset database and .jsonl.gz written with zlib in a
// temporary folder (frames, children, unknown assets, malformed lines, truncated gzip), and
// procthor-1k in ../shared when present.
#include "kbuild/procthor_reader.h"

#include <gtest/gtest.h>

#include "kb/polygon.h"
#include "kb/kb_fixture.h"
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

namespace kbuild {
namespace {

namespace fs = std::filesystem;

using kb::kPi;

using kbtest::TempDir;

void writeGzip(const fs::path& path, const std::string& text) {
  gzFile file = gzopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  ASSERT_EQ(gzwrite(file, text.data(), static_cast<unsigned>(text.size())),
            static_cast<int>(text.size()));
  ASSERT_EQ(gzclose(file), Z_OK);
}

const char* kAssets = R"({
  "DiningTable": [{"assetId": "Dining_Table_1", "objectType": "DiningTable",
                   "boundingBox": {"x": 1.2, "y": 0.8, "z": 0.9}}],
  "Laptop": [{"assetId": "Laptop_1", "objectType": "Laptop",
              "boundingBox": {"x": 0.3, "y": 0.02, "z": 0.2}}],
  "Painting": [{"assetId": "Painting_1", "objectType": "Painting",
                "boundingBox": {"x": 0.6, "y": 0.4, "z": 0.05}}],
  "Bed": [{"assetId": "Bed_1", "objectType": "Bed", "boundingBox": {"x": 1.6, "y": 0.6, "z": 2.0}}],
  "Toilet": [{"assetId": "Toilet_1", "objectType": "Toilet", "boundingBox": {"x": 0.4, "y": 0.8, "z": 0.7}}],
  "Broken": [{"assetId": "No_Box"}, {"boundingBox": {"x": 1, "y": 1, "z": 1}}]
})";

// House 1: a kitchen (x 0..4, z 0..3) and a bedroom (x 4..8); a dining table turned 90
// degrees with a laptop on it, a painting on the x = 0 wall, a bed, and an unknown asset
// carrying a laptop. Line 2 is not JSON, line 3 empty, line 4 JSON but no house, line 5 a
// bathroom and a room of a type ProcTHOR does not have.
const char* kHouses =
    R"({"rooms": [{"id": "room|1", "roomType": "Kitchen", "floorPolygon": [{"x": 0, "y": 0, "z": 0}, {"x": 0, "y": 0, "z": 3}, {"x": 4, "y": 0, "z": 3}, {"x": 4, "y": 0, "z": 0}]},)"
    R"( {"id": "room|2", "roomType": "Bedroom", "floorPolygon": [{"x": 4, "y": 0, "z": 0}, {"x": 8, "y": 0, "z": 0}, {"x": 8, "y": 0, "z": 3}, {"x": 4, "y": 0, "z": 3}]}],)"
    R"( "walls": [{"id": "wall|1|a", "roomId": "room|1", "polygon": [{"x": 0, "y": 0, "z": 0}, {"x": 0, "y": 2.7, "z": 0}]},)"
    R"( {"id": "wall|2|a", "roomId": "room|2", "polygon": [{"x": 8, "y": 0, "z": 0}, {"x": 8, "y": 2.5, "z": 0}]}],)"
    R"( "objects": [)"
    R"({"id": "1|0", "assetId": "Dining_Table_1", "position": {"x": 2, "y": 0.4, "z": 1.5}, "rotation": {"x": 0, "y": 90, "z": 0},)"
    R"(  "children": [{"id": "small|1|0", "assetId": "Laptop_1", "position": {"x": 2, "y": 0.81, "z": 1.5}, "rotation": {"x": 0, "y": 90, "z": 0}}]},)"
    R"( {"id": "1|1", "assetId": "Painting_1", "position": {"x": 0.03, "y": 1.5, "z": 1.5}, "rotation": {"x": 0, "y": 90, "z": 0}},)"
    R"( {"id": "2|0", "assetId": "Bed_1", "position": {"x": 6, "y": 0.3, "z": 1.0}, "rotation": {"x": 0, "y": 0, "z": 0}},)"
    R"( {"id": "2|1", "assetId": "Mystery_9", "position": {"x": 7, "y": 0.5, "z": 2.5}, "rotation": {"x": 0, "y": 0, "z": 0},)"
    R"(  "children": [{"id": "small|2|0", "assetId": "Laptop_1", "position": {"x": 7, "y": 0.01, "z": 2.5}, "rotation": {"x": 0, "y": 0, "z": 0}}]}]})"
    "\n"
    R"({"rooms": [ this is not json)"
    "\n\n"
    R"({"doors": []})"
    "\n"
    R"({"rooms": [{"id": "room|3", "roomType": "Bathroom", "floorPolygon": [{"x": 0, "z": 0}, {"x": 2, "z": 0}, {"x": 2, "z": 2}, {"x": 0, "z": 2}]},)"
    R"( {"id": "room|4", "roomType": "Garage", "floorPolygon": [{"x": 2, "z": 0}, {"x": 5, "z": 0}, {"x": 5, "z": 2}, {"x": 2, "z": 2}]}],)"
    R"( "objects": [{"id": "3|0", "assetId": "Toilet_1", "position": {"x": 1, "y": 0.4, "z": 1}, "rotation": {"x": 0, "y": 180, "z": 0}}]})"
    "\n";

class ProcthorReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    kb::Result<ProcthorAssets> assets = ProcthorAssets::parse(kAssets, "assets.json");
    ASSERT_TRUE(assets) << assets.error().message;
    assets_ = std::move(*assets);
    path_ = dir_.path() / "tiny.jsonl.gz";
    writeGzip(path_, kHouses);
    kb::Result<std::vector<CorpusScene>> scenes =
        readProcthorHouses(path_.string(), assets_, issues_);
    ASSERT_TRUE(scenes) << scenes.error().message;
    scenes_ = std::move(*scenes);
  }
  const CorpusScene* scene(const std::string& id) const {
    for (const CorpusScene& s : scenes_) {
      if (s.id == id) return &s;
    }
    return nullptr;
  }
  TempDir dir_;
  fs::path path_;
  ProcthorAssets assets_;
  ImportIssues issues_;
  std::vector<CorpusScene> scenes_;
};

TEST_F(ProcthorReaderTest, LoadsAssetsAndPassesOverEntriesWithoutABox) {
  EXPECT_EQ(assets_.size(), 5u);
  EXPECT_EQ(assets_.skipped(), 2);
  const ProcthorAsset* table = assets_.find("Dining_Table_1");
  ASSERT_NE(table, nullptr);
  EXPECT_EQ(table->object_type, "DiningTable");
  EXPECT_NEAR(table->box_size_m.y, 0.8, 1e-12);
  EXPECT_EQ(assets_.find("Mystery_9"), nullptr);
}

TEST_F(ProcthorReaderTest, MakesOneScenePerRoomWithItsType) {
  std::vector<std::string> ids;
  for (const CorpusScene& s : scenes_) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"tiny/1/room|1", "tiny/1/room|2", "tiny/5/room|3",
                                           "tiny/5/room|4"}));
  EXPECT_EQ(scene("tiny/1/room|1")->scene_type, "kitchen");
  EXPECT_EQ(scene("tiny/1/room|2")->scene_type, "bedroom");
  EXPECT_EQ(scene("tiny/5/room|3")->scene_type, "bathroom");
  EXPECT_FALSE(scene("tiny/5/room|3")->scene_type_inferred);
  EXPECT_TRUE(scene("tiny/5/room|4")->scene_type_inferred);
  EXPECT_EQ(scene("tiny/1/room|1")->room_name, "Kitchen");
  EXPECT_EQ(scene("tiny/1/room|1")->corpus, "procthor");
  EXPECT_NEAR(scene("tiny/1/room|1")->room_height_m, 2.7, 1e-12);
  EXPECT_NEAR(scene("tiny/1/room|2")->room_height_m, 2.5, 1e-12);
}

TEST_F(ProcthorReaderTest, SwapsYAndZIntoARightHandedZUpFrame) {
  const CorpusScene& kitchen = *scene("tiny/1/room|1");
  // Unity (x, y up, z) -> ours (x, z, y): the floor polygon's z becomes our y, CCW from above.
  double max_y = 0;
  for (const kb::Vec2& a : kitchen.room_polygon) max_y = std::max(max_y, a.y);
  EXPECT_NEAR(kb::signedArea(kitchen.room_polygon), 12.0, 1e-12);
  EXPECT_NEAR(max_y, 3.0, 1e-12);

  ASSERT_GE(kitchen.objects.size(), 1u);
  const CorpusObject& table = kitchen.objects[0];
  EXPECT_EQ(table.label, "DiningTable");
  EXPECT_EQ(table.model_id, "Dining_Table_1");
  EXPECT_NEAR(table.position_m.x, 2.0, 1e-12);
  EXPECT_NEAR(table.position_m.y, 1.5, 1e-12);
  EXPECT_NEAR(table.position_m.z, 0.0, 1e-12);  // centre 0.4 minus half the 0.8 m height
  EXPECT_NEAR(table.size_m.x, 1.2, 1e-12);
  EXPECT_NEAR(table.size_m.y, 0.9, 1e-12);
  EXPECT_NEAR(table.size_m.z, 0.8, 1e-12);
  // Unity's +Z front turned 90 degrees clockwise (from above) faces +X: yaw pi - pi/2.
  EXPECT_NEAR(table.yaw_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(std::sin(table.yaw_rad), 1.0, 1e-12);
  EXPECT_EQ(table.support, SupportKind::Floor);
  EXPECT_TRUE(table.support_derived);
  EXPECT_EQ(table.line, 1);
}

TEST_F(ProcthorReaderTest, PutsChildrenOnTheirParent) {
  const CorpusScene& kitchen = *scene("tiny/1/room|1");
  ASSERT_EQ(kitchen.objects.size(), 3u);
  const CorpusObject& laptop = kitchen.objects[1];
  EXPECT_EQ(laptop.label, "Laptop");
  EXPECT_EQ(laptop.support, SupportKind::Object);
  EXPECT_EQ(laptop.support_parent, 0);
  EXPECT_FALSE(laptop.support_derived);
  EXPECT_NEAR(laptop.position_m.z, 0.8, 1e-12);
}

TEST_F(ProcthorReaderTest, HangsPaintingsOnTheWallByTheirBack) {
  const CorpusObject& painting = scene("tiny/1/room|1")->objects[2];
  EXPECT_EQ(painting.label, "Painting");
  EXPECT_EQ(painting.support, SupportKind::Wall);
  EXPECT_EQ(painting.attachment, kb::Side::Back);
  EXPECT_NEAR(painting.position_m.z, 1.3, 1e-12);
}

TEST_F(ProcthorReaderTest, SkipsUnknownAssetsWithTheirLineAndKeepsTheirChildren) {
  const CorpusScene& bedroom = *scene("tiny/1/room|2");
  ASSERT_EQ(bedroom.objects.size(), 2u);
  EXPECT_EQ(bedroom.objects[0].label, "Bed");
  const CorpusObject& orphan = bedroom.objects[1];
  EXPECT_EQ(orphan.label, "Laptop");
  EXPECT_EQ(orphan.support, SupportKind::Floor);  // parent gone: derived from its height
  EXPECT_TRUE(orphan.support_derived);
  const auto unknown = std::find_if(issues_.begin(), issues_.end(), [](const ImportIssue& i) {
    return i.message.find("Mystery_9") != std::string::npos;
  });
  ASSERT_NE(unknown, issues_.end());
  EXPECT_EQ(unknown->line, 1);
  EXPECT_TRUE(unknown->skipped);
  EXPECT_EQ(unknown->file, path_.string());
}

TEST_F(ProcthorReaderTest, SkipsMalformedLinesAsWholeHouses) {
  ASSERT_EQ(issues_.size(), 3u);
  std::map<int, std::string> by_line;
  for (const ImportIssue& i : issues_) by_line[i.line] = i.message;
  ASSERT_TRUE(by_line.count(2));
  EXPECT_NE(by_line[2].find("not valid JSON"), std::string::npos);
  ASSERT_TRUE(by_line.count(4));
  EXPECT_NE(by_line[4].find("not a ProcTHOR house"), std::string::npos);
}

TEST(ProcthorReader, FailsOnAMissingOrTruncatedFile) {
  TempDir dir;
  kb::Result<ProcthorAssets> assets = ProcthorAssets::parse(kAssets, "assets.json");
  ASSERT_TRUE(assets);
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> missing =
      readProcthorHouses((dir.path() / "none.jsonl.gz").string(), *assets, issues);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("none.jsonl.gz"), std::string::npos);

  const fs::path whole = dir.path() / "whole.jsonl.gz";
  std::string big;
  for (int i = 0; i < 200; ++i) big += kHouses;
  writeGzip(whole, big);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path cut = dir.path() / "cut.jsonl.gz";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  kb::Result<std::vector<CorpusScene>> truncated =
      readProcthorHouses(cut.string(), *assets, issues);
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.error().message.find("cut.jsonl.gz"), std::string::npos)
      << truncated.error().message;
}

TEST(ProcthorReader, FailsOnAnAssetDatabaseThatIsNotJson) {
  EXPECT_FALSE(ProcthorAssets::parse("{\"Bed\": [", "bad.json"));
  EXPECT_FALSE(ProcthorAssets::parse("[1, 2]", "list.json"));
  kb::Result<ProcthorAssets> missing = ProcthorAssets::load("/nonexistent/asset-database.json");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("/nonexistent/asset-database.json"), std::string::npos);
}

// ---- procthor-1k ------------------------------------------------------------------------

TEST(ProcthorCorpus, ReadsTrainAndVal) {
  const fs::path folder = fs::path(SCENESEER_SHARED_DIR) / "corpora" / "procthor-1k";
  if (!fs::is_directory(folder)) GTEST_SKIP() << "SKIPPED: " << folder.string() << " is absent";
  kb::Result<ProcthorAssets> assets =
      ProcthorAssets::load((folder / "asset-database.json").string());
  ASSERT_TRUE(assets) << assets.error().message;
  EXPECT_EQ(assets->size(), 1653u);
  ImportIssues issues;
  int rooms = 0, objects = 0, children = 0, unknown = 0;
  std::map<std::string, int> types;
  for (const char* split : {"train.jsonl.gz", "val.jsonl.gz"}) {
    kb::Result<std::vector<CorpusScene>> scenes =
        readProcthorHouses((folder / split).string(), *assets, issues);
    ASSERT_TRUE(scenes) << scenes.error().message;
    for (const CorpusScene& s : *scenes) {
      ++rooms;
      ++types[s.scene_type];
      for (const CorpusObject& o : s.objects) {
        ++objects;
        children += o.support == SupportKind::Object && !o.support_derived;
        unknown += o.support == SupportKind::Unknown;
      }
    }
  }
  EXPECT_TRUE(issues.empty()) << formatIssue(issues.front());
  EXPECT_EQ(rooms, 600);  // README: 600 rooms, 13,745 objects, 8,125 of them children
  EXPECT_EQ(objects, 13745);
  EXPECT_EQ(children, 8125);
  EXPECT_EQ(unknown, 0);
  EXPECT_EQ(types["living room"], 229);
  EXPECT_EQ(types["bedroom"], 190);
  EXPECT_EQ(types["kitchen"], 181);
}

}  // namespace
}  // namespace kbuild
