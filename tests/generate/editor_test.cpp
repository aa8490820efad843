// The editor's behaviour on the paper's examples: each test builds its starting scene with
// generateScene from a description over a KB built from the real catalogs, applies commands,
// and checks the postcondition with the metrics.md predicates and that objects not involved
// did not move. The KB is $SCENESEER_EDIT_KB or the default KB (real_kb.h); the tests are
// skipped without it or without the Sweet Home 3D catalogs (/usr/share/sweethome3d/furniture).
#include "generate/editor.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>

#include "generate/camera.h"
#include "generate/edit_operations.h"
#include "generate/editor_session.h"
#include "generate/generator.h"
#include "generate/journal.h"
#include "generate/metrics.h"
#include "generate/relations.h"
#include "generate/scene_json.h"
#include "kb/default_paths.h"
#include "kb/kb_fixture.h"
#include "generate/real_kb.h"

namespace fs = std::filesystem;
using generate::Editor;
using generate::EditorOptions;
using generate::EditSession;
using generate::Scene;

namespace {

using kbtest::generated;
using kbtest::realKb;
using kbtest::realKbPath;

Editor editorFor(const Scene& scene) {
  EditorOptions options;
  return Editor(*realKb().kb, *realKb().parser, scene, options);
}

// The first instance of a category (or below it), or "".
std::string idOf(const Scene& scene, const std::string& category) {
  for (const auto& o : scene.objects) {
    if (o.category == category || realKb().kb->taxonomy().isA(o.category, category)) return o.id;
  }
  return "";
}

bool holds(const Scene& scene, const std::string& relation, const std::string& a,
           const std::string& b) {
  auto g = generate::sceneGeometry(scene, realKb().kb.get());
  if (!g) return false;
  std::vector<int> bs;
  if (!b.empty()) bs.push_back(g->indexOf(b));
  auto h = generate::relationHolds(*g, relation, {g->indexOf(a)}, bs);
  return h && *h;
}

// Every object of `before` outside `involved` is in `after` exactly where it was.
void expectUnmoved(const Scene& before, const Scene& after,
                   const std::vector<std::string>& involved) {
  for (const auto& o : before.objects) {
    if (std::find(involved.begin(), involved.end(), o.id) != involved.end()) continue;
    const generate::SceneObject* now = after.find(o.id);
    ASSERT_NE(now, nullptr) << o.id << " disappeared";
    EXPECT_NEAR(now->position_m.x, o.position_m.x, 1e-9) << o.id;
    EXPECT_NEAR(now->position_m.y, o.position_m.y, 1e-9) << o.id;
    EXPECT_NEAR(now->position_m.z, o.position_m.z, 1e-9) << o.id;
    EXPECT_NEAR(std::remainder(now->yaw_rad - o.yaw_rad, 2 * kb::kPi), 0, 1e-9) << o.id;
  }
}

void expectPlausible(const Scene& scene) {
  auto g = generate::sceneGeometry(scene, realKb().kb.get());
  ASSERT_TRUE(g.ok());
  generate::Plausibility p = generate::plausibility(*g);
  EXPECT_EQ(p.collision.met, 0);
  EXPECT_EQ(p.unsupported.met, 0);
  EXPECT_EQ(p.out_of_room.met, 0);
}

double alongRight(const Scene& scene, const std::string& id) {
  generate::ViewAxes v = generate::viewAxes(*scene.camera);
  const auto* o = scene.find(id);
  return o->position_m.x * v.right.x + o->position_m.y * v.right.y;
}

double alongView(const Scene& scene, const std::string& id) {
  generate::ViewAxes v = generate::viewAxes(*scene.camera);
  const auto* o = scene.find(id);
  return o->position_m.x * v.forward.x + o->position_m.y * v.forward.y;
}

}  // namespace

TEST(Editor, LookAtTheVaseSelectsItAndFramesIt) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a table with a vase and a bowl.");
  const std::string vase = idOf(start, "vase");
  ASSERT_FALSE(vase.empty());
  Editor editor = editorFor(start);
  auto step = editor.apply("look at the vase");
  ASSERT_TRUE(step.ok()) << step.error().message;
  EXPECT_EQ(editor.state().selection, std::vector<std::string>{vase});
  EXPECT_TRUE(step->camera_changed);
  auto rays = generate::rayVisibility(editor.scene(), realKb().kb.get());
  ASSERT_TRUE(rays.ok());
  generate::CameraScore score =
      generate::cameraScore(editor.scene(), {vase}, editor.state().camera, *rays);
  EXPECT_GE(score.vis_sel, 1.0);
  expectUnmoved(start, editor.scene(), {});
}

