// Edit commands as people say them (issue 14): the text side (splitting a line, rewriting
// everyday phrasings, reading turns, colours and clearing) with no KB, then every example of
// the issue applied to rooms generated over the real KB (real_kb.h), each checked with the
// metrics.md predicates and "nothing else moved". Scenes are generated once per test binary.
#include "generate/edit_phrasing.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <map>
#include <regex>

#include "generate/editor.h"
#include "generate/real_kb.h"
#include "generate/relations.h"
#include "generate/scene_geometry.h"

namespace {

using generate::EditClause;
using generate::Editor;
using generate::Scene;
using generate::SceneObject;

// --- The text side ------------------------------------------------------------------------------

TEST(EditPhrasing, SplitsALineAtEachCommandVerbButNotInsideAPlace) {
  EXPECT_EQ(generate::splitCommands("Add a lamp and move the chair to the left"),
            (std::vector<std::string>{"add a lamp", "move the chair to the left"}));
  EXPECT_EQ(generate::splitCommands("put a plant between the sofa and the wall"),
            (std::vector<std::string>{"put a plant between the sofa and the wall"}));
  EXPECT_EQ(generate::splitCommands("remove the dresser, then move the chair closer to the bed"),
            (std::vector<std::string>{"remove the dresser", "move the chair closer to the bed"}));
  EXPECT_EQ(generate::splitCommands("look at the chairs and remove the left one"),
            (std::vector<std::string>{"look at the chairs", "remove the left chair"}));
  EXPECT_EQ(generate::splitCommands("add two nightstands, one on each side of the bed"),
            (std::vector<std::string>{"add two nightstands, one on each side of the bed"}));
  EXPECT_EQ(generate::splitCommands("add a lamp, move the chair"),
            (std::vector<std::string>{"add a lamp", "move the chair"}));
}

TEST(EditPhrasing, RewritesAmountsGroupsAndPlacesToTheCommandLanguage) {
  EXPECT_EQ(generate::rewritePhrasing("move the table 30 cm to the right"),
            "move the table to the right by 30 cm");
  EXPECT_EQ(generate::rewritePhrasing("move the lamp half a metre forward"),
            "move the lamp forward by 50 cm");
  EXPECT_EQ(generate::rewritePhrasing("remove one of the armchairs"), "remove an armchair");
  EXPECT_EQ(generate::rewritePhrasing("add two more chairs"), "add two chairs");
  EXPECT_EQ(generate::rewritePhrasing("remove the left armchair"),
            "remove the armchair on the left");
  EXPECT_EQ(generate::rewritePhrasing("move the chair to the left by 20 cm"),
            "move the chair to the left by 20 cm");
  EXPECT_EQ(generate::rewritePhrasing("move the table to the center of the room"),
            "move the table in the center of the room");
  EXPECT_EQ(generate::rewritePhrasing("swap the coffee table for a round one"),
            "swap the coffee table for a round coffee table");
}

TEST(EditPhrasing, ReadsTurnsByAngleQuarterAndAround) {
  EditClause c = generate::readClause("rotate the coffee table by 90 degrees");
  EXPECT_EQ(c.kind, EditClause::Kind::Turn);
  EXPECT_EQ(c.object, "the coffee table");
  EXPECT_DOUBLE_EQ(c.turn_deg, 90);
  EXPECT_DOUBLE_EQ(generate::readClause("turn the chair a quarter turn").turn_deg, 90);
  EXPECT_DOUBLE_EQ(generate::readClause("spin the lamp around").turn_deg, 180);
  EXPECT_DOUBLE_EQ(generate::readClause("rotate the bed 45 degrees").turn_deg, 45);
  // "to face X" is a move with a facing goal, for the parser.
  EXPECT_EQ(generate::readClause("turn the chair to face the bed").kind, EditClause::Kind::Parsed);
  EXPECT_EQ(generate::readClause("rotate").kind, EditClause::Kind::Refused);
}

TEST(EditPhrasing, ReadsColoursAndClearingASurface) {
  EditClause c = generate::readClause("paint the sofa blue");
  EXPECT_EQ(c.kind, EditClause::Kind::Recolour);
  EXPECT_EQ(c.object, "the sofa");
  EXPECT_EQ(c.word, "blue");
  c = generate::readClause("delete everything on the coffee table");
  EXPECT_EQ(c.kind, EditClause::Kind::ClearOn);
  EXPECT_EQ(c.object, "the coffee table");
}

// --- The examples on generated rooms -----------------------------------------------------

const Scene& room(const std::string& which) {
  static std::map<std::string, Scene> scenes;
  static const std::map<std::string, std::pair<std::string, int>> texts = {
      {"living",
       {"A living room with a sofa, a coffee table in front of the sofa, a bowl on the coffee "
        "table, a television on a tv stand, two armchairs and a floor lamp.",
        1}},
      {"bedroom", {"A bedroom with a bed, a nightstand, a wardrobe and a chair.", 2}},
      {"coffee", {"There is a coffee table and a sofa.", 1}},
      {"dining",
       {"A dining room with a dining table, four chairs around the dining table and a bowl on "
        "the dining table.",
        3}},
  };
  if (!scenes.count(which)) {
    const auto& [text, seed] = texts.at(which);
    scenes[which] = kbtest::generated(text, seed);
  }
  return scenes[which];
}

struct Applied {
  Scene before, after;
  bool ok = false;
  std::string error;
  std::vector<std::string> messages;
};

Applied applyTo(const Scene& scene, const std::string& command) {
  Editor editor(*kbtest::realKb().kb, *kbtest::realKb().parser, scene);
  Applied a;
  a.before = editor.scene();
  auto step = editor.apply(command);
  a.ok = step.ok();
  if (step)
    a.messages = step->messages;
  else
    a.error = step.error().message;
  a.after = editor.scene();
  return a;
}

std::vector<const SceneObject*> all(const Scene& s, const std::string& category) {
  std::vector<const SceneObject*> out;
  for (const SceneObject& o : s.objects) {
    if (o.category == category || kbtest::realKb().kb->taxonomy().isA(o.category, category))
      out.push_back(&o);
  }
  return out;
}

const SceneObject* first(const Scene& s, const std::string& category) {
  auto v = all(s, category);
  return v.empty() ? nullptr : v.front();
}

bool holds(const Scene& s, const std::string& rel, const std::string& a, const std::string& b) {
  auto g = generate::sceneGeometry(s, kbtest::realKb().kb.get());
  if (!g) return false;
  auto h = generate::relationHolds(*g, rel, {g->indexOf(a)}, {g->indexOf(b)});
  return h && *h;
}

double turnDeg(const SceneObject& now, const SceneObject& was) {
  return std::remainder(now.yaw_rad - was.yaw_rad, 2 * kb::kPi) * 180 / kb::kPi;
}

double shift(const SceneObject& now, const SceneObject& was) {
  return std::hypot(now.position_m.x - was.position_m.x, now.position_m.y - was.position_m.y);
}

// Objects other than `except` and what rests on them are exactly where they were.
void expectNothingElseMoved(const Applied& a, const std::vector<std::string>& except) {
  for (const SceneObject& was : a.before.objects) {
    bool skip = false;
    for (std::string p = was.id; !p.empty() && p != "floor" && p != "wall";) {
      if (std::find(except.begin(), except.end(), p) != except.end()) skip = true;
      const SceneObject* o = a.before.find(p);
      p = o ? o->support_parent : "";
    }
    if (skip) continue;
    const SceneObject* now = a.after.find(was.id);
    ASSERT_NE(now, nullptr) << was.id << " disappeared";
    EXPECT_LT(shift(*now, was), 1e-6) << was.id << " moved";
    EXPECT_NEAR(turnDeg(*now, was), 0, 1e-4) << was.id << " turned";
  }
}

#define LIVING()                                           \
  REQUIRE_REAL_KB();                                       \
  const Scene& scene = room("living");                     \
  const SceneObject* table = first(scene, "coffee table"); \
  ASSERT_NE(table, nullptr)

TEST(EditCommands, RotateByNinetyDegreesTurnsInPlaceOrSaysWhatItWouldHit) {
  LIVING();
  Applied a = applyTo(scene, "rotate the coffee table by 90 degrees");
  if (!a.ok) {
    EXPECT_NE(a.error.find("collide"), std::string::npos) << a.error;
    return;
  }
  const SceneObject* now = a.after.find(table->id);
  EXPECT_NEAR(std::abs(turnDeg(*now, *table)), 90, 1);
  EXPECT_LT(shift(*now, *table), 0.5);
  EXPECT_EQ(now->support_parent, table->support_parent);
  expectNothingElseMoved(a, {table->id});
}

TEST(EditCommands, TurnToFaceIsNeverAMoveAcrossTheRoom) {
  LIVING();
  const SceneObject* sofa = first(scene, "sofa");
  const SceneObject* tv = first(scene, "television");
  ASSERT_TRUE(sofa && tv);
  Applied a = applyTo(scene, "turn the sofa to face the tv");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_TRUE(holds(a.after, "facing", sofa->id, tv->id));
  EXPECT_LT(shift(*a.after.find(sofa->id), *sofa), 0.5);
  expectNothingElseMoved(a, {sofa->id});
}

TEST(EditCommands, MoveTheTvToFaceTheCouchKeepsItOnItsStand) {
  LIVING();
  const SceneObject* tv = first(scene, "television");
  const SceneObject* sofa = first(scene, "sofa");
  ASSERT_TRUE(tv && sofa);
  Applied a = applyTo(scene, "move the tv to face the couch");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.after.find(tv->id)->support_parent, tv->support_parent);
  EXPECT_TRUE(holds(a.after, "facing", tv->id, sofa->id));
  expectNothingElseMoved(a, {tv->id});
}

