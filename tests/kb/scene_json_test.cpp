// Tests of the scene codec (kb/scene_json.h): a round trip of every field, the writer's
// layout, every malformed case with its message under both read policies (Strict refuses the
// scene, Lenient skips the object or ignores the field), support references (ids, cycles,
// skipped parents) and the repairs both policies make with a note.
#include "kb/scene_json.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "kb/scene_text.h"

namespace kb {
namespace {

using kbtest::kDesk;
using kbtest::sceneWith;

kb::Result<Scene> lenient(const std::string& text, const std::string& file, SceneIssues& issues) {
  return readScene(text, file, ReadPolicy::Lenient, issues);
}

/// Strict reading; `notes` receives the formatted notes.
kb::Result<Scene> strict(const std::string& text, const std::string& file,
                         std::vector<std::string>* notes = nullptr) {
  SceneIssues issues;
  kb::Result<Scene> scene = readScene(text, file, ReadPolicy::Strict, issues);
  if (notes) {
    for (const SceneIssue& issue : issues) notes->push_back(formatSceneIssue(file, issue));
  }
  return scene;
}

bool anyIssueContains(const SceneIssues& issues, const std::string& text) {
  return std::any_of(issues.begin(), issues.end(), [&](const SceneIssue& issue) {
    return formatSceneIssue("scene.json", issue).find(text) != std::string::npos;
  });
}

std::string allIssues(const SceneIssues& issues) {
  std::string text;
  for (const SceneIssue& issue : issues) text += formatSceneIssue("scene.json", issue) + "\n";
  return text;
}

/// Reads one scene that must fail as a whole under both policies; returns the error message.
std::string sceneError(const std::string& text) {
  for (ReadPolicy policy : {ReadPolicy::Strict, ReadPolicy::Lenient}) {
    SceneIssues issues;
    kb::Result<Scene> scene = readScene(text, "bad.json", policy, issues);
    EXPECT_FALSE(scene.ok());
    if (!scene.ok() && policy == ReadPolicy::Lenient) return scene.error().message;
  }
  return std::string();
}

TEST(SceneJson, ReadsEveryFieldOfAGoodScene) {
  const std::string text = sceneWith(
      R"({"id": "monitor-1", "category": "monitor", "label": "screen", "model_id": "proc:monitor",
  "attributes": ["black"], "tint": {"colour": "green", "rgb": [0.1, 0.6, 2]},
  "credit": {"model": "Monitor", "creator": "Ann", "license": "CC-BY"},
  "position_m": [2, 2.8, 0.75], "yaw_rad": 0.5, "size_m": [0.6, 0.2, 0.45],
  "support": {"parent": "desk-1", "surface": 0}},
)" + std::string(kDesk) +
          R"(,
{"id": "painting-1", "category": "painting", "label": "painting", "position_m": [2, 2.98, 1.4],
  "yaw_rad": 0, "size_m": [0.8, 0.04, 0.6], "has_front": true, "support": {"parent": "wall", "wall": 2}},
{"id": "pendant-lamp-1", "category": "pendant lamp", "position_m": [2, 1.5, 1.9], "yaw_rad": 0,
  "size_m": [0.4, 0.4, 0.6], "has_front": false, "support": {"parent": "ceiling"}},
{"id": "mug-1", "category": "mug", "position_m": [2.5, 2.5, 0.75], "yaw_rad": 0,
  "size_m": [0.1, 0.08, 0.1], "support": {"parent": "desk-1", "surface": null, "attachment": "left"}})",
      R"( "camera": {"position": [0.5, 0.5, 1.6], "target": [2, 2, 0.8], "up": [0, 0, 1], "fov_deg": 50},
 "provenance": {"text": "a desk with a monitor", "kb": "default.kb", "seed": 7, "condition": "full"},
 "warnings": ["none"],)");
  for (ReadPolicy policy : {ReadPolicy::Strict, ReadPolicy::Lenient}) {
    SceneIssues issues;
    kb::Result<Scene> scene = readScene(text, "scenes/test.json", policy, issues);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_TRUE(issues.empty()) << allIssues(issues);
    EXPECT_EQ(scene->id, "test-scene");
    EXPECT_EQ(scene->scene_type, "office");
    EXPECT_EQ(scene->room.name, "study");
    ASSERT_EQ(scene->room.polygon.size(), 4u);
    EXPECT_DOUBLE_EQ(scene->room.polygon[1].x, 4);
    EXPECT_DOUBLE_EQ(scene->room.height_m, 2.5);
    ASSERT_EQ(scene->objects.size(), 5u);

    const SceneObject& monitor = scene->objects[0];
    EXPECT_EQ(monitor.label, "screen");
    EXPECT_EQ(monitor.category, "monitor");
    EXPECT_EQ(monitor.model_id, "proc:monitor");
    EXPECT_EQ(monitor.attributes, std::vector<std::string>{"black"});
    EXPECT_EQ(monitor.tint_colour, "green");
    EXPECT_DOUBLE_EQ(monitor.tint_rgb[2], 1.0);  // clamped into [0, 1]
    EXPECT_EQ(monitor.creator, "Ann");
    EXPECT_EQ(monitor.license, "CC-BY");
    EXPECT_DOUBLE_EQ(monitor.position_m.y, 2.8);
    EXPECT_DOUBLE_EQ(monitor.yaw_rad, 0.5);
    EXPECT_DOUBLE_EQ(monitor.size_m.z, 0.45);
    EXPECT_EQ(monitor.support_parent, "desk-1");  // the desk comes after it in the file
    EXPECT_EQ(monitor.support_surface, 0);
    EXPECT_EQ(monitor.attachment, Side::Bottom);
    EXPECT_TRUE(monitor.has_front);
    EXPECT_EQ(monitor.line, 6);  // the camera, provenance and warnings take two lines
    EXPECT_EQ(scene->objects[1].line, 11);
    EXPECT_EQ(scene->objects[1].label, "");  // no label: the category
    EXPECT_EQ(scene->objects[2].label, "");  // a label equal to the category is none
    EXPECT_EQ(scene->objects[2].support_parent, "wall");
    EXPECT_EQ(scene->objects[2].wall_index, 2);
    EXPECT_EQ(scene->objects[2].attachment, Side::Back);  // default for walls
    EXPECT_EQ(scene->objects[3].attachment, Side::Top);   // default for the ceiling
    EXPECT_FALSE(scene->objects[3].has_front);
    EXPECT_EQ(scene->objects[4].support_surface, -1);
    EXPECT_EQ(scene->objects[4].attachment, Side::Left);
    ASSERT_TRUE(scene->camera.has_value());
    EXPECT_DOUBLE_EQ(scene->camera->fov_deg, 50);
    EXPECT_EQ(scene->provenance.seed, 7);
    EXPECT_EQ(scene->provenance.kb, "default.kb");
    EXPECT_EQ(scene->warnings, std::vector<std::string>{"none"});
  }
}

