// Tests of the Sweet Home 3D home reader: a Home.xml with two rooms, zipped with libzip into
// a temporary .sh3d; broken archives and XML; and the demo homes in ../shared when present.
#include "kbuild/sh3d_reader.h"

#include <gtest/gtest.h>

#include "kb/polygon.h"
#include "kb/kb_fixture.h"
#include <unistd.h>
#include <zip.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace kbuild {
namespace {

namespace fs = std::filesystem;

using kb::kPi;

using kbtest::TempDir;

/// Writes a zip archive holding `entries` (name, bytes).
void writeZip(const fs::path& path,
              const std::vector<std::pair<std::string, std::string>>& entries) {
  int error = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  ASSERT_NE(zip, nullptr);
  for (const auto& [name, bytes] : entries) {
    zip_source_t* source = zip_source_buffer(zip, bytes.data(), bytes.size(), 0);
    ASSERT_NE(source, nullptr);
    ASSERT_GE(zip_file_add(zip, name.c_str(), source, ZIP_FL_OVERWRITE), 0);
  }
  ASSERT_EQ(zip_close(zip), 0);
}

// Plan in cm, y pointing down the screen. Bedroom 0..400 x 0..300, kitchen 400..700 x 0..300,
// walls 10 cm thick centred on the outlines' edges, an unnamed washroom far to the east, and
// things in no room.
const char* kHomeXml = R"(<?xml version='1.0'?>
<home version='6500' name='Test.sh3d' wallHeight='250.0'>
  <property name='Author' value='test'/>
  <furnitureVisibleProperty name='NAME'/>
  <room id='room-1' name='Bedroom'>
    <point x='0' y='0'/><point x='400' y='0'/><point x='400' y='300'/><point x='0' y='300'/>
  </room>
  <room id='room-2' name='Kitchen #2'>
    <point x='400' y='0'/><point x='700' y='0'/><point x='700' y='300'/><point x='400' y='300'/>
  </room>
  <room id='room-3'>
    <point x='1000' y='0'/><point x='1200' y='0'/><point x='1200' y='200'/><point x='1000' y='200'/>
  </room>
  <room id='room-4' name='Roof'>
    <point x='2000' y='0'/><point x='2100' y='0'/><point x='2100' y='100'/>
  </room>
  <wall id='wall-1' xStart='-5' yStart='-5' xEnd='705' yEnd='-5' height='250' thickness='10'/>
  <wall id='wall-2' xStart='400' yStart='0' xEnd='400' yEnd='300' height='250' thickness='10'/>
  <pieceOfFurniture id='bed' catalogId='eTeks#bed' name='Double bed' x='200' y='100' width='160' depth='200' height='60' dropOnTopElevation='0.75'/>
  <pieceOfFurniture id='pillow' catalogId='eTeks#pillow' name='Pillow' x='200' y='20' elevation='45' width='50' depth='20' height='10'/>
  <pieceOfFurniture id='table' catalogId='eTeks#bedsideTable' name='Bedside table' x='330' y='25' width='40' depth='40' height='50'/>
  <light id='lamp' catalogId='eTeks#lamp' name='Desk lamp' x='330' y='25' elevation='50' width='15' depth='15' height='40' power='0.5'/>
  <pieceOfFurniture id='picture' catalogId='eTeks#picture' name='Picture' x='100' y='2' elevation='150' width='60' depth='4' height='40'/>
  <pieceOfFurniture id='pendant' catalogId='eTeks#pendant' name='Pendant lamp' x='200' y='200' elevation='200' width='40' depth='40' height='50'/>
  <doorOrWindow id='door' catalogId='eTeks#door' name='Door' x='400' y='150' angle='1.5707964' width='90' depth='10' height='210' dropOnTopElevation='-0.004'/>
  <pieceOfFurniture id='cooker' catalogId='eTeks#cooker' name='Cooker' x='550' y='30' width='60' depth='60' height='85'/>
  <furnitureGroup id='group' name='Group' x='550' y='200' width='120' depth='120' height='90'>
    <pieceOfFurniture id='kt' catalogId='eTeks#table' name='Square table' x='550' y='200' width='80' depth='80' height='74'/>
    <pieceOfFurniture id='c1' catalogId='eTeks#chair' name='Chair' x='500' y='200' angle='4.712389' width='40' depth='40' height='90'/>
    <pieceOfFurniture id='c2' catalogId='eTeks#chair' name='Chair' x='600' y='200' angle='1.5707964' width='40' depth='40' height='90'/>
  </furnitureGroup>
  <pieceOfFurniture id='toilet' catalogId='eTeks#toilet' name='Toilet' x='1100' y='100' width='40' depth='60' height='40'/>
  <pieceOfFurniture id='tree' catalogId='eTeks#tree' name='Tree' x='-500' y='-500' width='300' depth='300' height='600'/>
</home>
)";

