// Relation predicates, plausibility rates and gold-case figures of metrics.md.
#include "generate/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "generate/appearance.h"
#include "generate/model_fixture.h"
#include "generate/box_tests.h"
#include "generate/relations.h"

namespace generate {
namespace {

SceneObject object(const std::string& id, const std::string& category, kb::Vec3 position,
                   kb::Vec3 size, double yaw = 0, const std::string& parent = "floor") {
  SceneObject o;
  o.id = id;
  o.category = category;
  o.position_m = position;
  o.size_m = size;
  o.yaw_rad = yaw;
  o.support_parent = parent;
  return o;
}

Scene room(std::vector<SceneObject> objects) {
  Scene s;
  s.id = "t";
  s.room.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  s.room.height_m = 2.6;
  s.objects = std::move(objects);
  s.camera = Camera{{2, -2, 1.6}, {2, 1.5, 0.8}, {0, 0, 1}, 60};  // looking along +Y
  return s;
}

SceneGeometry geometryOf(const Scene& s) {
  kb::Result<SceneGeometry> g = sceneGeometry(s, nullptr);
  EXPECT_TRUE(g.ok());
  return *g;
}

bool holds(const Scene& s, const std::string& rel, const std::string& a,
           const std::string& b = "") {
  const SceneGeometry g = geometryOf(s);
  std::vector<int> as, bs;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    if (s.objects[i].id.rfind(a, 0) == 0) as.push_back(static_cast<int>(i));
    if (!b.empty() && s.objects[i].id.rfind(b, 0) == 0) bs.push_back(static_cast<int>(i));
  }
  std::optional<bool> r = relationHolds(g, rel, as, bs);
  EXPECT_TRUE(r.has_value()) << rel;
  return r.value_or(false);
}

const SceneObject kTable = object("table", "table", {2, 1.5, 0}, {1.2, 0.8, 0.75});

TEST(OnRelation, CupOnPlateOnTableIsOnTheTable) {
  const Scene s =
      room({kTable, object("plate", "plate", {2, 1.5, 0.75}, {0.25, 0.25, 0.05}, 0, "table"),
            object("cup", "cup", {2.02, 1.5, 0.80}, {0.08, 0.08, 0.1}, 0, "plate")});
  EXPECT_TRUE(holds(s, "on", "cup", "plate"));
  EXPECT_TRUE(holds(s, "on", "cup", "table"));
  EXPECT_FALSE(holds(s, "on", "table", "cup"));
}

TEST(OnRelation, FailsWhenFloatingOrBesideTheTable) {
  EXPECT_FALSE(holds(room({kTable, object("cup", "cup", {2, 1.5, 0.95}, {0.1, 0.1, 0.1})}), "on",
                     "cup", "table"));
  EXPECT_FALSE(holds(room({kTable, object("cup", "cup", {2.8, 1.5, 0.75}, {0.1, 0.1, 0.1})}), "on",
                     "cup", "table"));
}

TEST(OnRelation, AcceptsARestOnAnInteriorSupportSurface) {
  const kb::OrientedBox shelf{{1, 1, 0}, 0, {0.8, 0.3, 1.8}};
  const kb::OrientedBox book{{1, 1, 0.42}, 0, {0.2, 0.15, 0.25}};
  EXPECT_FALSE(restsOnBox(book, shelf));
  EXPECT_TRUE(restsOnBox(book, shelf, {{0.4, {}, true}}));
}

TEST(UnderRelation, BoxBelowTheTopIsUnderButNotWhenOnIt) {
  EXPECT_TRUE(holds(room({kTable, object("box", "box", {2, 1.5, 0}, {0.3, 0.3, 0.5})}), "under",
                    "box", "table"));
  EXPECT_FALSE(holds(room({kTable, object("box", "box", {3.2, 1.5, 0}, {0.3, 0.3, 0.5})}), "under",
                     "box", "table"));
  EXPECT_FALSE(holds(room({kTable, object("box", "box", {2, 1.5, 0.75}, {0.3, 0.3, 0.2})}), "under",
                     "box", "table"));
}

TEST(AboveRelation, LampHangingOverTheTable) {
  EXPECT_TRUE(holds(room({kTable, object("lamp", "lamp", {2.6, 1.5, 2.0}, {0.4, 0.4, 0.3})}),
                    "above", "lamp", "table"));
  EXPECT_FALSE(holds(room({kTable, object("lamp", "lamp", {3.5, 1.5, 2.0}, {0.4, 0.4, 0.3})}),
                     "above", "lamp", "table"));
  EXPECT_FALSE(holds(room({kTable, object("lamp", "lamp", {2, 1.5, 0.3}, {0.4, 0.4, 0.3})}),
                     "above", "lamp", "table"));
}

TEST(InsideRelation, CentreInsideTheBox) {
  const Scene s = room({object("bookcase", "bookcase", {1, 2.8, 0}, {0.8, 0.3, 1.8}),
                        object("book", "book", {1, 2.8, 0.42}, {0.2, 0.15, 0.25}),
                        object("ball", "ball", {2, 2.8, 0}, {0.2, 0.2, 0.2})});
  EXPECT_TRUE(holds(s, "inside", "book", "bookcase"));
  EXPECT_FALSE(holds(s, "inside", "ball", "bookcase"));
}

TEST(NextToAndNear, FollowTheGapAndVerticalOverlap) {
  const SceneObject a = object("a", "box", {1, 1, 0}, {0.5, 0.5, 0.5});
  EXPECT_TRUE(holds(room({a, object("b", "box", {1.8, 1, 0}, {0.5, 0.5, 0.5})}), "next_to", "a",
                    "b"));  // gap 0.3
  EXPECT_FALSE(holds(room({a, object("b", "box", {2.2, 1, 0}, {0.5, 0.5, 0.5})}), "next_to", "a",
                     "b"));  // gap 0.7
  EXPECT_FALSE(holds(room({a, object("b", "box", {1.8, 1, 2.0}, {0.5, 0.5, 0.3})}), "next_to", "a",
                     "b"));  // above
  EXPECT_TRUE(holds(room({a, object("b", "box", {2.2, 1, 0}, {0.5, 0.5, 0.5})}), "near", "a", "b"));
  EXPECT_FALSE(holds(room({a, object("b", "box", {3.5, 1, 0}, {0.5, 0.5, 0.5})}), "near", "a",
                     "b"));  // gap 2.0
}

TEST(LeftRightRelation, FollowTheCameraRightAxis) {
  // The camera looks along +Y, so its right is +X.
  const Scene s = room({kTable, object("lamp", "lamp", {0.8, 1.5, 0}, {0.3, 0.3, 1.5}),
                        object("bin", "bin", {3.2, 1.5, 0}, {0.3, 0.3, 0.4})});
  EXPECT_TRUE(holds(s, "left_of", "lamp", "table"));
  EXPECT_FALSE(holds(s, "right_of", "lamp", "table"));
  EXPECT_TRUE(holds(s, "right_of", "bin", "table"));
  Scene turned = s;
  turned.camera = Camera{{2, 5, 1.6}, {2, 1.5, 0.8}, {0, 0, 1}, 60};  // from the other side
  EXPECT_TRUE(holds(turned, "right_of", "lamp", "table"));
}

TEST(FrontBehindRelation, UseTheReferenceFrontWhenItHasOne) {
  // A desk at yaw 0 faces -Y: the chair at smaller y is in front of it.
  const SceneObject desk = object("desk", "desk", {2, 2, 0}, {1.2, 0.6, 0.75});
  const SceneObject chair = object("chair", "chair", {2, 1.2, 0}, {0.5, 0.5, 0.9}, kb::kPi);
  EXPECT_TRUE(holds(room({desk, chair}), "in_front_of", "chair", "desk"));
  EXPECT_FALSE(holds(room({desk, chair}), "behind", "chair", "desk"));
  SceneObject turned = desk;
  turned.yaw_rad = kb::kPi;  // now facing +Y
  EXPECT_TRUE(holds(room({turned, chair}), "behind", "chair", "desk"));
}

TEST(FrontBehindRelation, FallBackToTheViewWithoutAFront) {
  SceneObject vase = object("vase", "vase", {2, 2, 0}, {0.3, 0.3, 0.5});
  vase.has_front = false;
  const SceneObject ball = object("ball", "ball", {2, 1.2, 0}, {0.2, 0.2, 0.2});
  EXPECT_TRUE(holds(room({vase, ball}), "in_front_of", "ball", "vase"));  // nearer the camera
  EXPECT_FALSE(holds(room({vase, ball}), "behind", "ball", "vase"));
}

TEST(FacingRelation, FrontPointsAtTheOtherCentre) {
  const SceneObject tv = object("tv", "tv", {2, 2.8, 0}, {1.0, 0.2, 0.6});
  EXPECT_TRUE(holds(room({tv, object("sofa", "sofa", {2, 0.8, 0}, {2, 0.9, 0.8}, kb::kPi)}), "facing",
                    "sofa", "tv"));
  EXPECT_FALSE(holds(room({tv, object("sofa", "sofa", {2, 0.8, 0}, {2, 0.9, 0.8}, 0)}), "facing",
                     "sofa", "tv"));
}

TEST(AroundRelation, TwoOppositeChairsSurroundTheTable) {
  const SceneObject north = object("chair-1", "chair", {2, 2.15, 0}, {0.45, 0.45, 0.9});
  const SceneObject south = object("chair-2", "chair", {2, 0.85, 0}, {0.45, 0.45, 0.9}, kb::kPi);
  const SceneObject south_east =
      object("chair-3", "chair", {2.5, 0.85, 0}, {0.45, 0.45, 0.9}, kb::kPi);
  EXPECT_TRUE(holds(room({kTable, north, south}), "around", "chair", "table"));
  EXPECT_FALSE(holds(room({kTable, south, south_east}), "around", "chair", "table"));
  EXPECT_FALSE(holds(room({kTable, north}), "around", "chair", "table"));
}

TEST(AroundRelation, ThreeChairsMustSpanMoreThanAHalfTurn) {
  std::vector<kb::OrientedBox> spread, bunched;
  const kb::OrientedBox table{{0, 0, 0}, 0, {1, 1, 0.75}};
  for (const double a : {0.0, 2.1, 4.2})
    spread.push_back({{0.8 * std::cos(a), 0.8 * std::sin(a), 0}, 0, {0.4, 0.4, 0.9}});
  for (const double a : {0.0, 0.8, 1.6})
    bunched.push_back({{0.8 * std::cos(a), 0.8 * std::sin(a), 0}, 0, {0.4, 0.4, 0.9}});
  EXPECT_TRUE(aroundBoxes(spread, table));
  EXPECT_FALSE(aroundBoxes(bunched, table));
}

TEST(AgainstWall, ChairBackThreeCentimetresFromTheWall) {
  // yaw 0: front -Y, back +Y towards the north wall y = 3; the back is at 2.72 + 0.25 = 2.97.
  EXPECT_TRUE(holds(room({object("chair", "chair", {2, 2.72, 0}, {0.5, 0.5, 0.9})}), "against_wall",
                    "chair"));
  EXPECT_FALSE(holds(room({object("chair", "chair", {2, 2.5, 0}, {0.5, 0.5, 0.9})}), "against_wall",
                     "chair"));
  // Facing the wall: its front, not its back, is near it.
  EXPECT_FALSE(holds(room({object("chair", "chair", {2, 2.72, 0}, {0.5, 0.5, 0.9}, kb::kPi)}),
                     "against_wall", "chair"));
  // Turned 30 degrees: not parallel.
  EXPECT_FALSE(holds(room({object("chair", "chair", {2, 2.72, 0}, {0.5, 0.5, 0.9}, 0.52)}),
                     "against_wall", "chair"));
  // West wall x = 0 with yaw pi/2 (front +X).
  EXPECT_TRUE(holds(room({object("sofa", "sofa", {0.46, 1.5, 0}, {2, 0.9, 0.8}, kb::kPi / 2)}),
                    "against_wall", "sofa"));
}

TEST(OnWall, PaintingHangingAboveTheFloor) {
  SceneObject painting =
      object("painting", "painting", {2, 2.985, 1.2}, {0.8, 0.03, 0.6}, 0, "wall");
  EXPECT_TRUE(holds(room({painting}), "on_wall", "painting"));
  painting.position_m.z = 0.05;
  EXPECT_FALSE(holds(room({painting}), "on_wall", "painting"));
}

TEST(Relations, UnknownNameIsNotARelation) {
  const SceneGeometry g = geometryOf(room({kTable}));
  EXPECT_FALSE(relationHolds(g, "beside-ish", {0}, {0}).has_value());
}

TEST(Plausibility, OverlappingBoxesCollideButAChildOnItsParentDoesNot) {
  const Scene overlap = room({object("a", "box", {1, 1, 0}, {0.6, 0.6, 0.6}),
                              object("b", "box", {1.4, 1, 0}, {0.6, 0.6, 0.6})});
  Plausibility p = plausibility(geometryOf(overlap));
  EXPECT_EQ(p.collision.met, 2);
  EXPECT_EQ(p.collision.total, 2);

  const Scene resting =
      room({kTable, object("cup", "cup", {2, 1.5, 0.75}, {0.1, 0.1, 0.1}, 0, "table")});
  p = plausibility(geometryOf(resting));
  EXPECT_EQ(p.collision.met, 0);
  EXPECT_EQ(p.unsupported.met, 0);

  // Without a mesh, a bookcase is a solid box: a book inside it is a collision (the mesh
  // test with a real bookcase finds the shelf space free; plausibility_test.cpp).
  const Scene shelf =
      room({object("bookcase", "bookcase", {1, 2.8, 0}, {0.8, 0.3, 1.8}),
            object("book", "book", {1, 2.8, 0.4}, {0.2, 0.15, 0.25}, 0, "bookcase")});
  EXPECT_EQ(plausibility(geometryOf(shelf)).collision.met, 2);

  // Touching is not interpenetrating.
  EXPECT_FALSE(boxesCollide({{1, 1, 0}, 0, {1, 1, 1}}, {{2, 1, 0}, 0, {1, 1, 1}}));
  EXPECT_TRUE(boxesCollide({{1, 1, 0}, 0, {1, 1, 1}}, {{1.95, 1, 0}, 0, {1, 1, 1}}));
}

TEST(Plausibility, FloatingObjectIsUnsupported) {
  const Plausibility p = plausibility(
      geometryOf(room({kTable, object("cup", "cup", {2, 1.5, 0.9}, {0.1, 0.1, 0.1}, 0, "table")})));
  ASSERT_EQ(p.unsupported.met, 1);
  EXPECT_EQ(p.unsupported_ids[0], "cup");
}

TEST(Plausibility, WallAndCeilingObjectsAreSupportedByThem) {
  SceneObject painting =
      object("painting", "painting", {2, 2.985, 1.2}, {0.8, 0.03, 0.6}, 0, "wall");
  SceneObject light =
      object("light", "ceiling lamp", {2, 1.5, 2.45}, {0.4, 0.4, 0.15}, 0, "ceiling");
  const Plausibility p = plausibility(geometryOf(room({painting, light})));
  EXPECT_EQ(p.unsupported.met, 0);
  EXPECT_EQ(p.overhang.total, 0);  // neither has a horizontal support
}

TEST(Plausibility, BoxPokingThroughAWallIsOutOfRoom) {
  const Plausibility p =
      plausibility(geometryOf(room({object("sofa", "sofa", {3.8, 1.5, 0}, {0.9, 2, 0.8})})));
  EXPECT_EQ(p.out_of_room.met, 1);
  EXPECT_EQ(p.overhang.met, 1);  // more than 10% of it is off the floor
  EXPECT_EQ(plausibility(geometryOf(room({kTable}))).out_of_room.met, 0);
}

TEST(Plausibility, PlateHalfOffTheTableOverhangs) {
  const Plausibility p = plausibility(geometryOf(
      room({kTable, object("plate", "plate", {2.55, 1.5, 0.75}, {0.3, 0.3, 0.02}, 0, "table")})));
  EXPECT_EQ(p.overhang.total, 2);
  EXPECT_EQ(p.overhang.met, 1);
  EXPECT_EQ(p.overhanging_ids[0], "plate");
  EXPECT_DOUBLE_EQ(footprintShareOutside({{2.6, 1.5, 0.75}, 0, {0.3, 0.3, 0.02}},
                                         {{1.4, 1.1}, {2.6, 1.1}, {2.6, 1.9}, {1.4, 1.9}}),
                   0.5);
}

TEST(GoldCase, ParsesCountsAttributesAndRejectsUnknownRelations) {
  kb::Result<GoldCase> c = parseGoldCase(
      R"({"id": "x", "objects": [{"name": "chair", "category": "chair", "count": ">=2", "attributes": {"color": "red"}}, {"name": "table", "category": "table"}],
          "relations": [{"rel": "around", "a": "chair", "b": "table"}], "absent": ["bowl"]})",
      "dev.jsonl:1");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_TRUE(c->objects[0].at_least);
  EXPECT_EQ(c->objects[0].count, 2);
  EXPECT_EQ(c->objects[0].attributes.at("color"), "red");
  EXPECT_EQ(c->absent.size(), 1u);
  kb::Result<GoldCase> bad = parseGoldCase(
      R"({"id": "x", "objects": [{"name": "a", "category": "a"}], "relations": [{"rel": "atop", "a": "a", "b": "a"}]})",
      "dev.jsonl:2");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("dev.jsonl:2"), std::string::npos);
  EXPECT_FALSE(parseGoldCase("{\"id\": \"x\", \"objects\": [", "dev.jsonl:3").ok());
}

