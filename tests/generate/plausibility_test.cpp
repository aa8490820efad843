// The strict evaluator: hand-built scenes with each defect the lenient one missed, on a small
// KB of multi-part meshes (a desk with a top and legs) and known support priors.
#include "generate/plausibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "generate/metrics.h"
#include "generate/model_fixture.h"
#include "generate/model_mesh.h"
#include "kb/sqlite_db.h"

namespace generate {
namespace {

struct Part {
  const char* id;
  const char* category;
  std::vector<gentest::BoxPart> parts;
  kb::Vec3 size;
  double surface_m;  ///< Top support surface height, or 0 for none.
  /// A separate collision mesh (as kbuild writes for heavy models), or none.
  std::vector<gentest::BoxPart> collision_parts = {};
};

/// A desk's top and four legs, 1.2 x 0.6 x 0.75.
std::vector<gentest::BoxPart> deskParts() {
  return {{{0, 0, 0.71}, {1.2, 0.6, 0.04}},
          {{-0.55, -0.25, 0}, {0.05, 0.05, 0.71}},
          {{0.55, -0.25, 0}, {0.05, 0.05, 0.71}},
          {{-0.55, 0.25, 0}, {0.05, 0.05, 0.71}},
          {{0.55, 0.25, 0}, {0.05, 0.05, 0.71}}};
}

const std::vector<Part>& parts() {
  static const std::vector<Part> p = {
      {"t:desk", "desk", deskParts(), {1.2, 0.6, 0.75}, 0.75},
      {"t:bed", "bed", {{{0, 0, 0}, {1.6, 2.0, 0.5}}}, {1.6, 2.0, 0.5}, 0.5},
      {"t:nightstand", "nightstand", {{{0, 0, 0}, {0.45, 0.4, 0.55}}}, {0.45, 0.4, 0.55}, 0.55},
      {"t:bin", "bin", {{{0, 0, 0}, {0.3, 0.3, 0.4}}}, {0.3, 0.3, 0.4}, 0},
      {"t:keyboard", "keyboard", {{{0, 0, 0}, {0.45, 0.15, 0.03}}}, {0.45, 0.15, 0.03}, 0},
      {"t:mouse", "computer mouse", {{{0, 0, 0}, {0.06, 0.1, 0.04}}}, {0.06, 0.1, 0.04}, 0},
      {"t:fireplace", "fireplace", {{{0, 0, 0}, {1.2, 0.4, 1.0}}}, {1.2, 0.4, 1.0}, 0},
      {"t:door", "door", {{{0, 0, 0}, {0.9, 0.05, 2.0}}}, {0.9, 0.05, 2.0}, 0},
      {"t:monitor", "monitor", {{{0, 0, 0}, {0.5, 0.2, 0.4}}}, {0.5, 0.2, 0.4}, 0},
      {"t:chair", "chair", {{{0, 0, 0}, {0.45, 0.45, 0.9}}}, {0.45, 0.45, 0.9}, 0},
      {"t:table", "table", {{{0, 0, 0}, {1.2, 0.8, 0.75}}}, {1.2, 0.8, 0.75}, 0.75},
      // Its full mesh a solid block, its collision mesh the desk's top and legs.
      {"t:heavydesk", "desk", {{{0, 0, 0}, {1.2, 0.6, 0.75}}}, {1.2, 0.6, 0.75}, 0.75, deskParts()},
  };
  return p;
}

/// A KB of the parts above, with support observations: fireplaces and doors on the floor,
/// paintings on walls by their backs, mice and keyboards and monitors on desks.
class StrictKb {
 public:
  StrictKb() { make(); }
  const kb::KnowledgeBase& kb() const { return *kb_; }