const CorpusScene* scene(const std::vector<CorpusScene>& scenes, const std::string& id) {
  for (const CorpusScene& s : scenes) {
    if (s.id == id) return &s;
  }
  return nullptr;
}

const CorpusObject* object(const CorpusScene& scene, const std::string& label) {
  for (const CorpusObject& o : scene.objects) {
    if (o.label == label) return &o;
  }
  return nullptr;
}

class Sh3dReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = dir_.path() / "Test Home.sh3d";
    writeZip(path_, {{"Home.xml", kHomeXml}, {"0", "mesh bytes"}});
    kb::Result<std::vector<CorpusScene>> scenes = readSh3dHome(path_.string(), issues_);
    ASSERT_TRUE(scenes) << scenes.error().message;
    scenes_ = std::move(*scenes);
  }
  TempDir dir_;
  fs::path path_;
  ImportIssues issues_;
  std::vector<CorpusScene> scenes_;
};

TEST_F(Sh3dReaderTest, MakesOneScenePerNamedRoomAndPerFurnishedUnnamedRoom) {
  std::vector<std::string> ids;
  for (const CorpusScene& s : scenes_) ids.push_back(s.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"Test Home/Bedroom", "Test Home/Kitchen #2",
                                           "Test Home/room3", "Test Home/Roof"}));
  const CorpusScene* bedroom = scene(scenes_, "Test Home/Bedroom");
  ASSERT_NE(bedroom, nullptr);
  EXPECT_EQ(bedroom->corpus, "sh3d");
  EXPECT_EQ(bedroom->room_name, "Bedroom");
  EXPECT_EQ(bedroom->scene_type, "bedroom");
  EXPECT_FALSE(bedroom->scene_type_inferred);
  EXPECT_NEAR(bedroom->room_height_m, 2.5, 1e-9);
  EXPECT_EQ(scene(scenes_, "Test Home/Kitchen #2")->scene_type, "kitchen");
}

TEST_F(Sh3dReaderTest, FlipsPlanYAndConvertsCentimetres) {
  const CorpusScene& bedroom = *scene(scenes_, "Test Home/Bedroom");
  ASSERT_EQ(bedroom.room_polygon.size(), 4u);
  for (const kb::Vec2& a : bedroom.room_polygon) EXPECT_LE(a.y, 0);  // plan y >= 0 is our y <= 0
  EXPECT_NEAR(kb::signedArea(bedroom.room_polygon), 12.0, 1e-9);  // counter-clockwise, 4 m x 3 m
  const CorpusObject* bed = object(bedroom, "Double bed");
  ASSERT_NE(bed, nullptr);
  EXPECT_NEAR(bed->position_m.x, 2.0, 1e-9);
  EXPECT_NEAR(bed->position_m.y, -1.0, 1e-9);
  EXPECT_NEAR(bed->position_m.z, 0.0, 1e-9);
  EXPECT_NEAR(bed->size_m.x, 1.6, 1e-9);
  EXPECT_NEAR(bed->size_m.y, 2.0, 1e-9);
  EXPECT_NEAR(bed->size_m.z, 0.6, 1e-9);
  EXPECT_EQ(bed->model_id, "eTeks#bed");
}