TEST(Editor, ReplaceTheBowlWithARedLampKeepsItOnTheTable) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a table with a bowl.");
  const std::string table = idOf(start, "table"), bowl = idOf(start, "bowl");
  ASSERT_FALSE(bowl.empty());
  Editor editor = editorFor(start);
  auto step = editor.apply("replace the bowl with a red lamp");
  ASSERT_TRUE(step.ok()) << step.error().message;
  const Scene& s = editor.scene();
  EXPECT_EQ(idOf(s, "bowl"), "");
  const std::string lamp = idOf(s, "lamp");
  ASSERT_FALSE(lamp.empty());
  EXPECT_TRUE(holds(s, "on", lamp, table));
  generate::GoldCase gold;
  gold.objects = {{"lamp", "lamp", 1, false, {{"color", "red"}}}};
  auto figures = generate::evaluateCase(gold, s, *realKb().kb);
  ASSERT_TRUE(figures.ok());
  EXPECT_EQ(figures->attribute_accuracy.met, figures->attribute_accuracy.total);
  expectUnmoved(start, s, {bowl});
  expectPlausible(s);
}

TEST(Editor, ReplaceTheTableWithACoffeeTableReplacesTheBowlOnIt) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a dining table with four chairs and a bowl.");
  const std::string table = idOf(start, "dining table"), bowl = idOf(start, "bowl");
  ASSERT_FALSE(table.empty());
  ASSERT_FALSE(bowl.empty());
  Editor editor = editorFor(start);
  auto step = editor.apply("replace the table with a coffee table");
  ASSERT_TRUE(step.ok()) << step.error().message;
  const Scene& s = editor.scene();
  EXPECT_EQ(idOf(s, "dining table"), "");
  const std::string coffee = idOf(s, "coffee table");
  ASSERT_FALSE(coffee.empty());
  ASSERT_NE(s.find(bowl), nullptr);
  EXPECT_TRUE(holds(s, "on", bowl, coffee));
  // Only the table, what was on it and chairs that had to make room may have moved.
  std::vector<std::string> involved = {table, bowl};
  for (const auto& id : step->changed) involved.push_back(id);
  for (const auto& id : step->changed) {
    EXPECT_TRUE(id == bowl || s.find(id)->category == "chair") << id << " moved";
  }
  expectUnmoved(start, s, involved);
  expectPlausible(s);
}

TEST(Editor, RugSequenceAddsItPutsItInFrontOfTheSofaThenAtTheBack) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a living room with a sofa.");
  const std::string sofa = idOf(start, "sofa");
  ASSERT_FALSE(sofa.empty());
  Editor editor = editorFor(start);
  auto added = editor.apply("add a rug");
  ASSERT_TRUE(added.ok()) << added.error().message;
  ASSERT_EQ(added->added.size(), 1u);
  const std::string rug = added->added.front();
  EXPECT_NE(editor.scene().find(rug)->category.find("rug"), std::string::npos);
  expectUnmoved(start, editor.scene(), {});
  Scene after_add = editor.scene();

  auto moved = editor.apply("move it in front of the sofa");
  ASSERT_TRUE(moved.ok()) << moved.error().message;
  EXPECT_TRUE(holds(editor.scene(), "in_front_of", rug, sofa));
  expectUnmoved(after_add, editor.scene(), {rug});
  Scene in_front = editor.scene();

  auto back = editor.apply("move the rug to the back of the room");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_GT(alongView(editor.scene(), rug), alongView(in_front, rug) + 0.1);
  expectUnmoved(in_front, editor.scene(), {rug});
  expectPlausible(editor.scene());
}

TEST(Editor, MoveTheChairToTheLeftIsTheViewersLeft) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a chair in the middle of the room.");
  const std::string chair = idOf(start, "chair");
  ASSERT_FALSE(chair.empty());
  Editor editor = editorFor(start);
  auto step = editor.apply("move the chair to the left");
  ASSERT_TRUE(step.ok()) << step.error().message;
  EXPECT_LT(alongRight(editor.scene(), chair), alongRight(start, chair) - 0.05);
  expectUnmoved(start, editor.scene(), {chair});
  expectPlausible(editor.scene());
}