 private:
  void make() {
    const std::string dir = dir_.path().string(), path = dir + "/strict.kb";
    std::filesystem::create_directories(dir + "/models");
    std::vector<kbtest::FixtureModel> models;
    for (const Part& p : parts()) models.push_back({p.id, p.id, p.category});
    kbtest::writeFixtureKb(path,
                           {{"object", ""}, {"furniture", "object"}, {"table", "furniture"},
                            {"desk", "table"}, {"nightstand", "table"}, {"bed", "furniture"},
                            {"chair", "furniture"}, {"bin", "object"}, {"computer peripheral", "object"},
                            {"keyboard", "computer peripheral"}, {"computer mouse", "computer peripheral"},
                            {"fireplace", "object"}, {"opening", "object"}, {"door", "opening"},
                            {"monitor", "object"}, {"painting", "object"}},
                           models);
    auto db = kb::Database::open(path, kb::Database::Mode::Create);
    ASSERT_TRUE(db.ok());
    for (const Part& p : parts()) {
      const std::string file = std::string(p.id).substr(2) + ".glb";
      gentest::writePartsGlb(dir + "/models/" + file, p.parts, {0.5, 0.5, 0.5});
      auto st = (*db)->prepare(
          "UPDATE models SET width_m = ?, depth_m = ?, height_m = ?, mesh_path = ?, bbox_min_x = ?, "
          "bbox_min_y = ?, bbox_min_z = 0, bbox_max_x = ?, bbox_max_y = ?, bbox_max_z = ? WHERE id = ?");
      ASSERT_TRUE(st.ok());
      st->bind(1, p.size.x).bind(2, p.size.y).bind(3, p.size.z).bind(4, "models/" + file);
      st->bind(5, -p.size.x / 2).bind(6, -p.size.y / 2).bind(7, p.size.x / 2).bind(8, p.size.y / 2);
      st->bind(9, p.size.z).bind(10, std::string(p.id));
      ASSERT_TRUE(st->run().ok());
      if (!p.collision_parts.empty()) {
        const std::string collision = std::string(p.id).substr(2) + ".collision.glb";
        gentest::writePartsGlb(dir + "/models/" + collision, p.collision_parts, {0.5, 0.5, 0.5});
        auto c = (*db)->prepare(
            "UPDATE models SET collision_mesh_path = ?, collision_triangle_count = ? WHERE id = ?");
        ASSERT_TRUE(c.ok());
        c->bind(1, "models/" + collision).bind(2, static_cast<int>(12 * p.collision_parts.size()));
        c->bind(3, std::string(p.id));
        ASSERT_TRUE(c->run().ok());
      }
      if (p.surface_m > 0) {
        const double x = p.size.x / 2, y = p.size.y / 2;
        char sql[512];
        std::snprintf(sql, sizeof sql,
                      "INSERT INTO model_surfaces VALUES ('%s', 0, %g, %g, NULL, 0, "
                      "'[[%g,%g],[%g,%g],[%g,%g],[%g,%g]]');",
                      p.id, p.surface_m, p.size.x * p.size.y, -x, -y, x, -y, x, y, -x, y);
        ASSERT_TRUE((*db)->exec(sql).ok());
      }
    }
    ASSERT_TRUE((*db)
                    ->exec("INSERT INTO support_observations VALUES "
                           "('fireplace', 'floor', 'up-exterior', 'bottom', 'living room', 20),"
                           "('door', 'floor', 'up-exterior', 'bottom', 'living room', 20),"
                           "('painting', 'wall', 'vertical', 'back', 'living room', 20),"
                           "('computer mouse', 'desk', 'up-exterior', 'bottom', 'office', 20),"
                           "('keyboard', 'desk', 'up-exterior', 'bottom', 'office', 20),"
                           "('monitor', 'desk', 'up-exterior', 'bottom', 'office', 20);"
                           "INSERT INTO scene_types VALUES ('office', 10), ('living room', 10);")
                    .ok());
    db->reset();
    auto opened = kb::KnowledgeBase::open(path);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    kb_ = std::move(*opened);
  }