TEST(EditCommands, TheMiddleOfTheTableIsTheCentreOfItsSurface) {
  LIVING();
  const SceneObject* bowl = first(scene, "bowl");
  ASSERT_NE(bowl, nullptr);
  Applied a = applyTo(scene, "put the bowl in the middle of the coffee table");
  ASSERT_TRUE(a.ok) << a.error;
  const SceneObject* now = a.after.find(bowl->id);
  EXPECT_EQ(now->support_parent, table->id);
  EXPECT_LT(shift(*now, *table), 0.15);
  expectNothingElseMoved(a, {bowl->id});
}

TEST(EditCommands, PaintingTheSofaBlueKeepsItWhereItIsAndSaysHow) {
  LIVING();
  const SceneObject* sofa = first(scene, "sofa");
  ASSERT_NE(sofa, nullptr);
  for (const char* command : {"make the sofa blue", "paint the sofa blue"}) {
    Applied a = applyTo(scene, command);
    ASSERT_TRUE(a.ok) << command << ": " << a.error;
    const SceneObject* now = a.after.find(sofa->id);
    bool blue = now->tint_colour == "blue";
    if (auto m = kbtest::realKb().kb->model(now->model_id); m && m->has_value()) {
      for (const auto& c : m->value().colours) blue = blue || c == "blue";
    }
    EXPECT_TRUE(blue) << command;
    EXPECT_LT(shift(*now, *sofa), 0.05);
    ASSERT_FALSE(a.messages.empty());
    EXPECT_TRUE(a.messages.back().find("tinted") != std::string::npos ||
                a.messages.back().find("model") != std::string::npos)
        << a.messages.back();
    expectNothingElseMoved(a, {sofa->id});
  }
}