TEST_F(Sh3dReaderTest, TurnsClockwisePlanAnglesIntoCounterClockwiseYaw) {
  const CorpusScene& kitchen = *scene(scenes_, "Test Home/Kitchen #2");
  // A piece's front faces plan +y at angle 0; the chairs are turned to face the table between
  // them: plan angle 3pi/2 (clockwise on screen) for the one on the west side.
  for (const CorpusObject& o : kitchen.objects) {
    if (o.label != "Chair") continue;
    const double front_x = std::sin(o.yaw_rad), front_y = -std::cos(o.yaw_rad);
    const double to_table_x = 5.5 - o.position_m.x, to_table_y = -2.0 - o.position_m.y;
    EXPECT_GT(front_x * to_table_x + front_y * to_table_y, 0.49) << "chair at x " << o.position_m.x;
  }
  const CorpusObject* cooker = object(kitchen, "Cooker");
  ASSERT_NE(cooker, nullptr);
  // Angle 0 against the north wall: facing south, into the room, which is our -Y.
  EXPECT_NEAR(cooker->yaw_rad, 0, 1e-9);
  const CorpusObject* door = object(kitchen, "Door");
  ASSERT_NE(door, nullptr);
  EXPECT_NEAR(door->yaw_rad, -kPi / 2, 1e-6);
}

TEST_F(Sh3dReaderTest, DerivesSupportFromElevationsAndWalls) {
  const CorpusScene& bedroom = *scene(scenes_, "Test Home/Bedroom");
  auto index = [&](const std::string& label) {
    for (size_t i = 0; i < bedroom.objects.size(); ++i) {
      if (bedroom.objects[i].label == label) return static_cast<int>(i);
    }
    return -1;
  };
  const CorpusObject& bed = bedroom.objects[index("Double bed")];
  EXPECT_EQ(bed.support, SupportKind::Floor);
  EXPECT_TRUE(bed.support_derived);
  // The pillow rests at the bed's drop-on-top height (0.75 * 60 cm), below its box top.
  const CorpusObject& pillow = bedroom.objects[index("Pillow")];
  EXPECT_EQ(pillow.support, SupportKind::Object);
  EXPECT_EQ(pillow.support_parent, index("Double bed"));
  const CorpusObject& lamp = bedroom.objects[index("Desk lamp")];
  EXPECT_EQ(lamp.support, SupportKind::Object);
  EXPECT_EQ(lamp.support_parent, index("Bedside table"));
  const CorpusObject& picture = bedroom.objects[index("Picture")];
  EXPECT_EQ(picture.support, SupportKind::Wall);
  EXPECT_EQ(picture.attachment, kb::Side::Back);
  const CorpusObject& pendant = bedroom.objects[index("Pendant lamp")];
  EXPECT_EQ(pendant.support, SupportKind::Ceiling);
}

TEST_F(Sh3dReaderTest, PutsDoorsInTheWallsOfBothRooms) {
  for (const char* id : {"Test Home/Bedroom", "Test Home/Kitchen #2"}) {
    const CorpusObject* door = object(*scene(scenes_, id), "Door");
    ASSERT_NE(door, nullptr) << id;
    EXPECT_EQ(door->support, SupportKind::Wall);
    EXPECT_FALSE(door->support_derived);
    EXPECT_EQ(door->attachment, kb::Side::Back);
  }
}

TEST_F(Sh3dReaderTest, FlattensFurnitureGroups) {
  const CorpusScene& kitchen = *scene(scenes_, "Test Home/Kitchen #2");
  EXPECT_NE(object(kitchen, "Square table"), nullptr);
  EXPECT_EQ(std::count_if(kitchen.objects.begin(), kitchen.objects.end(),
                          [](const CorpusObject& o) { return o.label == "Chair"; }),
            2);
  EXPECT_EQ(object(kitchen, "Group"), nullptr);
}

TEST_F(Sh3dReaderTest, InfersTheTypeOfAnUnnamedRoomFromItsFurniture) {
  const CorpusScene* washroom = scene(scenes_, "Test Home/room3");
  ASSERT_NE(washroom, nullptr);
  EXPECT_EQ(washroom->scene_type, "bathroom");
  EXPECT_TRUE(washroom->scene_type_inferred);
  const CorpusScene* roof = scene(scenes_, "Test Home/Roof");
  ASSERT_NE(roof, nullptr);
  EXPECT_TRUE(roof->objects.empty());
  EXPECT_EQ(roof->scene_type, "unknown");
}