  kbtest::TempDir dir_;
  std::unique_ptr<kb::KnowledgeBase> kb_;
};

const StrictKb& strictKb() {
  static StrictKb k;
  return k;
}

SceneObject placed(const std::string& id, const char* model, kb::Vec3 at, double yaw = 0,
                   const std::string& parent = "floor") {
  SceneObject o;
  o.id = id;
  o.model_id = model;
  for (const Part& p : parts()) {
    if (p.id == std::string(model)) o.size_m = p.size, o.category = p.category;
  }
  o.position_m = at;
  o.yaw_rad = yaw;
  o.support_parent = parent;
  if (parent != "floor" && parent != "wall") o.support_surface = 0;
  return o;
}

Scene room(std::vector<SceneObject> objects) {
  Scene s;
  s.id = "strict";
  s.room.polygon = {{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  s.objects = std::move(objects);
  s.camera = Camera{{2.5, -2, 1.6}, {2.5, 2, 0.8}, {0, 0, 1}, 60};
  return s;
}

Plausibility judge(const Scene& s) {
  auto g = sceneGeometry(s, &strictKb().kb());
  EXPECT_TRUE(g.ok());
  PlausibilityContext ctx;
  ctx.scene = &s;
  ctx.kb = &strictKb().kb();
  return plausibility(*g, ctx);
}

bool saysSomething(const Plausibility& p, const std::string& words) {
  for (const std::string& f : p.findings)
    if (f.find(words) != std::string::npos) return true;
  return false;
}

TEST(MeshCollision, NightstandInsideABedCollidesAndNamesTheDepth) {
  // Bed spans x 1.2..2.8; the nightstand's right side reaches 0.25 m into it.
  const Plausibility p = judge(room({placed("bed-1", "t:bed", {2, 2, 0}),
                                     placed("nightstand-1", "t:nightstand", {1.225, 2, 0})}));
  EXPECT_EQ(p.collision.met, 2);
  ASSERT_EQ(p.penetrations.size(), 1u);
  EXPECT_NEAR(p.penetrations[0].depth_m, 0.225, 0.03);
  EXPECT_TRUE(saysSomething(p, "penetrates")) << (p.findings.empty() ? "" : p.findings[0]);
}

TEST(MeshCollision, BinUnderADeskIsFreeUnlessItTouchesTheTop) {
  // The desk's top is at 0.71..0.75 m; legs at the corners. A 0.4 m bin under it is free.
  const Plausibility free = judge(room({placed("desk-1", "t:desk", {2, 2, 0}), placed("bin-1", "t:bin", {2, 2, 0})}));
  EXPECT_EQ(free.collision.met, 0);
  EXPECT_EQ(free.box_overlap.met, 2);  // the boxes overlap: informative only
  // Stretched to 0.8 m, it goes through the desk's top.
  Scene s = room({placed("desk-1", "t:desk", {2, 2, 0}), placed("bin-1", "t:bin", {2, 2, 0})});
  s.objects[1].size_m.z = 0.8;
  const Plausibility through = judge(s);
  EXPECT_EQ(through.collision.met, 2);
}

TEST(MeshCollision, TheCollisionLoadPrefersTheCollisionMeshAndFallsBackToTheFullOne) {
  ModelMeshCache cache;
  auto heavy = cache.collisionMesh(strictKb().kb(), "t:heavydesk");
  ASSERT_TRUE(heavy.ok()) << heavy.error().message;
  EXPECT_EQ((*heavy)->triangleCount(), 60u) << "the five boxes of the collision mesh";
  auto full = cache.get(strictKb().kb(), "t:heavydesk");
  ASSERT_TRUE(full.ok());
  EXPECT_EQ((*full)->triangleCount(), 12u) << "the picture still shows the full mesh";
  auto light = cache.collisionMesh(strictKb().kb(), "t:bin");
  ASSERT_TRUE(light.ok());
  EXPECT_EQ(light->get(), cache.get(strictKb().kb(), "t:bin")->get())
      << "no collision mesh: the full one";
}

TEST(MeshCollision, TheEvaluatorJudgesAHeavyModelByItsCollisionMesh) {
  // The full mesh is a solid block; the collision mesh leaves room under the top for a bin.
  const Plausibility p = judge(
      room({placed("desk-1", "t:heavydesk", {2, 2, 0}), placed("bin-1", "t:bin", {2, 2, 0})}));
  EXPECT_EQ(p.collision.met, 0) << (p.findings.empty() ? "" : p.findings[0]);
}

TEST(MeshCollision, ChildOnItsDirectParentIsExemptOnlyAtTheContact) {
  Scene s = room({placed("desk-1", "t:desk", {2, 2, 0}), placed("monitor-1", "t:monitor", {2, 2, 0.75}, 0, "desk-1")});
  EXPECT_EQ(judge(s).collision.met, 0);
  s.objects[1].position_m.z = 0.60;  // sunk 0.15 m through the top
  EXPECT_EQ(judge(s).collision.met, 2);
}

TEST(Plausibility, FireplaceOnAWallIsWallMisuse) {
  Scene s = room({placed("fireplace-1", "t:fireplace", {2.5, 3.8, 1.0}, 0, "wall")});
  const Plausibility p = judge(s);
  EXPECT_EQ(p.wall_misuse.met, 1);
  EXPECT_TRUE(saysSomething(p, "hangs on a wall"));
  s.objects[0].position_m.z = 0;
  s.objects[0].support_parent = "floor";
  EXPECT_EQ(judge(s).wall_misuse.met, 0);
}

TEST(Plausibility, DoorFloatingAboveTheFloorIsWallMisuse) {
  Scene s = room({placed("door-1", "t:door", {2.5, 3.975, 0.45})});
  const Plausibility p = judge(s);
  EXPECT_EQ(p.wall_misuse.met, 1);
  EXPECT_TRUE(saysSomething(p, "above the floor"));
  s.objects[0].position_m.z = 0;
  EXPECT_EQ(judge(s).wall_misuse.met, 0);
}

TEST(Plausibility, MouseOnAKeyboardIsAnOddSupportUnlessAsked) {
  Scene s = room({placed("desk-1", "t:desk", {2, 2, 0}),
                  placed("keyboard-1", "t:keyboard", {2, 2, 0.75}, 0, "desk-1"),
                  placed("mouse-1", "t:mouse", {2, 2, 0.78}, 0, "keyboard-1")});
  s.objects[2].support_surface = -1;
  auto g = sceneGeometry(s, &strictKb().kb());
  ASSERT_TRUE(g.ok());
  PlausibilityContext ctx;
  ctx.scene = &s;
  ctx.kb = &strictKb().kb();
  Plausibility p = plausibility(*g, ctx);
  EXPECT_EQ(p.odd_support.met, 1);
  EXPECT_EQ(p.odd_support.total, 2);
  ctx.asked_supports = {{"computer mouse", "keyboard"}};
  EXPECT_EQ(plausibility(*g, ctx).odd_support.met, 0);
}

TEST(Plausibility, AMouseTheTextOrACommandPutsOnTheKeyboardIsNoOddSupport) {
  Scene s = room({placed("desk-1", "t:desk", {2, 2, 0}),
                  placed("keyboard-1", "t:keyboard", {2, 2, 0.75}, 0, "desk-1"),
                  placed("mouse-1", "t:mouse", {2, 2, 0.78}, 0, "keyboard-1")});
  s.objects[2].support_surface = -1;
  kb::Result<GoldCase> gold = parseGoldCase(R"({"id": "g", "objects": [{"name": "desk", "category": "desk"}]})", "g");
  ASSERT_TRUE(gold.ok());
  SceneTemplate parsed;
  for (const char* c : {"keyboard", "computer mouse"}) {
    ObjectSpec o;
    o.id = c;
    o.category = c;
    parsed.objects.push_back(o);
  }
  CaseInputs inputs;
  inputs.parsed = &parsed;
  inputs.walkable = false;
  EXPECT_EQ(evaluateCase(*gold, s, strictKb().kb(), inputs)->plausibility.odd_support.met, 1);
  inputs.commanded_supports = {{"computer mouse", "keyboard"}};  // "put the mouse on the keyboard"
  EXPECT_EQ(evaluateCase(*gold, s, strictKb().kb(), inputs)->plausibility.odd_support.met, 0);
  inputs.commanded_supports.clear();
  parsed.constraints.push_back({Relation::Inside, "computer mouse", "keyboard", ""});
  EXPECT_EQ(evaluateCase(*gold, s, strictKb().kb(), inputs)->plausibility.odd_support.met, 0);
}

TEST(Plausibility, StandInsAreCounted) {
  Scene s = room({placed("desk-1", "t:desk", {2, 2, 0})});
  SceneObject box;
  box.id = "lamp-1";
  box.category = "lamp";
  box.size_m = {0.3, 0.3, 0.5};
  box.position_m = {4, 3, 0};
  s.objects.push_back(box);
  const Plausibility p = judge(s);
  EXPECT_EQ(p.stand_in.met, 1);
  EXPECT_EQ(p.stand_in.total, 2);
}

TEST(Navigability, AWallOfFurnitureSplitsTheRoom) {
  // Four beds side by side across the 5 m room leave two separate floors.
  std::vector<SceneObject> beds;
  for (int i = 0; i < 4; ++i) beds.push_back(placed("bed-" + std::to_string(i + 1), "t:bed", {0.6 + 1.3 * i, 2, 0}, kb::kPi / 2));
  const Plausibility split = judge(room(beds));
  EXPECT_LT(split.navigability, 0.7);
  const Plausibility open = judge(room({placed("bed-1", "t:bed", {1.0, 2, 0})}));
  EXPECT_GT(open.navigability, 0.99);
}

TEST(Accessibility, ABedWithBothLongSidesBlockedIsUnreachable) {
  // Bed against the west wall, a row of tables along its free side.
  Scene s = room({placed("bed-1", "t:bed", {0.8, 2, 0}), placed("table-1", "t:table", {2.0, 1.5, 0}, kb::kPi / 2),
                  placed("table-2", "t:table", {2.0, 2.7, 0}, kb::kPi / 2)});
  const Plausibility blocked = judge(s);
  EXPECT_EQ(blocked.accessibility.met, 0);
  EXPECT_TRUE(saysSomething(blocked, "cannot be reached"));
  s.objects.resize(1);
  EXPECT_EQ(judge(s).accessibility.met, 1);
}

TEST(Accessibility, ANightstandBesideTheBedDoesNotBlockIt) {
  const Plausibility p = judge(room({placed("bed-1", "t:bed", {2.5, 2.9, 0}),
                                     placed("nightstand-1", "t:nightstand", {1.45, 3.7, 0})}));
  EXPECT_EQ(p.collision.met, 0);
  EXPECT_EQ(p.accessibility.met, p.accessibility.total);
}

// metrics.md: a seat and the table, desk or counter it serves do not block each other. A solid
// desk against the north wall with its chair pulled up to it: the chair's strip lies under the
// desk and the desk's strip under the chair, and both are reachable.
TEST(Accessibility, AChairAtItsDeskAndTheDeskDoNotBlockEachOther) {
  const Plausibility p = judge(room({placed("desk-1", "t:heavydesk", {2.5, 3.7, 0}),
                                     placed("chair-1", "t:chair", {2.5, 3.15, 0}, kb::kPi)}));
  EXPECT_EQ(p.collision.met, 0);
  EXPECT_EQ(p.accessibility.total, 2);
  EXPECT_EQ(p.accessibility.met, 2) << ::testing::PrintToString(p.findings);
}

// --- Gold-case figures against the same KB -------------------------------------------------

kb::Result<CaseFigures> figures(const std::string& gold, const Scene& s, const CaseInputs& inputs = {}) {
  kb::Result<GoldCase> c = parseGoldCase(gold, "strict");
  if (!c) return c.error();
  return evaluateCase(*c, s, strictKb().kb(), inputs);
}

TEST(GoldMatching, AKeyboardModelLabelledAsAMouseIsNoMouse) {
  Scene s = room({placed("desk-1", "t:desk", {2, 2, 0}),
                  placed("computer-mouse-1", "t:keyboard", {2, 2, 0.75}, 0, "desk-1")});
  s.objects[1].category = "computer mouse";  // the label says mouse; the model is a keyboard
  auto f = figures(R"({"id": "m", "objects": [{"name": "mouse", "category": "computer mouse", "count": 1}]})", s);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_EQ(f->object_recall.met, 0);
  EXPECT_NE(f->failed[0].find("keyboard model"), std::string::npos) << f->failed[0];
}

TEST(GoldRelations, SixChairsBunchedOnTwoSidesAreNotAroundTheTable) {
  // Table at (2.5, 2); three chairs south and three east: within a 180 degree arc.
  std::vector<SceneObject> objs = {placed("table-1", "t:table", {2.5, 2, 0})};
  const kb::Vec3 spots[] = {{2.1, 1.35, 0}, {2.5, 1.35, 0}, {2.9, 1.35, 0}, {3.35, 1.7, 0}, {3.35, 2.0, 0}, {3.35, 2.3, 0}};
  int n = 0;
  for (const kb::Vec3& at : spots) objs.push_back(placed("chair-" + std::to_string(++n), "t:chair", at));
  const std::string gold = R"({"id": "a", "objects": [{"name": "chair", "category": "chair", "count": 6},
      {"name": "table", "category": "table", "count": 1}], "relations": [{"rel": "around", "a": "chair", "b": "table"}]})";
  auto bunched = figures(gold, room(objs));
  ASSERT_TRUE(bunched.ok());
  EXPECT_EQ(bunched->relation_satisfaction.met, 0);
  // Move three of them to the north and west: now they surround it.
  objs[4].position_m = {2.5, 2.65, 0};
  objs[5].position_m = {1.65, 2.0, 0};
  auto around = figures(gold, room(objs));
  ASSERT_TRUE(around.ok());
  EXPECT_EQ(around->relation_satisfaction.met, 1);
}

TEST(GoldRelations, EachDeskNeedsItsOwnMonitor) {
  const std::string gold = R"({"id": "e", "objects": [{"name": "desk", "category": "desk", "count": 2},
      {"name": "mon", "category": "monitor", "count": ">=1"}],
      "relations": [{"rel": "on", "a": "mon", "b": "desk", "quantifier": "each", "each_of": "b"}]})";
  Scene one = room({placed("desk-1", "t:desk", {1.2, 2, 0}), placed("desk-2", "t:desk", {3.5, 2, 0}),
                    placed("monitor-1", "t:monitor", {1.2, 2, 0.75}, 0, "desk-1")});
  auto f = figures(gold, one);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_EQ(f->relation_satisfaction.met, 0);
  one.objects.push_back(placed("monitor-2", "t:monitor", {3.5, 2, 0.75}, 0, "desk-2"));
  EXPECT_EQ(figures(gold, one)->relation_satisfaction.met, 1);
}