TEST(EditCommands, MakeTheTableWoodenGivesItWood) {
  LIVING();
  Applied a = applyTo(scene, "make the coffee table wooden");
  ASSERT_TRUE(a.ok) << a.error;
  const SceneObject* now = a.after.find(table->id);
  bool wood = now->tint_material == "wood";
  if (auto m = kbtest::realKb().kb->model(now->model_id); m && m->has_value()) {
    for (const auto& w : m->value().materials) wood = wood || w == "wood";
  }
  EXPECT_TRUE(wood);
}

TEST(EditCommands, OneOfTheArmchairsAndAnArmchairRemoveExactlyOne) {
  LIVING();
  const size_t before = all(scene, "armchair").size();
  ASSERT_GE(before, 2u);
  for (const char* command : {"remove one of the armchairs", "remove an armchair"}) {
    Applied a = applyTo(scene, command);
    ASSERT_TRUE(a.ok) << command << ": " << a.error;
    EXPECT_EQ(all(a.after, "armchair").size(), before - 1) << command;
  }
}

TEST(EditCommands, AddTwoMoreArmchairsAddsTwo) {
  LIVING();
  const size_t before = all(scene, "armchair").size();
  Applied a = applyTo(scene, "add two more armchairs");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(all(a.after, "armchair").size(), before + 2);
  expectNothingElseMoved(a, {});
}

