// The generation stages one at a time (issue 11, part 4): inferPlan, selectModels and
// layoutScene are called directly, each on the output of the stage before it, over a small KB
// the test writes with known priors: ten dining rooms in which cakes stand on plates, plates on
// dining tables and tables and chairs on the floor (support_observations, occurrence,
// object_counts and sizes written through SQL, docs/kb_schema.md), and box models of two
// tables (1.2 m and 2.4 m), a red and a blue chair, a plate and a cup; cakes have no model.
// Inference tests change one prior and see the plan follow it; selection tests check that a
// colour or size word picks its model and that a category without models gets a stand-in;
// layout tests check what rests on what, that nothing collides and that next_to holds.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "generate/inference.h"
#include "generate/layout.h"
#include "generate/model_fixture.h"
#include "generate/model_selection.h"
#include "generate/plausibility.h"
#include "generate/relations.h"
#include "generate/scene_geometry.h"
#include "kb/sqlite_db.h"

namespace generate {
namespace {

/// One support prior row: `count` observations of `child` on `parent` in dining rooms.
struct SupportRow {
  std::string child, parent;
  int count;
};

/// The priors a stage KB is written with.
struct StagePriors {
  std::vector<SupportRow> supports = {{"cake", "plate", 10},         {"plate", "dining table", 20},
                                      {"cup", "dining table", 10},   {"dining table", "floor", 10},
                                      {"chair", "floor", 40}};
  int four_chair_rooms = 7;  ///< Of the ten dining rooms; the other three have two chairs.
};

struct BoxModel {
  const char* id;
  const char* category;
  const char* colour;
  kb::Vec3 size;
  double surface_m;  ///< Height of the top support surface, 0 for none.
};

const BoxModel kModels[] = {
    {"s:table", "dining table", "brown", {1.2, 0.8, 0.75}, 0.75},
    {"s:longtable", "dining table", "brown", {2.4, 1.0, 0.75}, 0.75},
    {"s:redchair", "chair", "red", {0.5, 0.5, 0.9}, 0},
    {"s:bluechair", "chair", "blue", {0.5, 0.5, 0.9}, 0},
    {"s:plate", "plate", "white", {0.25, 0.25, 0.02}, 0.02},
    {"s:cup", "cup", "white", {0.1, 0.1, 0.1}, 0},
};

// The prior tables other than support: ten dining rooms, their objects and sizes.
std::string fixedPriorSql(const StagePriors& p) {
  return "INSERT INTO scene_types VALUES ('dining room', 10);"
         "INSERT INTO occurrence VALUES ('dining room', 'dining table', 10, 10),"
         " ('dining room', 'chair', 10, " + std::to_string(2 * 10 + 2 * p.four_chair_rooms) + "),"
         " ('dining room', 'plate', 8, 16), ('dining room', 'cup', 6, 6), ('dining room', 'cake', 5, 5);"
         "INSERT INTO object_counts VALUES ('dining room', 'dining table', 1, 10),"
         " ('dining room', 'chair', 4, " + std::to_string(p.four_chair_rooms) + "),"
         " ('dining room', 'chair', 2, " + std::to_string(10 - p.four_chair_rooms) + "),"
         " ('dining room', 'plate', 2, 8), ('dining room', 'cup', 1, 6), ('dining room', 'cake', 1, 5);"
         "INSERT INTO sizes VALUES ('dining table', 'corpus', 10, 1.6, 0.9, 0.75, 1.0, 1.4, 1.6, 1.8, 2.4),"
         " ('chair', 'corpus', 40, 0.5, 0.5, 0.9, 0.8, 0.85, 0.9, 0.95, 1.0),"
         " ('plate', 'corpus', 16, 0.25, 0.25, 0.02, 0.2, 0.24, 0.25, 0.26, 0.3),"
         " ('cup', 'corpus', 6, 0.1, 0.1, 0.1, 0.08, 0.09, 0.1, 0.11, 0.12),"
         " ('cake', 'corpus', 5, 0.2, 0.2, 0.1, 0.15, 0.19, 0.2, 0.21, 0.25);";
}

// Box meshes and their sizes and surfaces (ASSERTs need a void function).
void writeModels(const std::string& dir, kb::Database& db) {
  std::filesystem::create_directories(dir + "/models");
  for (const BoxModel& m : kModels) {
    const std::string file = std::string(m.id).substr(2) + ".glb";
    gentest::writeBoxGlb(dir + "/models/" + file, m.size, {0.5, 0.5, 0.5});
    auto st = db.prepare(
        "UPDATE models SET width_m = ?, depth_m = ?, height_m = ?, mesh_path = ?, bbox_min_x = ?, "
        "bbox_min_y = ?, bbox_min_z = 0, bbox_max_x = ?, bbox_max_y = ?, bbox_max_z = ? WHERE id = ?");
    ASSERT_TRUE(st.ok());
    st->bind(1, m.size.x).bind(2, m.size.y).bind(3, m.size.z).bind(4, "models/" + file);
    st->bind(5, -m.size.x / 2).bind(6, -m.size.y / 2).bind(7, m.size.x / 2).bind(8, m.size.y / 2);
    st->bind(9, m.size.z).bind(10, std::string(m.id));
    ASSERT_TRUE(st->run().ok());
    if (m.surface_m <= 0) continue;
    auto surface = db.prepare("INSERT INTO model_surfaces VALUES (?, 0, ?, ?, NULL, 0, ?)");
    ASSERT_TRUE(surface.ok());
    const double x = m.size.x / 2, y = m.size.y / 2;
    char polygon[256];
    std::snprintf(polygon, sizeof polygon, "[[%g,%g],[%g,%g],[%g,%g],[%g,%g]]", -x, -y, x, -y, x, y, -x, y);
    surface->bind(1, std::string(m.id)).bind(2, m.surface_m).bind(3, m.size.x * m.size.y).bind(4, polygon);
    ASSERT_TRUE(surface->run().ok());
  }
}

void writeStageKb(const std::string& dir, const StagePriors& priors) {
  const std::string path = dir + "/stages.kb";
  std::vector<kbtest::FixtureModel> models;
  for (const BoxModel& m : kModels)
    models.push_back({m.id, m.id, m.category, "[]", std::string("[\"") + m.colour + "\"]", "[]"});
  kbtest::writeFixtureKb(path,
                         {{"object", ""}, {"furniture", "object"}, {"table", "furniture"},
                          {"dining table", "table"}, {"seating", "furniture"}, {"chair", "seating"},
                          {"tableware", "object"}, {"plate", "tableware"}, {"cup", "tableware"},
                          {"food", "object"}, {"cake", "food"}},
                         models);
  auto db = kb::Database::open(path, kb::Database::Mode::Create);
  ASSERT_TRUE(db.ok());
  writeModels(dir, **db);
  ASSERT_TRUE((*db)->exec(fixedPriorSql(priors)).ok());
  for (const SupportRow& s : priors.supports) {
    auto st = (*db)->prepare("INSERT INTO support_observations VALUES (?, ?, ?, 'bottom', 'dining room', ?)");
    ASSERT_TRUE(st.ok());
    st->bind(1, s.child).bind(2, s.parent).bind(3, "up-exterior").bind(4, s.count);
    ASSERT_TRUE(st->run().ok());
  }
}

/// A stage KB in its own folder, removed with it.
struct StageKb {
  kbtest::TempDir dir;
  std::unique_ptr<kb::KnowledgeBase> kb;
  explicit StageKb(const StagePriors& priors = {}) {
    writeStageKb(dir.path().string(), priors);
    auto opened = kb::KnowledgeBase::open((dir.path() / "stages.kb").string());
    EXPECT_TRUE(opened.ok()) << (opened.ok() ? "" : opened.error().message);
    if (opened.ok()) kb = std::move(*opened);
  }
};

/// The KB with the default priors, written once for the test binary.
const kb::KnowledgeBase& diningKb() {
  static StageKb k;
  return *k.kb;
}

SceneTemplate diningRoomWith(std::vector<ObjectSpec> objects, std::vector<Constraint> constraints = {}) {
  SceneTemplate t;
  t.scene_type = "dining room";
  t.objects = std::move(objects);
  t.constraints = std::move(constraints);
  return t;
}

ObjectSpec object(const std::string& id, const std::string& category, Attributes attributes = {}) {
  ObjectSpec o{id, category, category};
  o.attributes = std::move(attributes);
  return o;
}

ScenePlan inferred(const SceneTemplate& t, const kb::KnowledgeBase& kb, Condition condition = Condition::Full,
                   uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  auto plan = inferPlan(t, kb, InferenceOptions{condition}, rng);
  EXPECT_TRUE(plan.ok()) << plan.error().message;
  return plan.ok() ? std::move(plan).value() : ScenePlan{};
}

ScenePlan selected(ScenePlan plan, const kb::KnowledgeBase& kb, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  const kb::Status status = selectModels(plan, kb, ModelSelectionOptions{}, rng);
  EXPECT_TRUE(status.ok()) << status.error().message;
  return plan;
}

Scene laidOut(const ScenePlan& plan, const kb::KnowledgeBase& kb, uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  auto scene = layoutScene(plan, kb, LayoutOptions{}, rng);
  EXPECT_TRUE(scene.ok()) << scene.error().message;
  return scene.ok() ? std::move(scene).value() : Scene{};
}

int indexOf(const ScenePlan& plan, const std::string& category) {
  for (size_t i = 0; i < plan.objects.size(); ++i)
    if (plan.objects[i].category == category) return static_cast<int>(i);
  return -1;
}

int countOf(const ScenePlan& plan, const std::string& category) {
  int n = 0;
  for (const PlannedObject& o : plan.objects) n += o.category == category;
  return n;
}

/// What the planned object rests on: a category, or "floor", "wall", "ceiling".
std::string supportOf(const ScenePlan& plan, int i) {
  const PlannedObject& o = plan.objects[i];
  switch (o.support) {
    case PlannedSupport::Floor: return "floor";
    case PlannedSupport::Wall: return "wall";
    case PlannedSupport::Ceiling: return "ceiling";
    case PlannedSupport::Object: return o.parent >= 0 ? plan.objects[o.parent].category : "?";
  }
  return "?";
}

const SceneObject* sceneObject(const Scene& s, const std::string& category) {
  for (const SceneObject& o : s.objects)
    if (o.category == category) return &o;
  return nullptr;
}

// --- Inference -------------------------------------------------------------------------------

TEST(StageInference, ACakeAloneGetsAnInferredPlateOnAnInferredTableOnTheFloor) {
  for (uint64_t seed : {1, 2, 3}) {
    const ScenePlan plan = inferred(diningRoomWith({object("o1", "cake")}), diningKb(), Condition::Full, seed);
    ASSERT_EQ(plan.objects.size(), 3u) << "seed " << seed;
    const int cake = indexOf(plan, "cake"), plate = indexOf(plan, "plate"), table = indexOf(plan, "dining table");
    ASSERT_GE(cake, 0);
    ASSERT_GE(plate, 0);
    ASSERT_GE(table, 0);
    EXPECT_EQ(supportOf(plan, cake), "plate");
    EXPECT_EQ(supportOf(plan, plate), "dining table");
    EXPECT_EQ(supportOf(plan, table), "floor");
    EXPECT_FALSE(plan.objects[cake].inferred);
    EXPECT_TRUE(plan.objects[plate].inferred);
    EXPECT_TRUE(plan.objects[table].inferred);
    EXPECT_EQ(plan.objects[plate].spec_id, "");
  }
}

TEST(StageInference, CakesOnTablesInThePriorsPutTheCakeStraightOnATable) {
  StagePriors priors;
  priors.supports[0] = {"cake", "dining table", 10};
  StageKb kb(priors);
  ASSERT_TRUE(kb.kb);
  const ScenePlan plan = inferred(diningRoomWith({object("o1", "cake")}), *kb.kb);
  EXPECT_EQ(countOf(plan, "plate"), 0);
  ASSERT_EQ(countOf(plan, "dining table"), 1);
  EXPECT_EQ(supportOf(plan, indexOf(plan, "cake")), "dining table");
}

TEST(StageInference, PlatesOnTheFloorInThePriorsLeaveTheTableOut) {
  StagePriors priors;
  priors.supports[1] = {"plate", "floor", 20};
  StageKb kb(priors);
  ASSERT_TRUE(kb.kb);
  const ScenePlan plan = inferred(diningRoomWith({object("o1", "cake")}), *kb.kb);
  EXPECT_EQ(countOf(plan, "dining table"), 0);
  ASSERT_EQ(countOf(plan, "plate"), 1);
  EXPECT_EQ(supportOf(plan, indexOf(plan, "cake")), "plate");
  EXPECT_EQ(supportOf(plan, indexOf(plan, "plate")), "floor");
}

TEST(StageInference, ACakeStatedOnTheTableGetsAPlateBetweenThem) {
  const ScenePlan plan = inferred(diningRoomWith({object("o1", "cake"), object("o2", "dining table")},
                                                 {{Relation::On, "o1", "o2", ""}}),
                                  diningKb());
  ASSERT_EQ(countOf(plan, "plate"), 1);
  EXPECT_EQ(countOf(plan, "dining table"), 1);
  EXPECT_EQ(supportOf(plan, indexOf(plan, "cake")), "plate");
  EXPECT_EQ(supportOf(plan, indexOf(plan, "plate")), "dining table");
  EXPECT_TRUE(plan.objects[indexOf(plan, "plate")].inferred);
  bool said = false;
  for (const std::string& w : plan.warnings) said = said || w.find("a plate under the cake (100%") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(StageInference, ADiningRoomAloneGetsTheChairCountItsPriorsMakeMostCommon) {
  const ScenePlan usual = inferred(diningRoomWith({}), diningKb());
  EXPECT_EQ(countOf(usual, "dining table"), 1);
  EXPECT_EQ(countOf(usual, "chair"), 4);  // seven rooms of ten have four
  EXPECT_EQ(countOf(usual, "plate"), 2);
  StagePriors pairs;
  pairs.four_chair_rooms = 3;  // now seven rooms of ten have two
  StageKb kb(pairs);
  ASSERT_TRUE(kb.kb);
  EXPECT_EQ(countOf(inferred(diningRoomWith({}), *kb.kb), "chair"), 2);
}

// --- Model selection -------------------------------------------------------------------------

TEST(StageSelection, AColourWordPicksTheModelOfThatColour) {
  for (const char* colour : {"red", "blue"}) {
    for (uint64_t seed : {1, 2, 3}) {
      Attributes a;
      a.colour = colour;
      const ScenePlan plan = selected(inferred(diningRoomWith({object("o1", "chair", a)}), diningKb()), diningKb(), seed);
      const int chair = indexOf(plan, "chair");
      ASSERT_GE(chair, 0);
      EXPECT_EQ(plan.objects[chair].model_id, std::string("s:") + colour + "chair") << "seed " << seed;
      EXPECT_EQ(plan.objects[chair].tint_colour, "");
    }
  }
}

TEST(StageSelection, ASizeWordPicksTheBiggerOrSmallerModel) {
  for (uint64_t seed : {1, 2, 3}) {
    Attributes big, small;
    big.size = big.size_word = "big";
    small.size = small.size_word = "small";
    const ScenePlan b = selected(inferred(diningRoomWith({object("o1", "dining table", big)}), diningKb()), diningKb(), seed);
    const ScenePlan s = selected(inferred(diningRoomWith({object("o1", "dining table", small)}), diningKb()), diningKb(), seed);
    const PlannedObject& bt = b.objects[indexOf(b, "dining table")];
    const PlannedObject& st = s.objects[indexOf(s, "dining table")];
    EXPECT_EQ(bt.model_id, "s:longtable") << "seed " << seed;
    EXPECT_EQ(st.model_id, "s:table") << "seed " << seed;
    EXPECT_DOUBLE_EQ(bt.scale, 1);  // the model meets the word: no scaling
    EXPECT_DOUBLE_EQ(st.scale, 1);
  }
}

TEST(StageSelection, ACategoryWithoutModelsGetsAStandInOfItsPriorSizeAndAWarning) {
  const ScenePlan plan = selected(inferred(diningRoomWith({object("o1", "cake")}), diningKb()), diningKb());
  const PlannedObject& cake = plan.objects[indexOf(plan, "cake")];
  EXPECT_EQ(cake.model_id, "");
  EXPECT_NEAR(cake.size_m.x, 0.2, 1e-9);  // the cake size prior's mean extents
  EXPECT_NEAR(cake.size_m.y, 0.2, 1e-9);
  EXPECT_NEAR(cake.size_m.z, 0.1, 1e-9);
  EXPECT_EQ(plan.objects[indexOf(plan, "plate")].model_id, "s:plate");
  bool warned = false;
  for (const std::string& w : plan.warnings) warned = warned || w.find("no model of 'cake'") != std::string::npos;
  EXPECT_TRUE(warned);
}

// --- Layout ----------------------------------------------------------------------------------

TEST(StageLayout, TheCakeRestsOnThePlatesTopAndThePlateOnTheTables) {
  const ScenePlan plan = selected(inferred(diningRoomWith({object("o1", "cake")}), diningKb()), diningKb());
  for (uint64_t seed : {1, 2}) {
    const Scene s = laidOut(plan, diningKb(), seed);
    const SceneObject *cake = sceneObject(s, "cake"), *plate = sceneObject(s, "plate"),
                      *table = sceneObject(s, "dining table");
    ASSERT_TRUE(cake && plate && table) << "seed " << seed;
    EXPECT_EQ(cake->support_parent, plate->id);
    EXPECT_EQ(plate->support_parent, table->id);
    EXPECT_EQ(table->support_parent, "floor");
    EXPECT_NEAR(table->position_m.z, 0, 1e-6);
    EXPECT_NEAR(plate->position_m.z, table->position_m.z + 0.75, 1e-6);
    EXPECT_NEAR(cake->position_m.z, plate->position_m.z + 0.02, 1e-6);
    auto g = sceneGeometry(s, &diningKb());
    ASSERT_TRUE(g.ok());
    EXPECT_TRUE(relationHolds(*g, "on", {g->indexOf(cake->id)}, {g->indexOf(plate->id)}).value_or(false));
    EXPECT_TRUE(relationHolds(*g, "on", {g->indexOf(plate->id)}, {g->indexOf(table->id)}).value_or(false));
    // The cake's centre is over the plate, the plate's over the table.
    EXPECT_LE(std::hypot(cake->position_m.x - plate->position_m.x, cake->position_m.y - plate->position_m.y), 0.125);
    EXPECT_LE(std::abs(plate->position_m.x - table->position_m.x), 0.6 + 1e-6);
  }
}

TEST(StageLayout, ASmallDiningPlanHasNoCollisionAndItsNextToHolds) {
  const SceneTemplate t = diningRoomWith(
      {object("o1", "dining table"), object("o2", "chair"), object("o3", "plate"), object("o4", "cup")},
      {{Relation::On, "o3", "o1", ""}, {Relation::NextTo, "o4", "o3", ""}});
  const ScenePlan plan = selected(inferred(t, diningKb()), diningKb());
  for (uint64_t seed : {1, 2}) {
    const Scene s = laidOut(plan, diningKb(), seed);
    ASSERT_EQ(s.objects.size(), plan.objects.size()) << "seed " << seed;
    auto g = sceneGeometry(s, &diningKb());
    ASSERT_TRUE(g.ok());
    PlausibilityContext context;
    context.scene = &s;
    context.kb = &diningKb();
    const Plausibility p = plausibility(*g, context);
    std::string findings;
    for (const std::string& f : p.findings) findings += f + "; ";
    EXPECT_EQ(p.collision.met, 0) << findings;
    EXPECT_EQ(p.out_of_room.met, 0) << findings;
    const SceneObject *cup = sceneObject(s, "cup"), *plate = sceneObject(s, "plate");
    ASSERT_TRUE(cup && plate);
    EXPECT_TRUE(relationHolds(*g, "next_to", {g->indexOf(cup->id)}, {g->indexOf(plate->id)}).value_or(false));
    EXPECT_EQ(cup->support_parent, plate->support_parent);  // beside it on the table
  }
}

}  // namespace
}  // namespace generate