TEST(SceneJson, AnEmptyObjectListIsAnEmptyScene) {
  kb::Result<Scene> scene = strict(sceneWith(""), "empty.json");
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(scene->objects.empty());
}

Scene studyScene() {
  Scene s;
  s.id = "study";
  s.scene_type = "office";
  s.room.name = "study";
  s.room.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  s.room.height_m = 2.6;
  SceneObject desk;
  desk.id = "desk-1";
  desk.category = "desk";
  desk.attributes = {"wood"};
  desk.position_m = {2, 2.64, 0};
  desk.size_m = {1.4, 0.7, 0.75};
  s.objects.push_back(desk);
  SceneObject lamp;
  lamp.id = "lamp-1";
  lamp.category = "desk lamp";
  lamp.label = "lamp";
  lamp.model_id = "proc:lamp";
  lamp.position_m = {1.6, 2.8, 0.75};
  lamp.yaw_rad = 0.123456789;
  lamp.size_m = {0.2, 0.2, 0.4};
  lamp.has_front = false;
  lamp.support_parent = "desk-1";
  lamp.support_surface = 0;
  s.objects.push_back(lamp);
  SceneObject picture;
  picture.id = "painting-1";
  picture.category = "painting";
  picture.position_m = {0.02, 1.5, 1.2};
  picture.yaw_rad = 1.5708;
  picture.size_m = {0.8, 0.04, 0.6};
  picture.support_parent = "wall";
  picture.attachment = Side::Back;
  picture.wall_index = 3;
  s.objects.push_back(picture);
  s.camera = Camera{{0.3, 0.3, 1.6}, {2, 1.5, 0.8}, {0, 0, 1}, 60};
  s.provenance.text = "There is a desk with a lamp.";
  s.provenance.seed = 7;
  s.provenance.condition = "full";
  s.warnings = {"nothing could be placed on the lamp"};
  return s;
}

