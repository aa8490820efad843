// Layout with real geometry (issue 16): the evaluator's mesh test in the sampler, floor
// coverings as layers, functional placement, rooms fitted to their content, the bounded
// search, and the pieces under it (PosedMeshCollider, RelPosIndex, the functional checks), on a
// small KB of multi-part meshes (a table with a top and legs, a chair with a seat and a back).
#include <ctime>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>

#include "generate/functional_checks.h"
#include "generate/inference.h"
#include "generate/model_selection.h"
#include "generate/layout.h"
#include "generate/mesh_collision.h"
#include "generate/model_fixture.h"
#include "generate/plausibility.h"
#include "generate/relations.h"
#include "generate/relpos_index.h"
#include "generate/scene_geometry.h"
#include "kb/sqlite_db.h"

namespace generate {
namespace {

using kb::kPi;

struct Part {
  const char* id;
  const char* category;
  std::vector<gentest::BoxPart> parts;
  kb::Vec3 size;
  double surface_m;  ///< Top support surface height, or 0 for none.
};

std::vector<gentest::BoxPart> tableParts(double w, double d, double h, double leg) {
  return {{{0, 0, h - 0.04}, {w, d, 0.04}},
          {{-w / 2 + leg / 2, -d / 2 + leg / 2, 0}, {leg, leg, h - 0.04}},
          {{w / 2 - leg / 2, -d / 2 + leg / 2, 0}, {leg, leg, h - 0.04}},
          {{-w / 2 + leg / 2, d / 2 - leg / 2, 0}, {leg, leg, h - 0.04}},
          {{w / 2 - leg / 2, d / 2 - leg / 2, 0}, {leg, leg, h - 0.04}}};
}

const std::vector<Part>& parts() {
  static const std::vector<Part> p = {
      {"t:desk", "desk", tableParts(1.2, 0.6, 0.75, 0.05), {1.2, 0.6, 0.75}, 0.75},
      {"t:table", "dining table", tableParts(1.6, 0.9, 0.75, 0.06), {1.6, 0.9, 0.75}, 0.75},
      {"t:coffee", "coffee table", tableParts(1.0, 0.6, 0.42, 0.05), {1.0, 0.6, 0.42}, 0.42},
      // A chair: a seat at 0.45 m on four legs and a back on the far (+Y) side; its front -Y.
      {"t:chair", "chair",
       {{{0, 0, 0.41}, {0.44, 0.44, 0.04}}, {{0, 0.2, 0.45}, {0.44, 0.04, 0.45}},
        {{-0.2, -0.2, 0}, {0.04, 0.04, 0.41}}, {{0.2, -0.2, 0}, {0.04, 0.04, 0.41}},
        {{-0.2, 0.2, 0}, {0.04, 0.04, 0.41}}, {{0.2, 0.2, 0}, {0.04, 0.04, 0.41}}},
       {0.44, 0.44, 0.9}, 0.45},
      {"t:bin", "trash can", {{{0, 0, 0}, {0.3, 0.3, 0.4}}}, {0.3, 0.3, 0.4}, 0},
      {"t:bed", "bed", {{{0, 0, 0}, {1.6, 2.0, 0.5}}, {{0, 0.97, 0.5}, {1.6, 0.06, 0.5}}}, {1.6, 2.0, 1.0}, 0.5},
      {"t:nightstand", "nightstand", {{{0, 0, 0}, {0.45, 0.4, 0.55}}}, {0.45, 0.4, 0.55}, 0.55},
      {"t:wardrobe", "wardrobe", {{{0, 0, 0}, {1.2, 0.6, 2.0}}}, {1.2, 0.6, 2.0}, 0},
      {"t:rug", "rug", {{{0, 0, 0}, {2.0, 1.4, 0.01}}}, {2.0, 1.4, 0.01}, 0},
      {"t:sofa", "sofa", {{{0, 0, 0}, {2.0, 0.9, 0.45}}, {{0, 0.35, 0.45}, {2.0, 0.2, 0.4}}}, {2.0, 0.9, 0.85}, 0.45},
      {"t:tvstand", "tv stand", {{{0, 0, 0}, {1.4, 0.45, 0.5}}}, {1.4, 0.45, 0.5}, 0.5},
      {"t:tv", "television", {{{0, 0, 0}, {1.1, 0.1, 0.65}}}, {1.1, 0.1, 0.65}, 0},
      {"t:fireplace", "fireplace", {{{0, 0, 0}, {1.2, 0.4, 1.0}}}, {1.2, 0.4, 1.0}, 0},
      {"t:door", "door", {{{0, 0, 0}, {0.9, 0.08, 2.05}}}, {0.9, 0.08, 2.05}, 0},
      {"t:bigtv", "television", {{{0, 0, 0}, {2.0, 0.1, 1.15}}}, {2.0, 0.1, 1.15}, 0},
      {"t:chandelier", "chandelier", {{{0, 0, 0}, {1.3, 1.3, 1.74}}}, {1.3, 1.3, 1.74}, 0},
  };
  return p;
}

/// The parts above as a KB with a taxonomy the furniture roles know, and no priors.
class LayoutKb {
 public:
  LayoutKb() { build(); }
  const kb::KnowledgeBase& kb() const { return *kb_; }