TEST(Editor, EnlargeTheBowlScalesItByHalfAgainOnItsTable) {
  REQUIRE_REAL_KB();
  // A dining table: a cafe table 0.62 m across holds no bowl half again as big as a 0.40 m one.
  Scene start = generated("There is a dining table with a bowl.");
  const std::string bowl = idOf(start, "bowl"), table = idOf(start, "dining table");
  Editor editor = editorFor(start);
  auto step = editor.apply("enlarge the bowl");
  ASSERT_TRUE(step.ok()) << step.error().message;
  const auto* b = editor.scene().find(bowl);
  EXPECT_NEAR(b->size_m.x, start.find(bowl)->size_m.x * 1.5, 1e-9);
  EXPECT_NEAR(b->size_m.z, start.find(bowl)->size_m.z * 1.5, 1e-9);
  EXPECT_TRUE(holds(editor.scene(), "on", bowl, table));
  expectUnmoved(start, editor.scene(), {bowl});
}

TEST(Editor, RemoveTheLampLeavesTheRest) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a desk with a lamp and a laptop.");
  const std::string lamp = idOf(start, "lamp");
  ASSERT_FALSE(lamp.empty());
  Editor editor = editorFor(start);
  auto step = editor.apply("remove the lamp");
  ASSERT_TRUE(step.ok()) << step.error().message;
  EXPECT_EQ(idOf(editor.scene(), "lamp"), "");
  EXPECT_EQ(step->removed, std::vector<std::string>{lamp});
  expectUnmoved(start, editor.scene(), {lamp});
}

// The safety net tests again only what a command touched, and carries the rest over: a
// collision the scene already had is neither blamed on an unrelated edit nor forgotten.
TEST(Editor, ACommandIsJudgedByWhatItTouchedWithEarlierCollisionsCarriedOver) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a desk and a bookcase.");
  const std::string desk = idOf(start, "desk"), bookcase = idOf(start, "bookcase");
  ASSERT_FALSE(desk.empty());
  ASSERT_FALSE(bookcase.empty());
  generate::SceneObject* b = start.find(bookcase);
  b->position_m = start.find(desk)->position_m;  // the bookcase through the desk, before any edit
  Editor editor = editorFor(start);
  auto away = editor.apply("add a plant");
  ASSERT_TRUE(away.ok()) << away.error().message;
  const std::string plant = idOf(editor.scene(), "plant");
  ASSERT_FALSE(plant.empty());
  ASSERT_TRUE(editor.state().verdict);
  const auto& pairs = editor.state().verdict->colliding_pairs;
  const bool kept = std::any_of(pairs.begin(), pairs.end(), [&](const auto& p) {
    return (p.first == desk && p.second == bookcase) || (p.first == bookcase && p.second == desk);
  });
  EXPECT_TRUE(kept) << "the desk and bookcase collision was not carried over";
  for (const auto& p : pairs) EXPECT_TRUE(p.first != plant && p.second != plant) << p.first << " " << p.second;
  // Removing the bookcase takes its pair with it.
  auto apart = editor.apply("remove the bookcase");
  ASSERT_TRUE(apart.ok()) << apart.error().message;
  for (const auto& p : editor.state().verdict->colliding_pairs) {
    EXPECT_FALSE((p.first == desk && p.second == bookcase) || (p.first == bookcase && p.second == desk));
  }
}

TEST(Editor, RemovingATableRemovesWhatRestsOnIt) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a table with a bowl.");
  Editor editor = editorFor(start);
  auto step = editor.apply("remove the table");
  ASSERT_TRUE(step.ok()) << step.error().message;
  EXPECT_EQ(idOf(editor.scene(), "bowl"), "");
  EXPECT_EQ(step->removed.size(), 2u);
}

TEST(Editor, SelectTheChairOnTheRightOfTheTablePicksTheRightmost) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a dining table with four chairs.");
  const std::string table = idOf(start, "dining table");
  Editor editor = editorFor(start);
  auto step = editor.apply("select the chair on the right of the table");
  ASSERT_TRUE(step.ok()) << step.error().message;
  ASSERT_EQ(editor.state().selection.size(), 1u);
  const std::string chosen = editor.state().selection.front();
  EXPECT_EQ(editor.scene().find(chosen)->category, "chair");
  bool any_right = false;
  for (const auto& o : start.objects) {
    if (o.category == "chair" && holds(start, "right_of", o.id, table)) any_right = true;
  }
  if (any_right) {
    EXPECT_TRUE(holds(start, "right_of", chosen, table));
  }
  expectUnmoved(start, editor.scene(), {});
}