TEST(SceneJson, RoundTripKeepsEveryField) {
  const Scene s = studyScene();
  const std::string text = writeScene(s);
  kb::Result<Scene> back = strict(text, "study.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->id, "study");
  EXPECT_EQ(back->scene_type, "office");
  EXPECT_EQ(back->room.name, "study");
  ASSERT_EQ(back->room.polygon.size(), 4u);
  ASSERT_EQ(back->objects.size(), 3u);
  const SceneObject& lamp = back->objects[1];
  EXPECT_EQ(lamp.label, "lamp");
  EXPECT_EQ(lamp.model_id, "proc:lamp");
  EXPECT_FALSE(lamp.has_front);
  EXPECT_EQ(lamp.support_parent, "desk-1");
  EXPECT_EQ(lamp.support_surface, 0);
  EXPECT_NEAR(lamp.yaw_rad, 0.1235, 1e-9);  // rounded to 1e-4
  const SceneObject& picture = back->objects[2];
  EXPECT_EQ(picture.wall_index, 3);
  EXPECT_EQ(picture.attachment, Side::Back);
  ASSERT_TRUE(back->camera.has_value());
  EXPECT_DOUBLE_EQ(back->camera->position.z, 1.6);
  EXPECT_EQ(back->provenance.seed, 7);
  EXPECT_EQ(back->warnings.size(), 1u);
  EXPECT_EQ(writeScene(*back), text);  // stable: writing again gives the same bytes
}

TEST(SceneJson, WritesKeysInSchemaOrderAndVectorsOnOneLine) {
  const std::string text = writeScene(studyScene());
  EXPECT_LT(text.find("\"format\""), text.find("\"version\""));
  EXPECT_LT(text.find("\"room\""), text.find("\"objects\""));
  EXPECT_NE(text.find("\"position_m\": [2, 2.64, 0]"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"has_front\": true"), std::string::npos);  // defaults left out
}

TEST(SceneJson, RejectsMalformedJsonWithLineAndColumn) {
  kb::Result<Scene> r = strict("{\n  \"format\": \"sceneseer-scene\",\n  oops\n}", "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("a.json:3:"), std::string::npos) << r.error().message;
}

TEST(SceneJson, RejectsAnotherVersion) {
  std::string text = writeScene(studyScene());
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 2");
  kb::Result<Scene> r = strict(text, "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("version"), std::string::npos);
}

TEST(SceneJson, RejectsUnknownFieldNamingObjectAndField) {
  std::string text = writeScene(studyScene());
  text.replace(text.find("\"category\": \"desk\""), 18, "\"category\": \"desk\", \"colour\": 1");
  kb::Result<Scene> r = strict(text, "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("objects[0] \"desk-1\""), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("colour"), std::string::npos);
}

TEST(SceneJson, RejectsNonPositiveSizeMissingParentAndCycles) {
  Scene s = studyScene();
  s.objects[0].size_m.z = 0;
  EXPECT_FALSE(strict(writeScene(s), "a.json").ok());
  s = studyScene();
  s.objects[1].support_parent = "table-9";
  kb::Result<Scene> missing = strict(writeScene(s), "a.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("table-9"), std::string::npos);
  s = studyScene();
  s.objects[0].support_parent = "lamp-1";
  kb::Result<Scene> cycle = strict(writeScene(s), "a.json");
  ASSERT_FALSE(cycle.ok());
  EXPECT_NE(cycle.error().message.find("cycle"), std::string::npos);
}

TEST(SceneJson, RejectsDuplicateAndReservedIds) {
  Scene s = studyScene();
  s.objects[1].id = "desk-1";
  s.objects[1].support_parent = "floor";
  EXPECT_FALSE(strict(writeScene(s), "a.json").ok());
  s = studyScene();
  s.objects[0].id = "floor";
  s.objects[1].support_parent = "floor";
  EXPECT_FALSE(strict(writeScene(s), "a.json").ok());
}

TEST(SceneJson, ReversesClockwisePolygonAndRemapsWalls) {
  Scene s = studyScene();
  s.room.polygon = {{0, 3}, {4, 3}, {4, 0}, {0, 0}};  // clockwise; edge 2 is (4,0)-(0,0)
  s.objects[2].wall_index = 2;
  std::vector<std::string> notes;
  kb::Result<Scene> r = strict(writeScene(s), "a.json", &notes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(notes.size(), 1u);
  const kb::Polygon2& p = r->room.polygon;
  const int e = r->objects[2].wall_index;
  const kb::Vec2 a = p[static_cast<size_t>(e)], b = p[(static_cast<size_t>(e) + 1) % 4];
  // Same wall, now running (0,0) -> (4,0).
  EXPECT_DOUBLE_EQ(a.x, 0);
  EXPECT_DOUBLE_EQ(a.y, 0);
  EXPECT_DOUBLE_EQ(b.x, 4);
  EXPECT_DOUBLE_EQ(b.y, 0);
}

TEST(SceneJson, RejectsSelfCrossingPolygon) {
  Scene s = studyScene();
  s.room.polygon = {{0, 0}, {4, 0}, {0, 3}, {3, 3.5}};
  kb::Result<Scene> r = strict(writeScene(s), "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("edges 1 and 3 cross"), std::string::npos) << r.error().message;
}

TEST(SceneJson, DropsMalformedCameraWithNote) {
  std::string text = writeScene(studyScene());
  text.replace(text.find("\"fov_deg\": 60"), 13, "\"fov_deg\": 0");
  std::vector<std::string> notes;
  kb::Result<Scene> r = strict(text, "a.json", &notes);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->camera.has_value());
  EXPECT_EQ(notes.size(), 1u);
}

TEST(SceneJson, NamesLineColumnAndByteOfAParseError) {
  const std::string text = "{\"format\": \"sceneseer-scene\",\n \"version\": 1,\n \"id\": }";
  const std::string message = sceneError(text);
  EXPECT_NE(message.find("bad.json:3: malformed JSON at column 8 (byte 52)"), std::string::npos)
      << message;
  EXPECT_EQ(message.find("[json.exception"), std::string::npos) << message;
}

TEST(SceneJson, RejectsANumberTooLargeToBeFinite) {
  const std::string text = sceneWith(R"({"id": "desk-1", "category": "desk",
  "position_m": [1e999, 2, 0], "yaw_rad": 0, "size_m": [1, 1, 1], "support": {"parent": "floor"}})");
  const std::string message = sceneError(text);
  EXPECT_NE(message.find("bad.json:5: malformed JSON"), std::string::npos) << message;
  EXPECT_NE(message.find("number overflow"), std::string::npos) << message;
}

TEST(SceneJson, RejectsEmptyTextAndANonObjectTopLevel) {
  EXPECT_NE(sceneError("").find("malformed JSON"), std::string::npos);
  EXPECT_NE(sceneError("[1, 2]").find("the top level must be a JSON object"), std::string::npos);
}

TEST(SceneJson, RejectsAnotherFormatOrVersion) {
  EXPECT_NE(sceneError(R"({"format": "procthor", "version": 1})")
                .find("field 'format' must be \"sceneseer-scene\""),
            std::string::npos);
  EXPECT_NE(sceneError(R"({"version": 1})").find("field 'format'"), std::string::npos);
  EXPECT_NE(sceneError(R"({"format": "sceneseer-scene"})").find("field 'version' is missing"),
            std::string::npos);
  std::string v2 = sceneWith(kDesk);
  v2.replace(v2.find("\"version\": 1"), 12, "\"version\": 2");
  EXPECT_NE(sceneError(v2).find("field 'version' is 2; this reader reads only version 1"),
            std::string::npos);
  std::string v_text = sceneWith(kDesk);
  v_text.replace(v_text.find("\"version\": 1"), 12, "\"version\": \"1\"");
  EXPECT_NE(sceneError(v_text).find("field 'version' is \"1\""), std::string::npos);
}

TEST(SceneJson, RejectsMissingOrMalformedSceneFields) {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"\"id\": \"test-scene\", ", "", "field 'id' is missing"},
      {"\"id\": \"test-scene\"", "\"id\": \"\"", "field 'id' must not be empty"},
      {"\"scene_type\": \"office\",", "", "field 'scene_type' is missing"},
      {"\"scene_type\": \"office\"", "\"scene_type\": 3", "field 'scene_type' must be a string"},
      {"\"height_m\": 2.5", "\"height_m\": 0", "field 'room.height_m' must be > 0"},
      {", \"height_m\": 2.5", "", "field 'room.height_m' is missing"},
      {"[[0, 0], [4, 0], [4, 3], [0, 3]]", "[[0, 0], [4, 0]]", "at least 3 points"},
      {"[[0, 0], [4, 0], [4, 3], [0, 3]]", "[[0, 0], [4, 0], [4, \"3\"], [0, 3]]",
       "field 'room.polygon[2]' element 1 must be a number"},
      {"[[0, 0], [4, 0], [4, 3], [0, 3]]", "[[0, 0], [4, 0], [0, 3], [4, 3]]",
       "field 'room.polygon': edges 1 and 3 cross"},
      {"[[0, 0], [4, 0], [4, 3], [0, 3]]", "[[0, 0], [4, 0], [4, 0], [0, 3]]",
       "points 1 and 2 are the same point"},
      {"[[0, 0], [4, 0], [4, 3], [0, 3]]", "[[0, 0], [1, 0], [2, 0]]", "encloses no area"},
      {"\"room\": {", "\"chamber\": {", "field 'room' is missing"},
  };
  for (const Case& c : cases) {
    std::string text = sceneWith(kDesk);
    const size_t at = text.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    text.replace(at, c.from.size(), c.to);
    const std::string message = sceneError(text);
    EXPECT_NE(message.find(c.message), std::string::npos)
        << "expected '" << c.message << "' in '" << message << "'";
    EXPECT_EQ(message.rfind("bad.json: ", 0), 0u) << message;
  }
  std::string no_objects = sceneWith(kDesk);
  no_objects.replace(no_objects.find("\"objects\""), 9, "\"things\"");
  EXPECT_NE(sceneError(no_objects).find("field 'objects' must be an array"), std::string::npos);
}

TEST(SceneJsonLenient, ReversesAClockwiseRoomWithAnIssue) {
  std::string text = sceneWith(kDesk);
  text.replace(text.find("[[0, 0], [4, 0], [4, 3], [0, 3]]"), 32,
               "[[0, 0], [0, 3], [4, 3], [4, 0]]");
  SceneIssues issues;
  kb::Result<Scene> scene = lenient(text, "cw.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_FALSE(issues[0].skipped);
  EXPECT_NE(issues[0].message.find("clockwise"), std::string::npos);
  EXPECT_DOUBLE_EQ(scene->room.polygon[1].x, 4);  // now counter-clockwise
  EXPECT_DOUBLE_EQ(scene->room.polygon[1].y, 3);
}

TEST(SceneJsonLenient, SkipsEachMalformedObjectNamingItsField) {
  struct Case {
    std::string object, message;
  };
  const std::string pose = R"("position_m": [1, 1, 0], "yaw_rad": 0, "size_m": [0.5, 0.5, 0.5])";
  const std::string floor = R"("support": {"parent": "floor"})";
  const std::vector<Case> cases = {
      {"42", "objects[1]: is not an object"},
      {R"({"category": "chair", )" + pose + ", " + floor + "}",
       "objects[1]: field 'id' is missing"},
      {R"({"id": "", "category": "chair", )" + pose + ", " + floor + "}",
       "objects[1]: field 'id' must not be empty"},
      {R"({"id": "floor", "category": "chair", )" + pose + ", " + floor + "}",
       "objects[1] \"floor\": field 'id' must not be \"floor\""},
      {R"({"id": "desk-1", "category": "chair", )" + pose + ", " + floor + "}",
       "objects[1] \"desk-1\": field 'id': \"desk-1\" is already used by objects[0]"},
      {R"({"id": "c", )" + pose + ", " + floor + "}",
       "objects[1] \"c\": field 'category' is missing"},
      {R"({"id": "c", "category": ["chair"], )" + pose + ", " + floor + "}",
       "field 'category' must be a string"},
      {R"({"id": "c", "category": "chair", "label": 5, )" + pose + ", " + floor + "}",
       "field 'label' must be a string"},
      {R"({"id": "c", "category": "chair", "model_id": 5, )" + pose + ", " + floor + "}",
       "field 'model_id' must be a string or null"},
      {R"({"id": "c", "category": "chair", "attributes": "red", )" + pose + ", " + floor + "}",
       "field 'attributes' must be an array of strings"},
      {R"({"id": "c", "category": "chair", "yaw_rad": 0, "size_m": [1, 1, 1], )" + floor + "}",
       "objects[1] \"c\": field 'position_m' is missing"},
      {R"({"id": "c", "category": "chair", "position_m": [1, 1], "yaw_rad": 0, "size_m": [1, 1, 1], )" +
           floor + "}",
       "field 'position_m' must be an array of 3 numbers"},
      {R"({"id": "c", "category": "chair", "position_m": [1, null, 0], "yaw_rad": 0, "size_m": [1, 1, 1], )" +
           floor + "}",
       "field 'position_m' element 1 must be a number"},
      {R"({"id": "c", "category": "chair", "position_m": [1, 1, 0], "size_m": [1, 1, 1], )" +
           floor + "}",
       "field 'yaw_rad' is missing"},
      {R"({"id": "c", "category": "chair", "position_m": [1, 1, 0], "yaw_rad": "north", "size_m": [1, 1, 1], )" +
           floor + "}",
       "field 'yaw_rad' must be a number"},
      {R"({"id": "c", "category": "chair", "position_m": [1, 1, 0], "yaw_rad": 0, )" + floor + "}",
       "field 'size_m' is missing"},
      {R"({"id": "c", "category": "chair", "position_m": [1, 1, 0], "yaw_rad": 0, "size_m": [1, 0, 1], )" +
           floor + "}",
       "field 'size_m' must be > 0 in every dimension"},
      {R"({"id": "c", "category": "chair", "has_front": "yes", )" + pose + ", " + floor + "}",
       "field 'has_front' must be true or false"},
      {R"({"id": "c", "category": "chair", )" + pose + "}", "field 'support' is missing"},
      {R"({"id": "c", "category": "chair", )" + pose + R"(, "support": "floor"})",
       "field 'support' must be an object"},
      {R"({"id": "c", "category": "chair", )" + pose + R"(, "support": {"surface": 0}})",
       "field 'support.parent' is missing"},
      {R"({"id": "c", "category": "chair", )" + pose + R"(, "support": {"parent": 3}})",
       "field 'support.parent' must be a string"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "desk-1", "surface": -1}})",
       "field 'support.surface' must be >= 0 or null"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "desk-1", "surface": 0.5}})",
       "field 'support.surface' must be an integer >= 0 or null"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "floor", "attachment": "side"}})",
       "field 'support.attachment' must be one of"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "wall", "wall": 4}})",
       "field 'support.wall' must be at most 3"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "floor", "wall": 1}})",
       "field 'support.wall' is only allowed with parent \"wall\""},
      {R"({"id": "c", "category": "chair", )" + pose + R"(, "support": {"parent": "table-9"}})",
       "field 'support.parent': \"table-9\" names no object in this scene"},
  };
  for (const Case& c : cases) {
    SceneIssues issues;
    kb::Result<Scene> scene =
        lenient(sceneWith(std::string(kDesk) + ",\n" + c.object), "scene.json", issues);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_EQ(scene->objects.size(), 1u) << c.object;  // the desk is kept
    EXPECT_EQ(scene->objects[0].category, "desk");
    ASSERT_FALSE(issues.empty()) << c.object;
    EXPECT_TRUE(anyIssueContains(issues, c.message)) << "expected '" << c.message << "' in:\n"
                                                     << allIssues(issues);
    EXPECT_TRUE(issues.back().skipped) << allIssues(issues);
    EXPECT_EQ(issues.back().line, 6) << allIssues(issues);  // the line the object starts on
  }
}