TEST(EditCommands, DeleteEverythingOnTheCoffeeTableKeepsTheTable) {
  LIVING();
  Applied a = applyTo(scene, "delete everything on the coffee table");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_NE(a.after.find(table->id), nullptr);
  for (const SceneObject& o : a.after.objects) EXPECT_NE(o.support_parent, table->id) << o.id;
}

TEST(EditCommands, TheMiddleOfTheRoomIsAPlace) {
  LIVING();
  for (const char* command : {"move the coffee table to the center of the room",
                              "move the coffee table to the middle of the room"}) {
    Applied a = applyTo(scene, command);
    ASSERT_TRUE(a.ok) << command << ": " << a.error;
    double x = 0, y = 0;
    for (const auto& v : scene.room.polygon) {
      x += v.x;
      y += v.y;
    }
    x /= scene.room.polygon.size();
    y /= scene.room.polygon.size();
    const SceneObject* now = a.after.find(table->id);
    EXPECT_LT(std::hypot(now->position_m.x - x, now->position_m.y - y), 0.7) << command;
    expectNothingElseMoved(a, {table->id});
  }
}

TEST(EditCommands, TheWallIsAPlaceForBetween) {
  LIVING();
  Applied a = applyTo(scene, "put a plant between the sofa and the wall");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(all(a.after, "plant").size(), all(scene, "plant").size() + 1);
}

TEST(EditCommands, TheArmchairOnTheLeftIsTheLeftmostInTheView) {
  LIVING();
  auto chairs = all(scene, "armchair");
  ASSERT_GE(chairs.size(), 2u);
  const generate::ViewAxes v = generate::viewAxes(*scene.camera);
  const SceneObject* leftmost = chairs.front();
  for (auto* c : chairs) {
    if (c->position_m.x * v.right.x + c->position_m.y * v.right.y <
        leftmost->position_m.x * v.right.x + leftmost->position_m.y * v.right.y)
      leftmost = c;
  }
  Applied a = applyTo(scene, "remove the armchair on the left");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.after.find(leftmost->id), nullptr);
  EXPECT_EQ(all(a.after, "armchair").size(), chairs.size() - 1);
}

double alongRight(const Scene& s, const SceneObject& o) {
  const generate::ViewAxes v = generate::viewAxes(*s.camera);
  return o.position_m.x * v.right.x + o.position_m.y * v.right.y;
}

TEST(EditCommands, TheSecondChairFromTheLeftIsTheSecondLeftmostInTheView) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("dining");
  auto chairs = all(scene, "chair");
  ASSERT_GE(chairs.size(), 3u);
  std::sort(chairs.begin(), chairs.end(), [&](auto* a, auto* b) {
    return alongRight(scene, *a) < alongRight(scene, *b);
  });
  Applied a = applyTo(scene, "remove the second chair from the left");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(a.after.find(chairs[1]->id), nullptr);
  EXPECT_NE(a.after.find(chairs[0]->id), nullptr);
  EXPECT_EQ(all(a.after, "chair").size(), chairs.size() - 1);
}

TEST(EditCommands, APlantAddedAtTheBackStandsBeyondTheRoomsMiddleInTheView) {
  LIVING();
  Applied a = applyTo(scene, "add a plant at the back");
  ASSERT_TRUE(a.ok) << a.error;
  ASSERT_EQ(all(a.after, "plant").size(), all(scene, "plant").size() + 1);
  const SceneObject* plant = nullptr;
  for (auto* p : all(a.after, "plant"))
    if (!scene.find(p->id)) plant = p;
  ASSERT_NE(plant, nullptr);
  const generate::ViewAxes v = generate::viewAxes(*scene.camera);
  double cx = 0, cy = 0;
  for (const kb::Vec2& p : scene.room.polygon) cx += p.x, cy += p.y;
  cx /= scene.room.polygon.size();
  cy /= scene.room.polygon.size();
  EXPECT_GT((plant->position_m.x - cx) * v.forward.x + (plant->position_m.y - cy) * v.forward.y, 0)
      << a.messages.front();
  expectNothingElseMoved(a, {});
}