TEST(GoldCase, ReadsTheSharedDevCases) {
  const std::string path = std::string(SCENESEER_SHARED_DIR) + "/eval/dev.jsonl";
  if (!std::ifstream(path)) GTEST_SKIP() << "SKIPPED: " << path << " is absent";
  kb::Result<std::vector<GoldCase>> cases = readGoldCases(path);
  ASSERT_TRUE(cases.ok()) << cases.error().message;
  EXPECT_GT(cases->size(), 10u);
}

TEST(GoldCase, ReadsTheProjectsOwnSetOfMoreThan150Cases) {
  size_t total = 0;
  for (const char* name : {"descriptions.jsonl", "edits.jsonl"}) {
    const std::string path = std::string(SCENESEER_TEST_DATA_DIR) + "/eval/" + name;
    kb::Result<std::vector<GoldCase>> cases = readGoldCases(path);
    ASSERT_TRUE(cases.ok()) << cases.error().message;
    total += cases->size();
  }
  EXPECT_GE(total, 150u);
}

Scene goldScene() {
  SceneObject table = object("dining-table-1", "dining table", {2, 1.5, 0}, {1.2, 0.8, 0.75});
  table.model_id = gentest::kTable;
  SceneObject c1 = object("chair-1", "chair", {2, 2.15, 0}, {0.5, 0.5, 0.9});
  c1.model_id = gentest::kChair;
  SceneObject c2 = object("chair-2", "chair", {2, 0.85, 0}, {0.5, 0.5, 0.9}, kb::kPi);
  c2.model_id = gentest::kChair;
  SceneObject lamp =
      object("desk-lamp-1", "desk lamp", {1.7, 1.5, 0.75}, {0.2, 0.2, 0.4}, 0, "dining-table-1");
  lamp.model_id = gentest::kLamp;
  lamp.support_surface = 0;
  SceneObject couch = object("sofa-1", "sofa", {2, 0.5, 0}, {1.6, 0.8, 0.8});
  couch.position_m = {0.42, 1.5, 0};
  couch.yaw_rad = kb::kPi / 2;
  return room({table, c1, c2, lamp, couch});
}