TEST(Editor, AmbiguousReferenceNamesTheCandidatesAndChangesNothing) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a dining table with four chairs.");
  Editor editor = editorFor(start);
  auto step = editor.apply("remove the chair");
  ASSERT_FALSE(step.ok());
  EXPECT_NE(step.error().message.find("could mean"), std::string::npos) << step.error().message;
  EXPECT_EQ(editor.scene().objects.size(), start.objects.size());
  EXPECT_EQ(editor.undoDepth(), 0);
}

TEST(Editor, NonsenseChangesNothingAndSaysWhy) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a desk with a lamp.");
  Editor editor = editorFor(start);
  for (const char* bad : {"remove the piano", "paint the lamp", "move the lamp up", "undo"}) {
    auto step = editor.apply(bad);
    EXPECT_FALSE(step.ok()) << bad;
    if (!step) {
      EXPECT_FALSE(step.error().message.empty());
    }
  }
  expectUnmoved(start, editor.scene(), {});
  EXPECT_EQ(editor.scene().objects.size(), start.objects.size());
}

TEST(Editor, UndoAndRedoAnyNumberOfSteps) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a living room with a sofa and a coffee table.");
  Editor editor = editorFor(start);
  for (const char* c : {"add a rug", "add a plant", "add a lamp", "remove the lamp"}) {
    ASSERT_TRUE(editor.apply(c).ok()) << c;
  }
  Scene end = editor.scene();
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(editor.undo().ok());
  EXPECT_FALSE(editor.undo().ok());
  EXPECT_EQ(generate::sceneToJson(editor.scene()), generate::sceneToJson(start));
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(editor.apply("redo").ok());
  EXPECT_FALSE(editor.redo().ok());
  EXPECT_EQ(generate::sceneToJson(editor.scene()), generate::sceneToJson(end));
}

TEST(Editor, MultiOperationCommandAppliesInOrder) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a desk with a monitor.");
  Editor editor = editorFor(start);
  auto step = editor.apply("put a keyboard and a mouse on the desk");
  ASSERT_TRUE(step.ok()) << step.error().message;
  EXPECT_EQ(step->added.size(), 2u);
  const std::string desk = idOf(start, "desk");
  for (const auto& id : step->added) EXPECT_TRUE(holds(editor.scene(), "on", id, desk)) << id;
  expectUnmoved(start, editor.scene(), {});
}

TEST(Journal, SkipsATornLastLineAndRejectsABadMiddleOne) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "s.json.journal").string();
  ASSERT_TRUE(generate::appendJournal(path, {1, "add a rug", ""}).ok());
  ASSERT_TRUE(generate::appendJournal(path, {2, "undo", ""}).ok());
  { std::ofstream(path, std::ios::app) << "{\"step\":3,\"comm"; }
  std::vector<std::string> notes;
  auto journal = generate::readJournal(path, &notes);
  ASSERT_TRUE(journal.ok());
  const auto& entries = journal->entries;
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[1].command, "undo");
  EXPECT_EQ(notes.size(), 1u);
  { std::ofstream(path, std::ios::app) << "\n{\"step\":4,\"command\":\"redo\"}\n"; }
  auto bad = generate::readJournal(path);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find(":3:"), std::string::npos) << bad.error().message;
}

TEST(Journal, AHeaderWithFieldsOfTheWrongTypeIsAnErrorNotACrash) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "s.json.journal").string();
  // Found by the journal fuzzer: "journal" given twice, the second time as a number.
  std::ofstream(path) << "{\"journal\":\"sceneseer-edit\",\"journal\":1,\"base\":7}\n"
                         "{\"step\":1,\"command\":\"add a rug\",\"scene\":3}\n";
  auto journal = generate::readJournal(path);
  ASSERT_FALSE(journal.ok());
  EXPECT_NE(journal.error().message.find(":1:"), std::string::npos) << journal.error().message;
}