TEST_F(Sh3dReaderTest, CountsPiecesInNoRoomInOneIssue) {
  ASSERT_EQ(issues_.size(), 1u) << formatIssue(issues_.front());
  EXPECT_NE(issues_[0].message.find("1 of 13 pieces"), std::string::npos) << issues_[0].message;
  EXPECT_NE(issues_[0].message.find("'Tree'"), std::string::npos);
  for (const CorpusScene& s : scenes_) EXPECT_EQ(object(s, "Tree"), nullptr);
}

TEST(Sh3dReader, SkipsAPieceWithABadNumberAndSaysWhichLine) {
  const std::string xml =
      "<?xml version='1.0'?>\n<home wallHeight='250'>\n"
      "<room name='Office'><point x='0' y='0'/><point x='100' y='0'/><point x='100' "
      "y='100'/></room>\n"
      "<pieceOfFurniture name='Desk' x='70' y='20' width='wide' depth='60' height='75'/>\n"
      "<pieceOfFurniture name='Chair' x='80' y='10' width='40' depth='40' height='90'/>\n"
      "</home>\n";
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSh3dHomeXml(xml, "x/Bad.sh3d", issues);
  ASSERT_TRUE(scenes) << scenes.error().message;
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].line, 4);
  EXPECT_TRUE(issues[0].skipped);
  EXPECT_NE(issues[0].entry.find("Desk"), std::string::npos);
  ASSERT_EQ(scenes->size(), 1u);
  EXPECT_EQ((*scenes)[0].id, "Bad/Office");
  EXPECT_EQ((*scenes)[0].scene_type, "office");
  ASSERT_EQ((*scenes)[0].objects.size(), 1u);
}

TEST(Sh3dReader, MatchesPiecesToRoomsOnTheirOwnLevel) {
  const std::string xml =
      "<home wallHeight='250'>\n"
      "<level id='l0' name='Ground' elevation='0' floorThickness='12' height='260'/>\n"
      "<level id='l1' name='First' elevation='272' floorThickness='12' height='240'/>\n"
      "<room level='l0' name='Living room'><point x='0' y='0'/><point x='400' y='0'/><point "
      "x='400' y='400'/><point x='0' y='400'/></room>\n"
      "<room level='l1' name='Bedroom'><point x='0' y='0'/><point x='400' y='0'/><point x='400' "
      "y='400'/><point x='0' y='400'/></room>\n"
      "<pieceOfFurniture level='l0' name='Sofa' x='200' y='200' width='200' depth='90' "
      "height='80'/>\n"
      "<furnitureGroup level='l1' name='Group' x='200' y='200' width='160' depth='200' "
      "height='50'>\n"
      "  <pieceOfFurniture name='Bed' x='200' y='200' width='160' depth='200' height='50'/>\n"
      "</furnitureGroup>\n"
      "</home>\n";
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSh3dHomeXml(xml, "Levels.sh3d", issues);
  ASSERT_TRUE(scenes) << scenes.error().message;
  ASSERT_EQ(scenes->size(), 2u);
  EXPECT_TRUE(issues.empty());
  ASSERT_EQ((*scenes)[0].objects.size(), 1u);
  EXPECT_EQ((*scenes)[0].objects[0].label, "Sofa");
  EXPECT_NEAR((*scenes)[0].room_height_m, 2.6, 1e-9);
  ASSERT_EQ((*scenes)[1].objects.size(), 1u);
  EXPECT_EQ((*scenes)[1].objects[0].label, "Bed");  // the group's level is inherited
  EXPECT_NEAR((*scenes)[1].room_height_m, 2.4, 1e-9);
}

TEST(Sh3dReader, ReadsAHomeWithoutRoomsOrFurniture) {
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSh3dHomeXml(
      "<home><wall xStart='0' yStart='0' xEnd='100' yEnd='0' thickness='10'/></home>", "Empty.sh3d",
      issues);
  ASSERT_TRUE(scenes);
  EXPECT_TRUE(scenes->empty());
  EXPECT_TRUE(issues.empty());
}

TEST(Sh3dReader, FailsOnXmlThatDoesNotParseNamingFileAndOffset) {
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes =
      readSh3dHomeXml("<home>\n<room name='a'>\n<point x='0'\n</home>", "Broken.sh3d", issues);
  ASSERT_FALSE(scenes);
  EXPECT_NE(scenes.error().message.find("Broken.sh3d"), std::string::npos)
      << scenes.error().message;
  EXPECT_NE(scenes.error().message.find("offset"), std::string::npos) << scenes.error().message;
  EXPECT_FALSE(readSh3dHomeXml("<notahome/>", "Other.sh3d", issues));
}