TEST(GoldCase, MatchesDescendantsAndSynonymsAndChecksEverything) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  kb::Result<GoldCase> c = parseGoldCase(
      R"({"id": "g", "objects": [{"name": "table", "category": "table", "count": 1},
          {"name": "chair", "category": "chair", "count": 2, "attributes": {"color": "red", "material": "wooden"}},
          {"name": "lamp", "category": "lamp", "count": 1, "attributes": {"color": "red"}},
          {"name": "couch", "category": "couch", "count": 1}],
          "relations": [{"rel": "on", "a": "lamp", "b": "table"}, {"rel": "around", "a": "chair", "b": "table"},
                        {"rel": "against_wall", "a": "couch"}, {"rel": "under", "a": "lamp", "b": "table"}],
          "absent": ["bowl", "sofa"]})",
      "g");
  ASSERT_TRUE(c.ok()) << c.error().message;
  kb::Result<CaseFigures> f = evaluateCase(*c, goldScene(), *fixture.kb);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_EQ(f->object_recall.met, 4);
  EXPECT_EQ(f->count_accuracy.met, 4);
  EXPECT_EQ(f->attribute_accuracy.met, 3);
  EXPECT_EQ(f->attribute_accuracy.total, 3);
  EXPECT_EQ(f->relation_satisfaction.met, 3);  // the lamp is on the table, not under it
  EXPECT_EQ(f->relation_satisfaction.total, 4);
  EXPECT_EQ(f->absent_accuracy.met, 1);  // no bowl, but the sofa is still there
  EXPECT_EQ(f->absent_accuracy.total, 2);
  ASSERT_EQ(f->failed.size(), 2u);
  EXPECT_NE(f->failed[0].find("under(lamp, table)"), std::string::npos) << f->failed[0];
  EXPECT_NE(f->failed[1].find("sofa-1"), std::string::npos) << f->failed[1];
}

