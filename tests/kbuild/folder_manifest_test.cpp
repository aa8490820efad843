// Tests of the models.json reader for user model folders: fields and defaults, entry lines,
// the issues for bad entries (index and field named), the errors for a bad manifest, and a
// folder model loaded and placed end to end.
#include "kbuild/folder_manifest.h"

#include <gtest/gtest.h>

#include "kbuild/canonical_frame.h"
#include "kbuild/folder_source.h"
#include "kbuild/io_test_support.h"
#include "kbuild/obj_loader.h"

namespace kbuild {
namespace {

using io_test::TempDir;

const char* kTriangleObj = "v 0 0 0\nv 2 0 0\nv 0 0 1\nv 0 3 0\nf 1 2 3\nf 1 3 4\n";

TEST(FolderManifest, ReadsEntriesWithFieldsAndDefaults) {
  TempDir dir;
  dir.write("lamp.obj", kTriangleObj);
  dir.write("sub/chair.glb", "not checked here");
  dir.write("models.json", R"({
  "models": [
    {"id": "my-lamp", "file": "lamp.obj", "name": "Red lamp", "category": "lamp",
     "tags": ["desk", "red"], "size_m": [0.2, 0.3, 0.5], "elevation_m": 0.75,
     "creator": "me", "license": "CC0"},
    {
      "id": "chair",
      "file": "./sub/chair.glb", "up": "z"
    }
  ]
})");
  ImportIssues issues;
  auto entries = readFolderManifest(dir.path(), issues);
  ASSERT_TRUE(entries.ok()) << entries.error().message;
  EXPECT_TRUE(issues.empty()) << issues[0].message;
  ASSERT_EQ(entries->size(), 2u);
  const CatalogEntry& lamp = (*entries)[0];
  EXPECT_EQ(lamp.id, "my-lamp");
  EXPECT_EQ(lamp.name, "Red lamp");
  EXPECT_EQ(lamp.category, "lamp");
  EXPECT_EQ(lamp.tags, (std::vector<std::string>{"desk", "red"}));
  EXPECT_DOUBLE_EQ(lamp.width_m, 0.2);
  EXPECT_DOUBLE_EQ(lamp.depth_m, 0.3);
  EXPECT_DOUBLE_EQ(lamp.height_m, 0.5);
  EXPECT_DOUBLE_EQ(lamp.elevation_m, 0.75);
  EXPECT_EQ(lamp.creator, "me");
  EXPECT_EQ(lamp.license, "CC0");
  EXPECT_EQ(lamp.up_axis, "y");
  EXPECT_EQ(lamp.front_axis, "+z");
  EXPECT_EQ(lamp.source, kb::ModelSource::Folder);
  EXPECT_EQ(lamp.source_path, dir.path());
  EXPECT_EQ(lamp.model_entry, "lamp.obj");
  EXPECT_EQ(lamp.line, 3);
  const CatalogEntry& chair = (*entries)[1];
  EXPECT_EQ(chair.name, "chair");  // Defaults to the id.
  EXPECT_EQ(chair.model_entry, "sub/chair.glb");
  EXPECT_EQ(chair.up_axis, "z");
  EXPECT_EQ(chair.front_axis, "-y");
  EXPECT_DOUBLE_EQ(chair.width_m, 0);
  EXPECT_EQ(chair.line, 7);
}

TEST(FolderManifest, ReportsMalformedJsonWithLineAndColumn) {
  TempDir dir;
  dir.write("models.json", "{\n  \"models\": [\n    {\"id\": \"a\",, }\n  ]\n}\n");
  ImportIssues issues;
  auto entries = readFolderManifest(dir.path(), issues);
  ASSERT_FALSE(entries.ok());
  const std::string& message = entries.error().message;
  EXPECT_NE(message.find(dir.file("models.json") + ":3:"), std::string::npos) << message;
  EXPECT_NE(message.find("malformed JSON"), std::string::npos);
}

// Found by the manifest fuzzer: a number too large for a double is nlohmann's out_of_range, not a
// parse_error, and escaped the reader.
TEST(FolderManifest, ReportsANumberTooLargeAsMalformedNamingTheFile) {
  TempDir dir;
  dir.write("models.json", "{\"models\": [{\"id\": \"a\", \"width_m\": 1e400}]}\n");
  ImportIssues issues;
  auto entries = readFolderManifest(dir.path(), issues);
  ASSERT_FALSE(entries.ok());
  const std::string& message = entries.error().message;
  EXPECT_NE(message.find(dir.file("models.json")), std::string::npos) << message;
  EXPECT_NE(message.find("malformed JSON"), std::string::npos) << message;
}

TEST(FolderManifest, FailsWithoutManifestOrModelsArray) {
  TempDir dir;
  ImportIssues issues;
  auto missing = readFolderManifest(dir.path(), issues);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("models.json"), std::string::npos);
  dir.write("models.json", R"({"model": []})");
  auto wrong = readFolderManifest(dir.path(), issues);
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().message.find("\"models\" array"), std::string::npos);
}