TEST(SceneJsonLenient, WarnsAboutUnknownFieldsAndKeepsTheObject) {
  const std::string text = sceneWith(
      R"({"id": "c", "category": "chair", "colour": "red", "position_m": [1, 1, 0], "yaw_rad": 0,
  "size_m": [0.5, 0.5, 0.9], "support": {"parent": "floor", "surface": 1, "attachement": "bottom"}})",
      R"( "author": "me", "camera": {"position": [1, 1, 1]},)");
  SceneIssues issues;
  kb::Result<Scene> scene = lenient(text, "scene.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->objects.size(), 1u);
  EXPECT_TRUE(anyIssueContains(issues, "objects[0] \"c\": unknown field 'colour' ignored"));
  EXPECT_TRUE(anyIssueContains(issues, "unknown field 'support.attachement' ignored"));
  EXPECT_TRUE(anyIssueContains(issues, "field 'support.surface' ignored"));
  EXPECT_TRUE(anyIssueContains(issues, "unknown field 'author' ignored"));
  EXPECT_TRUE(anyIssueContains(issues, "camera: field 'camera.target' is missing; camera ignored"));
  for (const SceneIssue& issue : issues) EXPECT_FALSE(issue.skipped) << issue.message;
}

TEST(SceneJsonStrict, RefusesTheSceneForEachProblemLenientSkipsOrIgnores) {
  const std::string pose = R"("position_m": [1, 1, 0], "yaw_rad": 0, "size_m": [0.5, 0.5, 0.5])";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"id": "c", "category": "chair", )" + pose + R"(, "support": {"parent": "table-9"}})",
       "scene.json:6: objects[1] \"c\": field 'support.parent': \"table-9\" names no object"},
      {R"({"id": "c", "category": "chair", "colour": "red", )" + pose +
           R"(, "support": {"parent": "floor"}})",
       "scene.json:6: objects[1] \"c\": unknown field 'colour'; the scene format has no such "
       "field"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "floor", "attachement": "top"}})",
       "unknown field 'support.attachement'"},
      {R"({"id": "c", "category": "chair", "tint": {"color": "red"}, )" + pose +
           R"(, "support": {"parent": "floor"}})",
       "unknown field 'tint.color'"},
      {R"({"id": "c", "category": "chair", )" + pose +
           R"(, "support": {"parent": "wall", "wall": 9}})",
       "field 'support.wall' must be at most 3"},
  };
  for (const auto& [object, message] : cases) {
    const std::string text = sceneWith(std::string(kDesk) + ",\n" + object);
    kb::Result<Scene> scene = strict(text, "scene.json");
    ASSERT_FALSE(scene.ok()) << object;
    EXPECT_NE(scene.error().message.find(message), std::string::npos)
        << "expected '" << message << "' in '" << scene.error().message << "'";
    SceneIssues issues;
    EXPECT_TRUE(lenient(text, "scene.json", issues).ok()) << object;  // the desk is kept
  }
  for (const std::string& extra :
       {std::string(R"( "author": "me",)"), std::string(R"( "provenance": 3,)"),
        std::string(R"( "warnings": [1],)"),
        std::string(R"( "camera": {"position": [0, 0, 1], "target": [1, 1, 1], "zoom": 2},)")}) {
    kb::Result<Scene> scene = strict(sceneWith(kDesk, extra), "scene.json");
    EXPECT_FALSE(scene.ok()) << extra;
  }
}