TEST(GoldCase, AnEditCasesPlacedRateIsJudgedOnTheSceneBeforeItsCommands) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  kb::Result<GoldCase> c = parseGoldCase(
      R"({"id": "e", "commands": ["remove the lamp"], "objects": [{"name": "table", "category": "table", "count": 1}],
          "relations": [], "absent": ["lamp"]})",
      "e");
  ASSERT_TRUE(c.ok()) << c.error().message;
  SceneTemplate parsed;
  ObjectSpec table, lamp;
  table.id = "o1", table.category = "table", table.count.n = 1;
  lamp.id = "o2", lamp.category = "lamp", lamp.count.n = 1;
  parsed.objects = {table, lamp};
  const Scene before = room({kTable, object("lamp-1", "lamp", {2, 1.5, 0.75}, {0.3, 0.3, 0.5}, 0, "table")});
  const Scene after = room({kTable});
  CaseInputs inputs;
  inputs.parsed = &parsed;
  kb::Result<CaseFigures> judged_after = evaluateCase(*c, after, *fixture.kb, inputs);
  ASSERT_TRUE(judged_after.ok());
  EXPECT_EQ(judged_after->placed.met, 1);  // without the scene before, the removed lamp counts against it
  inputs.generated = &before;
  kb::Result<CaseFigures> judged = evaluateCase(*c, after, *fixture.kb, inputs);
  ASSERT_TRUE(judged.ok());
  EXPECT_EQ(judged->placed.met, 2);
  EXPECT_EQ(judged->placed.total, 2);
  EXPECT_EQ(judged->absent_accuracy.met, 1);  // the rest is judged on the scene after the commands
}