TEST(GoldFigures, ARefusedCommandCostsTheCommandRate) {
  const std::string gold = R"({"id": "c", "text": "a desk", "commands": ["remove the piano"],
      "objects": [{"name": "desk", "category": "desk", "count": 1}]})";
  CaseInputs inputs;
  inputs.commands_applied = 0;
  inputs.command_failures = {"command \"remove the piano\" not applied: there is no piano"};
  auto f = figures(gold, room({placed("desk-1", "t:desk", {2, 2, 0})}), inputs);
  ASSERT_TRUE(f.ok());
  EXPECT_EQ(f->command_rate.total, 1);
  EXPECT_EQ(f->command_rate.met, 0);
  EXPECT_EQ(f->object_recall.met, 1);  // the gold figures still hold, the command rate does not
}

TEST(GoldFigures, NoSceneScoresZeroOnAttributesAndAbsentToo) {
  auto c = parseGoldCase(R"({"id": "n", "objects": [{"name": "s", "category": "sofa", "attributes": {"color": "red"}}],
      "absent": ["lamp"], "commands": ["remove the lamp"]})", "n");
  ASSERT_TRUE(c.ok());
  const CaseFigures f = noSceneFigures(*c, nullptr, "no object named");
  EXPECT_TRUE(f.no_scene);
  EXPECT_EQ(f.attribute_accuracy.total, 1);
  EXPECT_EQ(f.absent_accuracy.total, 1);
  EXPECT_EQ(f.command_rate.total, 1);
  EXPECT_EQ(f.placed.met, 0);
}

TEST(GoldCase, RejectsAnUnknownQuantifier) {
  auto bad = parseGoldCase(R"({"id": "q", "objects": [{"name": "a", "category": "desk"}, {"name": "b", "category": "monitor"}],
      "relations": [{"rel": "on", "a": "b", "b": "a", "quantifier": "most"}]})", "f.jsonl:4");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("f.jsonl:4"), std::string::npos);
}

}  // namespace
}  // namespace generate