TEST(FolderManifest, SkipsBadEntriesNamingIndexAndField) {
  TempDir dir;
  dir.write("a.obj", kTriangleObj);
  dir.write("models.json", R"({"models": [
    {"id": "good", "file": "a.obj"},
    {"id": "bad-size", "file": "a.obj", "size_m": [1, 0, 2]},
    {"file": "a.obj"},
    {"id": "missing-file", "file": "gone.obj"},
    {"id": "wrong-type", "file": "a.fbx"},
    {"id": "good", "file": "a.obj"},
    {"id": "axes", "file": "a.obj", "up": "y", "front": "-y"},
    {"id": "tags", "file": "a.obj", "tags": "desk"},
    42
  ]})");
  ImportIssues issues;
  auto entries = readFolderManifest(dir.path(), issues);
  ASSERT_TRUE(entries.ok()) << entries.error().message;
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_EQ((*entries)[0].id, "good");
  ASSERT_EQ(issues.size(), 8u);
  auto expectIssue = [&](size_t i, const std::string& entry, const std::string& fragment) {
    EXPECT_EQ(issues[i].entry, entry);
    EXPECT_NE(issues[i].message.find(fragment), std::string::npos) << issues[i].message;
    EXPECT_TRUE(issues[i].skipped);
    EXPECT_EQ(issues[i].file, dir.file("models.json"));
    EXPECT_EQ(issues[i].line, static_cast<int>(i) + 3);  // Entry 1 is on line 3.
  };
  expectIssue(0, "models[1] \"bad-size\"", "entry 1: field 'size_m'");
  expectIssue(1, "models[2]", "entry 2: field 'id' is missing");
  expectIssue(2, "models[3] \"missing-file\"", "\"gone.obj\" not found");
  expectIssue(3, "models[4] \"wrong-type\"", ".obj, .gltf or .glb");
  expectIssue(4, "models[5] \"good\"", "used by an earlier entry");
  expectIssue(5, "models[6] \"axes\"", "perpendicular");
  expectIssue(6, "models[7] \"tags\"", "field 'tags'");
  expectIssue(7, "models[8]", "not an object");
}

TEST(FolderManifest, ReportsUnknownFieldWithoutSkipping) {
  TempDir dir;
  dir.write("a.obj", kTriangleObj);
  dir.write("models.json",
            "{\"models\": [{\"id\": \"a\", \"file\": \"a.obj\", \"szie_m\": [1, 1, 1]}]}");
  ImportIssues issues;
  auto entries = readFolderManifest(dir.path(), issues);
  ASSERT_TRUE(entries.ok());
  EXPECT_EQ(entries->size(), 1u);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_FALSE(issues[0].skipped);
  EXPECT_NE(issues[0].message.find("szie_m"), std::string::npos);
}

TEST(FolderManifest, EntryLoadsAndIsPlacedWithItsAxes) {
  TempDir dir;
  dir.write("models/a.obj", kTriangleObj);  // Extents: x 2, y 3, z 1.
  dir.write("models/models.json",
            R"({"models": [{"id": "a", "file": "a.obj", "up": "z", "front": "-y"}]})");
  ImportIssues issues;
  auto entries = readFolderManifest(dir.file("models"), issues);
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 1u);
  const CatalogEntry& entry = (*entries)[0];
  auto mesh = loadObj(FolderSource(entry.source_path), entry.model_entry);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_TRUE(canonicalise(*mesh, entry).ok());
  const kb::Vec3 size = mesh->bounds().size();
  EXPECT_NEAR(size.x, 2, 1e-6);  // Already in our axes: kept, units read as metres.
  EXPECT_NEAR(size.y, 3, 1e-6);
  EXPECT_NEAR(size.z, 1, 1e-6);
}

}  // namespace
}  // namespace kbuild