TEST(GoldCase, CountsAssignMostSpecificCategoryFirst) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  // One dining table and one plain table: "dining table" takes the first, "table" the second.
  Scene s = goldScene();
  s.objects.push_back(object("table-2", "table", {3.5, 2.5, 0}, {0.6, 0.6, 0.7}));
  kb::Result<GoldCase> c = parseGoldCase(
      R"({"id": "g", "objects": [{"name": "table", "category": "table", "count": 1},
          {"name": "dining", "category": "dining table", "count": 1}, {"name": "chair", "category": "chair", "count": 3}]})",
      "g");
  ASSERT_TRUE(c.ok());
  kb::Result<CaseFigures> f = evaluateCase(*c, s, *fixture.kb);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->count_accuracy.met, 2);  // the chairs are two, not three
  ASSERT_EQ(f->failed.size(), 1u);
  EXPECT_NE(f->failed[0].find("chair: 2"), std::string::npos) << f->failed[0];
}

TEST(GoldCase, BigAndSmallUseTheSizePercentiles) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  kb::Result<GoldCase> big = parseGoldCase(
      R"({"id": "g", "objects": [{"name": "chair", "category": "chair", "count": 2, "attributes": {"size": "big"}}]})",
      "g");
  kb::Result<GoldCase> small = parseGoldCase(
      R"({"id": "g", "objects": [{"name": "chair", "category": "chair", "count": 2, "attributes": {"size": "small"}}]})",
      "g");
  ASSERT_TRUE(big.ok() && small.ok());
  Scene s = goldScene();  // chairs 0.9 high: p40 0.85 < 0.9 < p60 0.95, neither big nor small
  EXPECT_EQ(evaluateCase(*big, s, *fixture.kb)->attribute_accuracy.met, 0);
  EXPECT_EQ(evaluateCase(*small, s, *fixture.kb)->attribute_accuracy.met, 0);
  s.objects[1].size_m.z = 1.0;
  EXPECT_EQ(evaluateCase(*big, s, *fixture.kb)->attribute_accuracy.met, 1);
  s.objects[2].size_m.z = 0.8;
  EXPECT_EQ(evaluateCase(*small, s, *fixture.kb)->attribute_accuracy.met, 1);
}