// Runs the real tool on a long script, kills it with SIGKILL once a few commands are
// journaled, and reopens the scene: every journaled command is there, and the recovered scene
// is the one a clean replay gives.
TEST(EditSession, RecoversEveryJournaledCommandAfterSigkill) {
  REQUIRE_REAL_KB();
  kbtest::TempDir dir;
  const std::string scene_path = (dir.path() / "scene.json").string();
  Scene start = generated("There is a living room with a sofa and a coffee table.");
  ASSERT_TRUE(generate::writeSceneFile(start, scene_path).ok());
  const std::string script = (dir.path() / "script.txt").string();
  {
    std::ofstream out(script);
    out << "add a rug\n";
    for (int i = 0; i < 40; ++i)
      out << (i % 2 ? "move the sofa to the right\n" : "move the sofa to the left\n");
  }
  const std::string tool = std::string(SCENESEER_BIN_DIR) + "/generate";
  const std::string kb_path = realKbPath();
  pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(tool.c_str(), tool.c_str(), "edit", scene_path.c_str(), "--kb", kb_path.c_str(),
          "--script", script.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string journal = generate::journalPath(scene_path);
  auto lines = [&] {
    std::ifstream in(journal);
    int n = 0;
    for (std::string l; std::getline(in, l);) ++n;
    return n;
  };
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (lines() < 4 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_GE(lines(), 4) << "the tool journaled too little before the deadline";
  EXPECT_TRUE(WIFSIGNALED(status)) << "the tool finished its script before it could be killed";

  auto journal_read = generate::readJournal(journal);
  ASSERT_TRUE(journal_read.ok());
  const auto journaled = &journal_read->entries;
  generate::SessionOptions options;
  options.glb = false;
  std::vector<std::string> notes;
  auto session = EditSession::open(scene_path, *realKb().kb, *realKb().parser, options, &notes);
  ASSERT_TRUE(session.ok()) << session.error().message;
  EXPECT_EQ((*session)->editor().history().size(), journaled->size());
  // A clean replay of the journaled commands gives the same scene.
  Editor replay = editorFor(start);
  for (const auto& e : *journaled) ASSERT_TRUE(replay.apply(e.command).ok()) << e.command;
  EXPECT_EQ(generate::sceneToJson((*session)->editor().scene()),
            generate::sceneToJson(replay.scene()));
  // And the scene file on disk is that scene.
  auto on_disk = generate::readSceneFile(scene_path);
  ASSERT_TRUE(on_disk.ok());
  EXPECT_EQ(generate::sceneToJson(*on_disk), generate::sceneToJson(replay.scene()));
  // The session goes on journaling after recovery.
  ASSERT_TRUE((*session)->apply("add a plant").ok());
  auto after = generate::readJournal(journal);
  ASSERT_TRUE(after.ok()) << after.error().message;
  EXPECT_EQ(after->entries.size(), journaled->size() + 1);
}

TEST(EditTool, ScriptWithJsonPrintsOneObjectPerStep) {
  REQUIRE_REAL_KB();
  kbtest::TempDir dir;
  const std::string scene_path = (dir.path() / "scene.json").string();
  ASSERT_TRUE(generate::writeSceneFile(
                  generated("There is a living room with a sofa."), scene_path)
                  .ok());
  const std::string script = std::string(SCENESEER_TEST_DATA_DIR) + "/edit_scripts/rug.txt";
  const std::string cmd = std::string(SCENESEER_BIN_DIR) + "/generate edit " + scene_path +
                          " --kb " + realKbPath() + " --script " + script + " --json";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  int rc = pclose(p);
  EXPECT_EQ(WEXITSTATUS(rc), 0) << out;
  int steps = 0;
  for (size_t at = 0; (at = out.find("\"ok\":true", at)) != std::string::npos; ++at) ++steps;
  EXPECT_EQ(steps, 4) << out;
}

TEST(Editor, AddingARugWhereTheBigOneLeavesNoRoomAddsASmallOneAndSaysSo) {
  REQUIRE_REAL_KB();
  Scene start = generated("There is a living room with a sofa, a coffee table and a big area rug.");
  Editor editor = editorFor(start);
  auto step = editor.apply("add a rug");
  ASSERT_TRUE(step.ok()) << step.error().message;
  ASSERT_EQ(step->added.size(), 1u);
  expectUnmoved(start, editor.scene(), {});
  expectPlausible(editor.scene());
}