TEST(Sh3dReader, FailsOnABrokenZipNamingTheFile) {
  TempDir dir;
  const fs::path path = dir.path() / "Corrupt.sh3d";
  std::ofstream(path) << "PK\x03\x04 this is not really a zip archive";
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSh3dHome(path.string(), issues);
  ASSERT_FALSE(scenes);
  EXPECT_NE(scenes.error().message.find("Corrupt.sh3d"), std::string::npos)
      << scenes.error().message;
  EXPECT_FALSE(readSh3dHome((dir.path() / "Missing.sh3d").string(), issues));
}

TEST(Sh3dReader, FailsOnAnArchiveWithoutHomeXml) {
  TempDir dir;
  const fs::path path = dir.path() / "Old.sh3d";
  writeZip(path, {{"Home", "serialized java"}});
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSh3dHome(path.string(), issues);
  ASSERT_FALSE(scenes);
  EXPECT_NE(scenes.error().message.find("no Home.xml"), std::string::npos)
      << scenes.error().message;
}

TEST(Sh3dReader, MapsRoomNamesToSceneTypes) {
  EXPECT_EQ(sh3dRoomType("Bedroom #1"), "bedroom");
  EXPECT_EQ(sh3dRoomType("Bedrom #3"), "bedroom");
  EXPECT_EQ(sh3dRoomType("Living Room"), "living room");
  EXPECT_EQ(sh3dRoomType("Salon"), "living room");
  EXPECT_EQ(sh3dRoomType("Study"), "office");
  EXPECT_EQ(sh3dRoomType("Dining room"), "dining room");
  EXPECT_EQ(sh3dRoomType("Corridor"), "hallway");
  EXPECT_EQ(sh3dRoomType("Entrance hall"), "hallway");
  EXPECT_EQ(sh3dRoomType("Laundry"), "laundry");
  EXPECT_EQ(sh3dRoomType("Garage"), "garage");
  EXPECT_EQ(sh3dRoomType("Bathroom"), "bathroom");
  EXPECT_EQ(sh3dRoomType("WC"), "bathroom");
  EXPECT_EQ(sh3dRoomType("Roof"), "");
  EXPECT_EQ(sh3dRoomType(""), "");
}

// ---- The demo homes -------------------------------------------------------------------

TEST(Sh3dCorpus, ReadsTheDemoHomes) {
  const fs::path folder = fs::path(SCENESEER_SHARED_DIR) / "corpora" / "sh3d-homes";
  if (!fs::is_directory(folder)) GTEST_SKIP() << "SKIPPED: " << folder.string() << " is absent";
  std::vector<fs::path> homes;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".sh3d") homes.push_back(entry.path());
  }
  ASSERT_EQ(homes.size(), 12u);
  ImportIssues issues;
  int furnished = 0, named = 0, pieces = 0, unknown_support = 0, on_objects = 0;
  for (const fs::path& home : homes) {
    kb::Result<std::vector<CorpusScene>> scenes = readSh3dHome(home.string(), issues);
    ASSERT_TRUE(scenes) << scenes.error().message;
    int furniture = 0;
    for (const CorpusScene& s : *scenes) {
      named += !s.room_name.empty();
      for (const CorpusObject& o : s.objects) {
        ++pieces;
        furniture += o.support != SupportKind::Wall || o.support_derived;  // not a door/window
        unknown_support += o.support == SupportKind::Unknown;
        on_objects += o.support == SupportKind::Object;
      }
    }
    furnished += furniture > 1;
  }
  EXPECT_EQ(furnished, 9);  // issue-7 holds one light, Sample and issue-1 no room with furniture
  EXPECT_GE(named, 60);
  EXPECT_LE(named, 75);
  EXPECT_GT(pieces, 900);
  EXPECT_GT(on_objects, 50);
  EXPECT_LT(unknown_support, pieces / 50);
  EXPECT_TRUE(
      std::none_of(issues.begin(), issues.end(), [](const ImportIssue& i) { return i.skipped; }));
}

}  // namespace
}  // namespace kbuild