TEST(GoldCase, ATintedInstanceShowsTheColourOfItsTintsRgbNotTheWordItRecords) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  auto lampCase = [](const char* colour) {
    return parseGoldCase(std::string(R"({"id": "g", "objects": [{"name": "lamp", "category": "lamp", "count": 1,
        "attributes": {"color": ")") + colour + R"("}}]})", "g");
  };
  Scene s = goldScene();  // the lamp's model is red
  s.objects[3].tint_colour = "red";  // the word recorded, while the RGB applied is green
  s.objects[3].tint_rgb = {0.16, 0.59, 0.24};
  EXPECT_EQ(evaluateCase(*lampCase("red"), s, *fixture.kb)->attribute_accuracy.met, 0);
  EXPECT_EQ(evaluateCase(*lampCase("green"), s, *fixture.kb)->attribute_accuracy.met, 1);
}

TEST(GoldCase, AMaterialTintShowsItsMaterialExceptGlass) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  auto chairCase = [](const char* material) {
    return parseGoldCase(std::string(R"({"id": "g", "objects": [{"name": "chair", "category": "chair", "count": 2,
        "attributes": {"material": ")") + material + R"("}}]})", "g");
  };
  Scene s = goldScene();
  EXPECT_EQ(evaluateCase(*chairCase("leather"), s, *fixture.kb)->attribute_accuracy.met, 0);
  s.objects[1].tint_material = "leather";
  s.objects[1].tint_rgb = *materialRgb("leather");
  EXPECT_EQ(evaluateCase(*chairCase("leather"), s, *fixture.kb)->attribute_accuracy.met, 1);
  s.objects[1].tint_rgb = {0.16, 0.59, 0.24};  // a colour tint took the RGB: no leather shows
  EXPECT_EQ(evaluateCase(*chairCase("leather"), s, *fixture.kb)->attribute_accuracy.met, 0);
  s.objects[1].tint_material = "glass";
  s.objects[1].tint_rgb = *materialRgb("glass");
  EXPECT_EQ(evaluateCase(*chairCase("glass"), s, *fixture.kb)->attribute_accuracy.met, 0);
}

}  // namespace
}  // namespace generate