 private:
  // Writes the fixture KB and its part meshes (ASSERTs need a void function).
  void build() {
    const std::string dir = dir_.path().string(), path = dir + "/layout.kb";
    std::filesystem::create_directories(dir + "/models");
    std::vector<kbtest::FixtureModel> models;
    for (const Part& p : parts()) models.push_back({p.id, p.id, p.category});
    kbtest::writeFixtureKb(path,
                           {{"object", ""}, {"furniture", "object"}, {"table", "furniture"},
                            {"desk", "table"}, {"dining table", "table"}, {"coffee table", "table"},
                            {"nightstand", "table"}, {"bed", "furniture"}, {"seating", "furniture"},
                            {"chair", "seating"}, {"sofa", "seating"}, {"storage furniture", "furniture"},
                            {"wardrobe", "storage furniture"}, {"cabinet", "storage furniture"},
                            {"tv stand", "cabinet"}, {"container", "object"}, {"trash can", "container"},
                            {"decoration", "object"}, {"rug", "decoration"}, {"electronics", "object"},
                            {"television", "electronics"}, {"appliance", "object"}, {"heater", "appliance"},
                            {"fireplace", "heater"}, {"opening", "object"}, {"door", "opening"}},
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
    db->reset();
    auto opened = kb::KnowledgeBase::open(path);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    kb_ = std::move(*opened);
  }

  kbtest::TempDir dir_;
  std::unique_ptr<kb::KnowledgeBase> kb_;
};

const LayoutKb& layoutKb() {
  static LayoutKb k;
  return k;
}

const Part& part(const std::string& id) {
  for (const Part& p : parts())
    if (p.id == id) return p;
  ADD_FAILURE() << "no part " << id;
  return parts().front();
}

/// A planned object of one of the parts, on the floor unless a parent is given.
PlannedObject planned(const std::string& model, int parent = -1) {
  const Part& p = part(model);
  PlannedObject o;
  o.category = p.category;
  o.word = p.category;
  o.model_id = model;
  auto m = layoutKb().kb().model(model);
  EXPECT_TRUE(m.ok() && m->has_value());
  if (m.ok() && m->has_value()) o.model = **m;
  o.size_m = p.size;
  if (parent >= 0) {
    o.support = PlannedSupport::Object;
    o.parent = parent;
  }
  o.support_stated = true;
  return o;
}

Scene laidOut(const ScenePlan& plan, long long seed = 1, Condition condition = Condition::Full) {
  LayoutOptions options;
  options.condition = condition;
  std::mt19937_64 rng(static_cast<uint64_t>(seed));
  auto scene = layoutScene(plan, layoutKb().kb(), options, rng);
  EXPECT_TRUE(scene.ok());
  return scene.ok() ? *scene : Scene{};
}

SceneGeometry geometryOf(const Scene& s) {
  auto g = sceneGeometry(s, &layoutKb().kb());
  EXPECT_TRUE(g.ok());
  return g.ok() ? *g : SceneGeometry{};
}

Plausibility judged(const Scene& s) {
  const SceneGeometry g = geometryOf(s);
  PlausibilityContext ctx;
  ctx.scene = &s;
  ctx.kb = &layoutKb().kb();
  return plausibility(g, ctx);
}

std::string findings(const Plausibility& p) {
  std::string out;
  for (const std::string& f : p.findings) out += f + "; ";
  return out;
}

const SceneObject* firstOf(const Scene& s, const std::string& category) {
  for (const SceneObject& o : s.objects)
    if (o.category == category) return &o;
  return nullptr;
}

kb::RayInstance instanceOf(const std::string& model, kb::Vec3 at, double yaw) {
  auto mesh = sharedModelMeshCache().get(layoutKb().kb(), model);
  EXPECT_TRUE(mesh.ok());
  kb::RayInstance r;
  r.mesh = *mesh;
  const kb::Vec3 e = r.mesh->bounds().size(), size = part(model).size;
  r.scale = {size.x / e.x, size.y / e.y, size.z / e.z};
  const kb::Vec3 c = r.mesh->bounds().centre();
  r.mesh_origin = {c.x, c.y, r.mesh->bounds().min.z};
  r.position = at;
  r.yaw_rad = yaw;
  return r;
}

// --- The mesh test layout uses -----------------------------------------------------------------

TEST(PosedMeshCollider, MeasuresWhatMeshColliderMeasuresAtAnyPose) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> at(-0.5, 0.5), turn(-kPi, kPi);
  PosedMeshCollider posed;
  const size_t desk = posed.addShape(instanceOf("t:desk", {}, 0));
  const size_t nightstand = posed.addShape(instanceOf("t:nightstand", {}, 0));
  for (int k = 0; k < 20; ++k) {
    const kb::Vec3 pa{at(rng), at(rng), 0}, pb{at(rng), at(rng), 0};
    const double ya = turn(rng), yb = turn(rng);
    MeshCollider world({instanceOf("t:nightstand", pa, ya), instanceOf("t:desk", pb, yb)});
    // The two decide inside by ray parity on different engines (Embree floats, CGAL exact) and
    // the evaluator's collider tests its deepest points first, so a point on an edge may count
    // in one and not the other: they agree on the verdict and within a centimetre.
    const double posed_ab = posed.depthInside(nightstand, {pa, ya}, desk, {pb, yb}), world_ab = world.depthInside(0, 1);
    const double posed_ba = posed.depthInside(desk, {pb, yb}, nightstand, {pa, ya}), world_ba = world.depthInside(1, 0);
    EXPECT_NEAR(posed_ab, world_ab, 0.01) << k;
    EXPECT_NEAR(posed_ba, world_ba, 0.01) << k;
    EXPECT_EQ(std::max(posed_ab, posed_ba) > 0.01, std::max(world_ab, world_ba) > 0.01) << k;
  }
}

TEST(PosedMeshCollider, ABinUnderADeskIsFreeAndAChairSeatUnderItsTopToo) {
  PosedMeshCollider posed;
  const size_t desk = posed.addShape(instanceOf("t:desk", {}, 0));
  const size_t bin = posed.addShape(instanceOf("t:bin", {}, 0));
  const size_t chair = posed.addShape(instanceOf("t:chair", {}, 0));
  EXPECT_FALSE(posed.penetrates(bin, {{0, 0, 0}, 0}, desk, {{0, 0, 0}, 0}, 0.01));
  // A chair facing the desk (turned round), its seat 0.2 m under the top: the back stays out.
  EXPECT_FALSE(posed.penetrates(chair, {{0, -0.42, 0}, kPi}, desk, {{0, 0, 0}, 0}, 0.01));
  // Pushed in until its back meets the top's edge, it goes through.
  EXPECT_TRUE(posed.penetrates(chair, {{0, -0.05, 0}, kPi}, desk, {{0, 0, 0}, 0}, 0.01));
  // A bin standing where a leg is goes through the leg.
  EXPECT_TRUE(posed.penetrates(bin, {{0.55, 0.25, 0}, 0}, desk, {{0, 0, 0}, 0}, 0.01));
}

// --- The relative-position prior's k-d tree ------------------------------------------------------

TEST(RelPosIndex, GivesTheBruteForceKernelEverywhere) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n(0, 0.8);
  std::uniform_real_distribution<double> turn(-kPi, kPi);
  kb::RelPosAnswer a;
  a.bandwidth_m = 0.15;
  a.bandwidth_rad = 0.4;
  for (int k = 0; k < 500; ++k) a.samples.push_back({n(rng), n(rng), 0, turn(rng), ""});
  const RelPosIndex index(a);
  for (int k = 0; k < 300; ++k) {
    const double x = n(rng), y = n(rng), t = turn(rng);
    const double brute = relposKernelBruteForce(a, x, y, t);
    if (brute < kRelPosFloor) continue;
    EXPECT_NEAR(index.kernel(x, y, t), brute, 1e-6) << x << " " << y << " " << t;
  }
}

// --- Layout ---------------------------------------------------------------------------------------

TEST(Layout, ChairsAroundATableTuckUnderItWhereTheMeshesAreApart) {
  ScenePlan plan;
  plan.scene_type = "dining room";
  plan.objects.push_back(planned("t:table"));
  PlannedConstraint around{Relation::Around, 1, 0, true, {}};
  for (int k = 0; k < 4; ++k) {
    plan.objects.push_back(planned("t:chair"));
    around.group.push_back(k + 1);
  }
  plan.constraints.push_back(around);
  int tucked = 0;
  for (long long seed = 1; seed <= 3; ++seed) {
    const Scene s = laidOut(plan, seed);
    ASSERT_GE(s.objects.size(), 5u);
    const Plausibility p = judged(s);
    EXPECT_EQ(p.collision.met, 0) << findings(p);
    EXPECT_GT(p.box_overlap.met, 0);  // some chair's box is in the table's: tucked under
    tucked += p.box_overlap.met > 0;
    const SceneGeometry g = geometryOf(s);
    std::vector<int> chairs;
    for (size_t i = 0; i < g.objects.size(); ++i)
      if (g.objects[i].category == "chair") chairs.push_back(static_cast<int>(i));
    EXPECT_TRUE(relationHolds(g, "around", chairs, {g.indexOf(firstOf(s, "dining table")->id)}).value_or(false));
  }
  EXPECT_GT(tucked, 0);
}

TEST(Layout, ABinUnderTheDeskStandsBetweenItsLegs) {
  ScenePlan plan;
  plan.scene_type = "office";
  plan.objects = {planned("t:desk"), planned("t:bin")};
  plan.constraints.push_back({Relation::Under, 1, 0, true, {}});
  const Scene s = laidOut(plan);
  ASSERT_EQ(s.objects.size(), 2u);
  const Plausibility p = judged(s);
  EXPECT_EQ(p.collision.met, 0) << findings(p);
  const SceneGeometry g = geometryOf(s);
  EXPECT_TRUE(relationHolds(g, "under", {g.indexOf(firstOf(s, "trash can")->id)},
                            {g.indexOf(firstOf(s, "desk")->id)}).value_or(false));
}

TEST(Layout, ARugLiesUnderTheCoffeeTableAndNeverOnAWall) {
  ScenePlan plan;
  plan.scene_type = "living room";
  plan.objects = {planned("t:sofa"), planned("t:coffee"), planned("t:rug")};
  plan.constraints.push_back({Relation::Under, 2, 1, true, {}});
  for (long long seed = 1; seed <= 3; ++seed) {
    const Scene s = laidOut(plan, seed);
    const SceneObject* rug = firstOf(s, "rug");
    ASSERT_NE(rug, nullptr);
    EXPECT_EQ(rug->support_parent, "floor");
    EXPECT_NEAR(rug->position_m.z, 0, 1e-9);
    EXPECT_LE(rug->size_m.z, 0.01);
    const Plausibility p = judged(s);
    EXPECT_EQ(p.collision.met, 0) << findings(p);
    const SceneGeometry g = geometryOf(s);
    EXPECT_TRUE(relationHolds(g, "under", {g.indexOf(rug->id)}, {g.indexOf(firstOf(s, "coffee table")->id)})
                    .value_or(false));
  }
}

TEST(Layout, NightstandsStandAtTheHeadOfABedWhoseHeadIsAgainstAWall) {
  ScenePlan plan;
  plan.scene_type = "bedroom";
  plan.objects = {planned("t:bed"), planned("t:nightstand"), planned("t:nightstand"), planned("t:wardrobe")};
  for (long long seed = 1; seed <= 4; ++seed) {
    const Scene s = laidOut(plan, seed);
    const FunctionalFigures f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
    EXPECT_EQ(f.bed_head_to_wall.met, 1) << seed;
    EXPECT_EQ(f.nightstand_at_head.met, 2) << seed;
    EXPECT_EQ(f.back_to_wall.met, f.back_to_wall.total) << seed;
    const Plausibility p = judged(s);
    EXPECT_EQ(p.collision.met, 0) << findings(p);
    EXPECT_GE(p.navigability, 0.95) << findings(p);
  }
}

// "A bed with a nightstand on each side": the group's left_of and right_of are shared out, one
// nightstand each, and both hold in the view (they were both asked of each nightstand, so one
// side stayed empty).
TEST(Layout, ANightstandOnEachSideStandsOneLeftAndOneRightOfTheBed) {
  SceneTemplate t;
  t.scene_type = "bedroom";
  ObjectSpec bed, stands;
  bed.id = "o1", bed.category = "bed", bed.count = Count{1, false};
  stands.id = "o2", stands.category = "nightstand", stands.count = Count{2, false};
  t.objects = {bed, stands};
  t.constraints = {{Relation::LeftOf, "o2", "o1", ""}, {Relation::RightOf, "o2", "o1", ""}};
  for (long long seed = 1; seed <= 3; ++seed) {
    std::mt19937_64 rng(static_cast<uint64_t>(seed));
    auto plan = inferPlan(t, layoutKb().kb(), InferenceOptions{}, rng);
    ASSERT_TRUE(plan.ok()) << plan.error().message;
    int left = 0, right = 0;
    for (const PlannedConstraint& c : plan->constraints) {
      left += c.relation == Relation::LeftOf;
      right += c.relation == Relation::RightOf;
    }
    EXPECT_EQ(left, 1);
    EXPECT_EQ(right, 1);
    ASSERT_TRUE(selectModels(*plan, layoutKb().kb(), ModelSelectionOptions{}, rng).ok());
    const Scene s = laidOut(*plan, seed);
    ASSERT_NE(firstOf(s, "bed"), nullptr);
    const SceneGeometry g = geometryOf(s);
    std::vector<int> ns;
    for (const SceneObject& o : s.objects)
      if (o.category == "nightstand") ns.push_back(g.indexOf(o.id));
    ASSERT_EQ(ns.size(), 2u);
    const int b = g.indexOf(firstOf(s, "bed")->id);
    EXPECT_TRUE(relationHolds(g, "left_of", ns, {b}).value_or(false)) << seed;
    EXPECT_TRUE(relationHolds(g, "right_of", ns, {b}).value_or(false)) << seed;
  }
}

// The one chandelier model of the catalogs is 1.74 m tall: hung from a 2.6 m ceiling it came
// down to 0.86 m, over the table and into the floor the chairs are reached from. It is made
// smaller, keeping its proportions, until its middle is at head height (2 m).
TEST(Layout, ALampHungFromTheCeilingLeavesHeadRoom) {
  ScenePlan plan;
  plan.scene_type = "dining room";
  plan.objects = {planned("t:table"), planned("t:chandelier")};
  plan.objects[1].support = PlannedSupport::Ceiling;
  plan.constraints.push_back({Relation::Above, 1, 0, true, {}});
  const Scene s = laidOut(plan);
  const SceneObject* lamp = firstOf(s, "chandelier");
  ASSERT_NE(lamp, nullptr);
  EXPECT_NEAR(lamp->position_m.z + lamp->size_m.z, s.room.height_m, 0.01);
  EXPECT_GE(lamp->position_m.z + lamp->size_m.z / 2, 2.0 - 1e-6);
  EXPECT_NEAR(lamp->size_m.x / lamp->size_m.z, 1.3 / 1.74, 1e-6);
  const Plausibility p = judged(s);
  EXPECT_EQ(p.accessibility.met, p.accessibility.total) << findings(p);
}

// A stated object that finds no room on the support inference put under it goes on the support
// below, as the text said, and the inferred one is left out ("a desk with ... a mouse": the
// mouse pad squeezed in, the mouse did not fit on it, and the mouse was dropped).
TEST(Layout, AnObjectWithNoRoomOnItsInferredSupportGoesOnTheSupportBelow) {
  ScenePlan plan;
  plan.scene_type = "office";
  plan.objects = {planned("t:desk"), planned("t:bin", 0), planned("t:nightstand", 1)};
  plan.objects[1].inferred = true;
  const Scene s = laidOut(plan);
  const SceneObject* child = firstOf(s, "nightstand");
  ASSERT_NE(child, nullptr) << ::testing::PrintToString(s.warnings);
  EXPECT_EQ(child->support_parent, firstOf(s, "desk")->id);
  EXPECT_EQ(firstOf(s, "trash can"), nullptr);
}

// An inferred support with no room itself is left out, and what it was to carry goes on the
// support below.
TEST(Layout, WhatAnInferredSupportWithNoRoomCarriesGoesOnTheSupportBelow) {
  ScenePlan plan;
  plan.scene_type = "office";
  plan.objects = {planned("t:desk"), planned("t:table", 0), planned("t:bin", 1)};
  plan.objects[1].inferred = true;
  const Scene s = laidOut(plan);
  const SceneObject* bin = firstOf(s, "trash can");
  ASSERT_NE(bin, nullptr) << ::testing::PrintToString(s.warnings);
  EXPECT_EQ(bin->support_parent, firstOf(s, "desk")->id);
  EXPECT_EQ(firstOf(s, "dining table"), nullptr);
}

// "a big TV": a television wider than the stand inference gave it hangs on a wall instead, and
// the stand is left out (the TV was left out).
TEST(Layout, ATelevisionTooWideForItsInferredStandHangsOnAWall) {
  ScenePlan plan;
  plan.scene_type = "living room";
  plan.objects = {planned("t:sofa"), planned("t:tvstand"), planned("t:bigtv", 1)};
  plan.objects[1].inferred = true;
  const Scene s = laidOut(plan);
  const SceneObject* tv = firstOf(s, "television");
  ASSERT_NE(tv, nullptr) << ::testing::PrintToString(s.warnings);
  EXPECT_EQ(tv->support_parent, "wall");
  EXPECT_EQ(firstOf(s, "tv stand"), nullptr);
}

TEST(Layout, AFireplaceStandsOnTheFloorWithItsBackToAWall) {
  ScenePlan plan;
  plan.scene_type = "living room";
  plan.objects = {planned("t:fireplace"), planned("t:sofa")};
  const Scene s = laidOut(plan);
  const SceneObject* f = firstOf(s, "fireplace");
  ASSERT_NE(f, nullptr);
  EXPECT_NEAR(f->position_m.z, 0, 1e-9);
  const FunctionalFigures ff = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
  EXPECT_EQ(ff.back_to_wall.met, 1);
  EXPECT_EQ(ff.seating_faces_focus.met, 1) << (ff.findings.empty() ? "" : ff.findings[0]);
}

TEST(Layout, ATelevisionOnItsStandFacesTheSofa) {
  ScenePlan plan;
  plan.scene_type = "living room";
  plan.objects = {planned("t:tvstand"), planned("t:tv", 0), planned("t:sofa"), planned("t:coffee")};
  for (long long seed = 1; seed <= 3; ++seed) {
    const Scene s = laidOut(plan, seed);
    const FunctionalFigures f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
    EXPECT_EQ(f.tv_faces_seating.met, 1) << seed;
    EXPECT_EQ(f.seating_faces_focus.met, 1) << seed;
    EXPECT_EQ(judged(s).collision.met, 0);
  }
}

TEST(Layout, ADeskGetsItsChairInFront) {
  ScenePlan plan;
  plan.scene_type = "office";
  plan.objects = {planned("t:desk"), planned("t:chair")};
  for (long long seed = 1; seed <= 3; ++seed) {
    const Scene s = laidOut(plan, seed);
    const FunctionalFigures f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
    EXPECT_EQ(f.desk_chair_in_front.met, 1) << seed;
    EXPECT_EQ(judged(s).collision.met, 0);
  }
}

TEST(Layout, TheRoomFitsADeskAndAChair) {
  ScenePlan plan;
  plan.scene_type = "office";
  plan.objects = {planned("t:desk"), planned("t:chair")};
  const Scene s = laidOut(plan);
  EXPECT_LT(kb::signedArea(s.room.polygon), 12.0);
  EXPECT_GT(kb::signedArea(s.room.polygon), 4.0);
}

TEST(Layout, AnLShapedRoomKeepsEverythingInsideIt) {
  ScenePlan plan;
  plan.scene_type = "living room";
  Room l;
  l.polygon = {{-3, -2}, {3, -2}, {3, 0.5}, {0.5, 0.5}, {0.5, 2}, {-3, 2}};
  plan.room = l;
  plan.objects = {planned("t:sofa"), planned("t:coffee"), planned("t:table"), planned("t:wardrobe")};
  for (int k = 0; k < 4; ++k) plan.objects.push_back(planned("t:chair"));
  for (long long seed = 1; seed <= 3; ++seed) {
    const Scene s = laidOut(plan, seed);
    const Plausibility p = judged(s);
    EXPECT_EQ(p.out_of_room.met, 0) << findings(p);
    EXPECT_EQ(p.collision.met, 0) << findings(p);
    EXPECT_GE(s.objects.size(), 7u);
  }
}

TEST(Layout, TwoHundredChairsEndWithinTheBudgetAndSayWhatIsLeftOut) {
  ScenePlan plan;
  plan.scene_type = "dining room";
  for (int k = 0; k < 200; ++k) plan.objects.push_back(planned("t:chair"));
  LayoutOptions options;
  options.time_budget_ms = 1000;
  std::mt19937_64 rng(1);
  // The budget is this thread's CPU time (a busy machine does not eat it), so is the check.
  auto cpu_ms = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
  };
  const double t0 = cpu_ms();
  auto s = layoutScene(plan, layoutKb().kb(), options, rng);
  const double ms = cpu_ms() - t0;
  ASSERT_TRUE(s.ok());
  EXPECT_LT(ms, 3 * options.time_budget_ms + 1500);
  EXPECT_GT(s->objects.size(), 20u);
  EXPECT_EQ(judged(*s).collision.met, 0);
}