// A wider armchair for a dining chair backs off the table by the least distance: the table
// and the other chairs stay where they were.
TEST(EditCommands, AReplacementThatWouldTouchANeighbourMovesAsideInstead) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("dining");
  Applied a = applyTo(scene, "replace a chair with an armchair");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(all(a.after, "armchair").size(), all(scene, "armchair").size() + 1);
  std::vector<std::string> chairs;
  for (auto* c : all(scene, "chair")) chairs.push_back(c->id);
  expectNothingElseMoved(a, chairs);
  for (auto* c : all(scene, "chair")) {
    if (a.after.find(c->id)) {
      EXPECT_LT(shift(*a.after.find(c->id), *c), 1e-6) << c->id << " moved";
    }
  }
}

// The replacement keeps the id and the model (the KB has one rug): the tint it says it gives
// is on the object, not dropped for the old one's.
TEST(EditCommands, ChangingTheRugToARedRugTintsItWhenNoModelIsRed) {
  REQUIRE_REAL_KB();
  Applied added = applyTo(kbtest::generated("A sofa and an armchair.", 1), "add a rug in front of the sofa");
  ASSERT_TRUE(added.ok) << added.error;
  ASSERT_EQ(all(added.after, "rug").size(), 1u);
  Applied a = applyTo(added.after, "change the rug to a red rug");
  ASSERT_TRUE(a.ok) << a.error;
  const SceneObject* rug = first(a.after, "rug");
  ASSERT_NE(rug, nullptr);
  auto model = kbtest::realKb().kb->model(rug->model_id);
  ASSERT_TRUE(model.ok() && model->has_value()) << rug->model_id;
  const std::vector<std::string>& colours = model->value().colours;
  const bool red_model = std::count(colours.begin(), colours.end(), "red") > 0;
  EXPECT_TRUE(red_model || rug->tint_colour == "red") << rug->model_id << " tint '" << rug->tint_colour << "'";
  if (!red_model) EXPECT_GT(rug->tint_rgb[0], rug->tint_rgb[1]);
}

// "In the corner" is a place on the room's floor, even for what often stands on tables.
TEST(EditCommands, APlantAddedInTheCornerStandsOnTheFloorInACorner) {
  REQUIRE_REAL_KB();
  Applied a = applyTo(room("dining"), "add a plant in the corner");
  ASSERT_TRUE(a.ok) << a.error;
  std::vector<const SceneObject*> plants = all(a.after, "plant");
  ASSERT_EQ(plants.size(), all(a.before, "plant").size() + 1);
  const SceneObject* plant = plants.back();
  EXPECT_EQ(plant->support_parent, "floor");
  double nearest = 1e9;
  for (const kb::Vec2& corner : a.after.room.polygon)
    for (const kb::Vec2& f : plant->box().footprint()) nearest = std::min(nearest, std::hypot(f.x - corner.x, f.y - corner.y));
  EXPECT_LT(nearest, 0.6);
}

// A smaller rug is no thinner.
TEST(EditCommands, ASmallerRugKeepsItsThickness) {
  REQUIRE_REAL_KB();
  Applied added = applyTo(kbtest::generated("A sofa and an armchair.", 1), "add a rug in front of the sofa");
  ASSERT_TRUE(added.ok) << added.error;
  const SceneObject* rug = first(added.after, "rug");
  ASSERT_NE(rug, nullptr);
  Applied a = applyTo(added.after, "make the rug smaller");
  ASSERT_TRUE(a.ok) << a.error;
  const SceneObject* now = a.after.find(rug->id);
  ASSERT_NE(now, nullptr);
  EXPECT_LT(now->size_m.x, rug->size_m.x * 0.9);
  EXPECT_NEAR(now->size_m.z, rug->size_m.z, 1e-6);
}

// (In the living room the armchairs leave no room for it: that is refused, and here there is room.)
TEST(EditCommands, ScalingTwiceAsBigKeepsTheTableHeight) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("coffee");
  const SceneObject* table = first(scene, "coffee table");
  ASSERT_NE(table, nullptr);
  Applied a = applyTo(scene, "make the coffee table twice as big");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_NEAR(a.after.find(table->id)->size_m.z, table->size_m.z, 1e-6);
  EXPECT_NEAR(a.after.find(table->id)->size_m.x, 2 * table->size_m.x, 1e-6);
}