TEST(SceneJsonLenient, SkipsObjectsOnASupportCycle) {
  const std::string text = sceneWith(std::string(kDesk) + R"(,
{"id": "a", "category": "book", "position_m": [1, 1, 0.8], "yaw_rad": 0, "size_m": [0.2, 0.3, 0.05],
  "support": {"parent": "b"}},
{"id": "b", "category": "book", "position_m": [1, 1, 0.85], "yaw_rad": 0, "size_m": [0.2, 0.3, 0.05],
  "support": {"parent": "a"}},
{"id": "self", "category": "box", "position_m": [1, 2, 0], "yaw_rad": 0, "size_m": [0.3, 0.3, 0.3],
  "support": {"parent": "self"}},
{"id": "on-a", "category": "mug", "position_m": [1, 1, 0.9], "yaw_rad": 0, "size_m": [0.1, 0.1, 0.1],
  "support": {"parent": "a"}})");
  SceneIssues issues;
  kb::Result<Scene> scene = lenient(text, "scene.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->objects.size(), 1u) << allIssues(issues);
  EXPECT_TRUE(anyIssueContains(issues,
                               "scene.json:6: objects[1] \"a\": field 'support.parent': "
                               "support cycle \"a\" -> \"b\" -> \"a\""))
      << allIssues(issues);
  EXPECT_TRUE(anyIssueContains(issues, "objects[2] \"b\": field 'support.parent': support cycle"));
  EXPECT_TRUE(anyIssueContains(issues,
                               "objects[3] \"self\": field 'support.parent': support cycle "
                               "\"self\" -> \"self\""));
  EXPECT_TRUE(
      anyIssueContains(issues, "objects[4] \"on-a\": field 'support.parent': \"a\" was skipped"));
  EXPECT_EQ(issues.size(), 4u) << allIssues(issues);
}

TEST(SceneJsonLenient, SkipsChildrenOfSkippedParents) {
  const std::string text =
      sceneWith(R"({"id": "table-1", "category": "table", "position_m": [1, 1, 0],
  "yaw_rad": 0, "size_m": [1, 0, 0.7], "support": {"parent": "floor"}},
{"id": "plate-1", "category": "plate", "position_m": [1, 1, 0.7], "yaw_rad": 0,
  "size_m": [0.25, 0.25, 0.02], "support": {"parent": "table-1"}},
{"id": "cake-1", "category": "cake", "position_m": [1, 1, 0.72], "yaw_rad": 0,
  "size_m": [0.2, 0.2, 0.1], "support": {"parent": "plate-1"}},
)" + std::string(kDesk) +
                R"(,
{"id": "mug-1", "category": "mug", "position_m": [2, 2.6, 0.75], "yaw_rad": 0,
  "size_m": [0.1, 0.1, 0.1], "support": {"parent": "desk-1", "surface": 0}})");
  SceneIssues issues;
  kb::Result<Scene> scene = lenient(text, "scene.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->objects.size(), 2u) << allIssues(issues);
  EXPECT_EQ(scene->objects[0].category, "desk");
  EXPECT_EQ(scene->objects[1].category, "mug");
  EXPECT_EQ(scene->objects[1].support_parent, "desk-1");
  EXPECT_TRUE(anyIssueContains(issues, "objects[0] \"table-1\": field 'size_m' must be > 0"));
  EXPECT_TRUE(anyIssueContains(
      issues, "objects[1] \"plate-1\": field 'support.parent': \"table-1\" was skipped"));
  EXPECT_TRUE(anyIssueContains(
      issues, "objects[2] \"cake-1\": field 'support.parent': \"plate-1\" was skipped"));
}

}  // namespace
}  // namespace kb