// --- Functional checks -----------------------------------------------------------------------------

SceneObject at(const std::string& id, const char* model, kb::Vec3 p, double yaw = 0) {
  SceneObject o;
  o.id = id;
  o.model_id = model;
  o.category = part(model).category;
  o.size_m = part(model).size;
  o.position_m = p;
  o.yaw_rad = yaw;
  return o;
}

Scene handRoom(std::vector<SceneObject> objects) {
  Scene s;
  s.room.polygon = {{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  s.objects = std::move(objects);
  return s;
}

TEST(FunctionalChecks, ABedMidRoomWithNightstandsAtItsFootFailsBoth) {
  // Bed facing -Y (head to +Y), 1 m from the back wall; nightstands beside its foot.
  const Scene s = handRoom({at("bed-1", "t:bed", {2.5, 2.0, 0}), at("nightstand-1", "t:nightstand", {1.45, 1.3, 0}),
                            at("nightstand-2", "t:nightstand", {3.55, 1.3, 0})});
  const FunctionalFigures f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
  EXPECT_EQ(f.bed_head_to_wall.total, 1);
  EXPECT_EQ(f.bed_head_to_wall.met, 0);
  EXPECT_EQ(f.nightstand_at_head.total, 2);
  EXPECT_EQ(f.nightstand_at_head.met, 0);
  EXPECT_EQ(f.room_has_door.met, 0);
}

TEST(FunctionalChecks, ABedAgainstTheWallWithNightstandsAtItsHeadPasses) {
  const Scene s = handRoom({at("bed-1", "t:bed", {2.5, 3.0, 0}), at("nightstand-1", "t:nightstand", {1.45, 3.795, 0}),
                            at("nightstand-2", "t:nightstand", {3.55, 3.795, 0})});
  const FunctionalFigures f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
  EXPECT_EQ(f.bed_head_to_wall.met, 1);
  EXPECT_EQ(f.nightstand_at_head.met, 2);
}

TEST(FunctionalChecks, ADoorWithAWardrobeInItsSwingIsNotClear) {
  // Door on the back wall facing -Y (into the room); a wardrobe 0.3 m in front of it.
  Scene s = handRoom({at("door-1", "t:door", {1.0, 3.96, 0}), at("wardrobe-1", "t:wardrobe", {1.0, 3.3, 0})});
  FunctionalFigures f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
  EXPECT_EQ(f.door_clear.total, 1);
  EXPECT_EQ(f.door_clear.met, 0);
  EXPECT_EQ(f.room_has_door.met, 1);
  s.objects[1].position_m = {3.5, 3.7, 0};
  f = functionalFigures(geometryOf(s), &layoutKb().kb().taxonomy());
  EXPECT_EQ(f.door_clear.met, 1);
}

}  // namespace
}  // namespace generate