TEST(EditCommands, ReplacingKeepsPositionOrientationAndSupport) {
  LIVING();
  const SceneObject* sofa = first(scene, "sofa");
  ASSERT_NE(sofa, nullptr);
  Applied a = applyTo(scene, "replace the sofa with a blue sofa");
  ASSERT_TRUE(a.ok) << a.error;
  const SceneObject* now = first(a.after, "sofa");
  ASSERT_NE(now, nullptr);
  EXPECT_LT(shift(*now, *sofa), 0.1);
  EXPECT_NEAR(turnDeg(*now, *sofa), 0, 1);
  EXPECT_EQ(now->support_parent, sofa->support_parent);
}

TEST(EditCommands, ARoundOneIsTheReplacedKindAndAMissingShapeIsSaid) {
  LIVING();
  for (const char* command : {"replace the coffee table with a round coffee table",
                              "swap the coffee table for a round one"}) {
    Applied a = applyTo(scene, command);
    ASSERT_TRUE(a.ok) << command << ": " << a.error;
    EXPECT_EQ(all(a.after, "coffee table").size(), all(scene, "coffee table").size()) << command;
    const SceneObject* now = first(a.after, "coffee table");
    std::string name = now->model_name;
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    bool said = false;
    for (const std::string& m : a.messages) said = said || m.find("round") != std::string::npos;
    EXPECT_TRUE(said || name.find("round") != std::string::npos) << command;
  }
}

TEST(EditCommands, SeveralCommandsInALineAreAllOrNothingAndNameTheFailingPart) {
  LIVING();
  Applied a = applyTo(scene, "add a lamp and move the sofa to the left");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(all(a.after, "lamp").size(), all(scene, "lamp").size() + 1);
  Applied b = applyTo(scene, "add a lamp and remove the unicorn");
  ASSERT_FALSE(b.ok);
  EXPECT_NE(b.error.find("unicorn"), std::string::npos) << b.error;
  EXPECT_EQ(b.after.objects.size(), scene.objects.size());
}

TEST(EditCommands, TurnTheChairToFaceTheBedStaysWhereItIs) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("bedroom");
  const SceneObject* chair = first(scene, "chair");
  const SceneObject* bed = first(scene, "bed");
  ASSERT_TRUE(chair && bed);
  Applied a = applyTo(scene, "turn the chair to face the bed");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_TRUE(holds(a.after, "facing", chair->id, bed->id));
  EXPECT_LT(shift(*a.after.find(chair->id), *chair), 0.5);
  expectNothingElseMoved(a, {chair->id});
}

TEST(EditCommands, MakingTheBedSmallerKeepsItsHeight) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("bedroom");
  const SceneObject* bed = first(scene, "bed");
  ASSERT_NE(bed, nullptr);
  Applied a = applyTo(scene, "make the bed smaller");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_NEAR(a.after.find(bed->id)->size_m.z, bed->size_m.z, 1e-6);
  EXPECT_LT(a.after.find(bed->id)->size_m.x, bed->size_m.x);
}

TEST(EditCommands, ARemovedChairIsAnyOneByTheStatedRule) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("dining");
  const size_t chairs = all(scene, "chair").size();
  ASSERT_GE(chairs, 2u);
  Applied a = applyTo(scene, "remove a chair");
  ASSERT_TRUE(a.ok) << a.error;
  EXPECT_EQ(all(a.after, "chair").size(), chairs - 1);
  bool said = false;
  for (const std::string& m : a.messages)
    said = said || m.find("nearest the viewer") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(EditCommands, EveryPhrasingAnAmbiguityMessageSuggestsIsAccepted) {
  REQUIRE_REAL_KB();
  const Scene& scene = room("dining");
  Applied a = applyTo(scene, "remove the chair");
  ASSERT_FALSE(a.ok);
  std::smatch m;
  std::string rest = a.error;
  int suggested = 0;
  while (std::regex_search(rest, m, std::regex("\"([^\"]+)\""))) {
    Applied b = applyTo(scene, "remove " + m[1].str());
    EXPECT_TRUE(b.ok) << "suggested \"" << m[1].str() << "\" is refused: " << b.error;
    ++suggested;
    rest = m.suffix();
  }
  EXPECT_GE(suggested, 2) << a.error;
}

}  // namespace
