// Tests of the model sources (folder, zip) and the OBJ loader on top of them: MTL colours,
// textures and their mean colour, warnings for missing MTL/texture files, rejection of
// broken OBJ files and corrupt zips, and a pass over the real Sweet Home 3D catalogs.
#include "kbuild/obj_loader.h"

#include <gtest/gtest.h>
#include <zip.h>

#include <filesystem>
#include <thread>

#include "kbuild/canonical_frame.h"
#include "kbuild/folder_source.h"
#include "kbuild/io_test_support.h"
#include "kbuild/properties.h"
#include "kb/texture.h"
#include "kbuild/zip_archive.h"

namespace kbuild {
namespace {

using io_test::TempDir;

const char* kQuadObj =
    "mtllib quad.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "usemtl red\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n";

bool contains(const std::vector<std::string>& messages, const std::string& fragment) {
  for (const std::string& m : messages) {
    if (m.find(fragment) != std::string::npos) return true;
  }
  return false;
}

TEST(SourcePath, NormalisesSlashesDotsAndBackslashes) {
  EXPECT_EQ(normaliseSourcePath("/scopia/bed1/bed1.obj"), "scopia/bed1/bed1.obj");
  EXPECT_EQ(normaliseSourcePath("a/b/../c//./d.mtl"), "a/c/d.mtl");
  EXPECT_EQ(normaliseSourcePath("textures\\wood.jpg"), "textures/wood.jpg");
  EXPECT_FALSE(normaliseSourcePath("../outside.obj").has_value());
  EXPECT_FALSE(normaliseSourcePath("/").has_value());
  EXPECT_EQ(parentFolder("a/b/c.obj"), "a/b");
  EXPECT_EQ(parentFolder("c.obj"), "");
}

TEST(FolderSource, ReadsFilesAndRefusesPathsOutsideTheRoot) {
  TempDir dir;
  dir.write("inner/a.txt", "hello");
  FolderSource source(dir.file("inner"));
  EXPECT_TRUE(source.exists("a.txt"));
  EXPECT_TRUE(source.exists("/x/../a.txt"));
  auto bytes = source.read("a.txt");
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(std::string(bytes->begin(), bytes->end()), "hello");
  dir.write("secret.txt", "no");
  EXPECT_FALSE(source.exists("../secret.txt"));
  auto outside = source.read("../secret.txt");
  ASSERT_FALSE(outside.ok());
  EXPECT_NE(outside.error().message.find("outside"), std::string::npos);
  auto missing = source.read("b.txt");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("b.txt"), std::string::npos);
}

TEST(ObjLoader, LoadsQuadAsTwoTrianglesWithMtlColourAndOpacity) {
  TempDir dir;
  dir.write("quad.obj", kQuadObj);
  dir.write("quad.mtl", "newmtl red\nKd 0.9 0.1 0.2\nd 0.5\n");
  std::vector<std::string> warnings;
  auto mesh = loadObj(FolderSource(dir.path()), "quad.obj", &warnings);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_TRUE(warnings.empty()) << warnings[0];
  EXPECT_EQ(mesh->triangleCount(), 2u);
  EXPECT_EQ(mesh->vertexCount(), 4u);
  ASSERT_EQ(mesh->normals.size(), mesh->positions.size());
  ASSERT_EQ(mesh->uvs.size(), 2 * mesh->vertexCount());
  ASSERT_EQ(mesh->materials.size(), 1u);
  EXPECT_EQ(mesh->materials[0].name, "red");
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[0], 0.9f);
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[1], 0.1f);
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[2], 0.2f);
  EXPECT_FLOAT_EQ(mesh->materials[0].opacity, 0.5f);
  EXPECT_EQ(mesh->triangle_material, (std::vector<uint32_t>{0, 0}));
  // UVs flipped to the glTF convention: OBJ vt (0, 0) is the image's bottom-left.
  for (size_t i = 0; i < mesh->vertexCount(); ++i) {
    const kb::Vec3 p = mesh->vertex(i);
    EXPECT_FLOAT_EQ(mesh->uvs[2 * i], static_cast<float>(p.x));
    EXPECT_FLOAT_EQ(mesh->uvs[2 * i + 1], static_cast<float>(1 - p.y));
  }
}

TEST(ObjLoader, SplitsVerticesThatDifferInNormalAndSharesTheRest) {
  TempDir dir;
  dir.write("cube.obj",
            "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 1 0 0\nvn 0 1 0\nvn -1 0 0\n"
            "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
            "f 2//4 3//4 7//4 6//4\nf 3//5 4//5 8//5 7//5\nf 4//6 1//6 5//6 8//6\n");
  auto mesh = loadObj(FolderSource(dir.path()), "cube.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->triangleCount(), 12u);
  EXPECT_EQ(mesh->vertexCount(), 24u);
  EXPECT_TRUE(mesh->uvs.empty());
  ASSERT_EQ(mesh->materials.size(), 1u);
  EXPECT_EQ(mesh->materials[0].name, "default");
}

TEST(ObjLoader, GivesCornersWithoutNormalTheirFaceNormal) {
  TempDir dir;
  dir.write("mixed.obj",
            "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 -1\n"
            "f 1//1 3//1 2//1\nf 1 2 4\n");
  auto mesh = loadObj(FolderSource(dir.path()), "mixed.obj");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->normals.size(), mesh->positions.size());
  // Second face (0,0,0) (1,0,0) (0,0,1) faces -Y.
  const uint32_t corner = mesh->indices[3];
  EXPECT_FLOAT_EQ(mesh->normals[3 * corner + 1], -1.0f);
}

TEST(ObjLoader, WarnsAboutMissingTextureAndKeepsTheColour) {
  TempDir dir;
  dir.write("quad.obj", kQuadObj);
  dir.write("quad.mtl", "newmtl red\nKd 0.9 0.1 0.2\nmap_Kd C:\\Users\\someone\\wood.jpg\n");
  std::vector<std::string> warnings;
  auto mesh = loadObj(FolderSource(dir.path()), "quad.obj", &warnings);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("wood.jpg"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("not found"), std::string::npos);
  EXPECT_TRUE(mesh->materials[0].texture_bytes.empty());
  EXPECT_FALSE(mesh->materials[0].has_texture_mean);
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[0], 0.9f);
}

TEST(ObjLoader, ReadsTextureByBaseNameAndComputesItsMeanColour) {
  TempDir dir;
  dir.write("m/quad.obj", kQuadObj);
  dir.write("m/quad.mtl", "newmtl red\nKd 1 1 1\nmap_Kd /home/author/textures/stripes.png\n");
  dir.write("m/stripes.png", io_test::kRedBluePng);
  std::vector<std::string> warnings;
  auto mesh = loadObj(FolderSource(dir.path()), "/m/quad.obj", &warnings);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_TRUE(warnings.empty());
  const kb::Material& material = mesh->materials[0];
  EXPECT_EQ(material.texture_bytes, io_test::kRedBluePng);
  EXPECT_EQ(material.texture_mime, "image/png");
  EXPECT_EQ(material.texture_name, "m/stripes.png");
  ASSERT_TRUE(material.has_texture_mean);
  EXPECT_NEAR(material.texture_mean[0], 0.5f, 0.01f);
  EXPECT_NEAR(material.texture_mean[1], 0.0f, 0.01f);
  EXPECT_NEAR(material.texture_mean[2], 0.5f, 0.01f);
}

TEST(ObjLoader, WarnsAboutMissingMtlAndUsesDefaultColours) {
  TempDir dir;
  dir.write("quad.obj", kQuadObj);
  std::vector<std::string> warnings;
  auto mesh = loadObj(FolderSource(dir.path()), "quad.obj", &warnings);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_TRUE(contains(warnings, "material library 'quad.mtl' not found"));
  ASSERT_EQ(mesh->materials.size(), 1u);
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[0], 0.8f);
}

TEST(ObjLoader, RejectsMissingObjNamingIt) {
  TempDir dir;
  auto mesh = loadObj(FolderSource(dir.path()), "nothing/here.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("nothing/here.obj"), std::string::npos);
}

TEST(ObjLoader, RejectsFileWithoutFaces) {
  TempDir dir;
  dir.write("garbage.obj", std::string("\x01\x02 this is not an OBJ\n\xff\xfe\n"));
  auto mesh = loadObj(FolderSource(dir.path()), "garbage.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("no faces"), std::string::npos) << mesh.error().message;
}

TEST(ObjLoader, RejectsFaceThatDoesNotParse) {
  TempDir dir;
  dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  auto mesh = loadObj(FolderSource(dir.path()), "zero.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("zero.obj"), std::string::npos);
}

TEST(ObjLoader, RejectsFaceReferringToMissingVertex) {
  TempDir dir;
  dir.write("short.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  auto mesh = loadObj(FolderSource(dir.path()), "short.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("vertex 7"), std::string::npos) << mesh.error().message;
}

TEST(ObjLoader, RejectsAnIndexTooLargeForAnIntNamingItsLineAndTheFile) {
  TempDir dir;
  dir.write("huge.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n");
  auto mesh = loadObj(FolderSource(dir.path()), "huge.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("99999999999"), std::string::npos) << mesh.error().message;
  EXPECT_NE(mesh.error().message.find("line 4"), std::string::npos) << mesh.error().message;
  EXPECT_NE(mesh.error().message.find("huge.obj"), std::string::npos) << mesh.error().message;
  EXPECT_EQ(mesh.error().message.find("''"), std::string::npos) << "an empty name: " << mesh.error().message;
}

TEST(ObjLoader, RejectsAMaterialNameThatIsNotUtf8NamingTheByte) {
  TempDir dir;
  dir.write("latin.obj", std::string("mtllib latin.mtl\nusemtl caf\xe9\n") + kQuadObj);
  dir.write("latin.mtl", "newmtl caf\xe9\nKd 0.9 0.1 0.2\n");
  auto mesh = loadObj(FolderSource(dir.path()), "latin.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("material name"), std::string::npos) << mesh.error().message;
  EXPECT_NE(mesh.error().message.find("byte 4 (0xE9)"), std::string::npos) << mesh.error().message;
  EXPECT_NE(mesh.error().message.find("latin.obj"), std::string::npos) << mesh.error().message;
}

TEST(ObjLoader, RejectsAnObjectNameThatIsNotUtf8) {
  TempDir dir;
  dir.write("named.obj", std::string("o chaise\xff\n") + kQuadObj);
  auto mesh = loadObj(FolderSource(dir.path()), "named.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("object name"), std::string::npos) << mesh.error().message;
}

TEST(ObjLoader, RejectsMeshWhoseVerticesCoincide) {
  TempDir dir;
  dir.write("point.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n");
  auto mesh = loadObj(FolderSource(dir.path()), "point.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("one point"), std::string::npos);
}

TEST(ObjLoader, RejectsNonFiniteCoordinates) {
  TempDir dir;
  dir.write("inf.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n");
  auto mesh = loadObj(FolderSource(dir.path()), "inf.obj");
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find("non-finite"), std::string::npos) << mesh.error().message;
}

TEST(TextureColour, WeightsTheMeanByAlpha) {
  auto mean = kb::meanTextureColour(io_test::kRedAndClearGreenPng);
  ASSERT_TRUE(mean.has_value());
  EXPECT_NEAR((*mean)[0], 1.0f, 1e-3f);
  EXPECT_NEAR((*mean)[1], 0.0f, 1e-3f);
  EXPECT_FALSE(kb::meanTextureColour({1, 2, 3, 4}).has_value());
  EXPECT_EQ(kb::textureMimeType(io_test::kRedBluePng), "image/png");
  EXPECT_EQ(kb::textureMimeType({0xFF, 0xD8, 0xFF, 0xE0}), "image/jpeg");
  EXPECT_EQ(kb::textureMimeType({'B', 'M', 0, 0}), "");
}

TEST(ZipArchive, ReportsCorruptZipNamingTheFile) {
  TempDir dir;
  const std::string path =
      dir.write("broken.sh3f", "PK\x03\x04 definitely not a zip archive at all");
  auto archive = ZipArchive::open(path);
  ASSERT_FALSE(archive.ok());
  EXPECT_NE(archive.error().message.find(path), std::string::npos) << archive.error().message;
}

TEST(ZipArchive, ReportsMissingZipNamingTheFile) {
  auto archive = ZipArchive::open("/nonexistent/catalog.sh3f");
  ASSERT_FALSE(archive.ok());
  EXPECT_NE(archive.error().message.find("/nonexistent/catalog.sh3f"), std::string::npos);
}

/// Writes a zip with the given members through libzip.
void makeZip(const std::string& path,
             const std::vector<std::pair<std::string, std::string>>& members) {
  int error = 0;
  zip_t* zip = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
  ASSERT_NE(zip, nullptr);
  for (const auto& [name, bytes] : members) {
    zip_source_t* source = zip_source_buffer(zip, bytes.data(), bytes.size(), 0);
    ASSERT_NE(source, nullptr);
    ASSERT_GE(zip_file_add(zip, name.c_str(), source, ZIP_FL_OVERWRITE), 0);
  }
  ASSERT_EQ(zip_close(zip), 0);
}

TEST(ZipArchive, LoadsObjWithMtlAndTextureFromAZip) {
  TempDir dir;
  const std::string png(io_test::kRedBluePng.begin(), io_test::kRedBluePng.end());
  const std::string path = dir.file("catalog.sh3f");
  makeZip(path, {{"test/", ""},
                 {"test/quad/quad.obj", kQuadObj},
                 {"test/quad/quad.mtl", "newmtl red\nKd 0.2 0.4 0.6\nmap_Kd ../shared/tex.png\n"},
                 {"test/shared/tex.png", png}});
  auto archive = ZipArchive::open(path);
  ASSERT_TRUE(archive.ok()) << archive.error().message;
  EXPECT_EQ((*archive)->describe(), path);
  EXPECT_EQ((*archive)->entries().size(), 4u);
  EXPECT_TRUE((*archive)->exists("/test/quad/quad.obj"));
  EXPECT_FALSE((*archive)->exists("test/"));
  EXPECT_NE((*archive)->crc("test/quad/quad.obj"), 0u);
  EXPECT_EQ((*archive)->crc("missing"), 0u);

  std::vector<std::string> warnings;
  auto mesh = loadObj(**archive, "/test/quad/quad.obj", &warnings);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(mesh->triangleCount(), 2u);
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[1], 0.4f);
  EXPECT_EQ(mesh->materials[0].texture_bytes, io_test::kRedBluePng);

  auto missing = (*archive)->read("test/quad/none.obj");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find(path), std::string::npos);
}

TEST(ZipArchive, ReadsFromTwoThreadsAtOnce) {
  TempDir dir;
  std::string big(1 << 20, 'x');
  for (size_t i = 0; i < big.size(); i += 7) big[i] = static_cast<char>('a' + i % 26);
  const std::string path = dir.file("two.zip");
  makeZip(path, {{"a.bin", big}, {"b.bin", big + "tail"}});
  auto archive = ZipArchive::open(path);
  ASSERT_TRUE(archive.ok());
  std::atomic<int> good{0};
  auto reader = [&](const std::string& name, size_t size) {
    for (int round = 0; round < 20; ++round) {
      auto bytes = (*archive)->read(name);
      if (bytes.ok() && bytes->size() == size) ++good;
    }
  };
  std::thread first(reader, "a.bin", big.size());
  std::thread second(reader, "b.bin", big.size() + 4);
  first.join();
  second.join();
  EXPECT_EQ(good.load(), 40);
}

TEST(Sh3fCatalogs, EveryInstalledCatalogParsesAndSampleModelsLoad) {
  const std::string folder = "/usr/share/sweethome3d/furniture";
  std::error_code error;
  if (!std::filesystem::is_directory(folder, error)) {
    GTEST_SKIP() << "SKIPPED: no Sweet Home 3D catalogs in " << folder
                 << " (Debian package sweethome3d-furniture)";
  }
  int catalogs = 0;
  size_t total_entries = 0;
  for (const auto& file : std::filesystem::directory_iterator(folder)) {
    if (file.path().extension() != ".sh3f") continue;
    ++catalogs;
    auto archive = ZipArchive::open(file.path().string());
    ASSERT_TRUE(archive.ok()) << archive.error().message;
    auto bytes = (*archive)->read("PluginFurnitureCatalog.properties");
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    ImportIssues issues;
    auto entries = parseCatalogProperties(
        std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()),
        file.path().string(), issues);
    ASSERT_TRUE(entries.ok()) << entries.error().message;
    // Known quirk: Scopia 1.8 has a line "dropOnTopElevation#-1" with no value; such lines give
    // an issue but must not cost an entry.
    for (const ImportIssue& issue : issues) {
      EXPECT_FALSE(issue.skipped) << issue.file << ":" << issue.line << ": " << issue.message;
      EXPECT_GT(issue.line, 0);
    }
    EXPECT_LE(issues.size(), 3u);
    ASSERT_FALSE(entries->empty());
    total_entries += entries->size();
    // Every entry's model is in the archive; the first, middle and last load and canonicalise.
    for (const CatalogEntry& entry : *entries) {
      EXPECT_TRUE((*archive)->exists(entry.model_entry)) << entry.id << ": " << entry.model_entry;
      EXPECT_GT(entry.width_m, 0);
    }
    for (size_t pick : {size_t{0}, entries->size() / 2, entries->size() - 1}) {
      const CatalogEntry& entry = (*entries)[pick];
      auto mesh = loadObj(**archive, entry.model_entry);
      ASSERT_TRUE(mesh.ok()) << mesh.error().message;
      EXPECT_GT(mesh->triangleCount(), 0u);
      ASSERT_TRUE(canonicalise(*mesh, entry).ok()) << entry.id;
      const kb::Box3 box = mesh->bounds();
      EXPECT_NEAR(box.size().x, entry.width_m, 1e-4 + 1e-5 * entry.width_m) << entry.id;
      EXPECT_NEAR(box.size().y, entry.depth_m, 1e-4 + 1e-5 * entry.depth_m) << entry.id;
      EXPECT_NEAR(box.size().z, entry.height_m, 1e-4 + 1e-5 * entry.height_m) << entry.id;
      EXPECT_NEAR(box.min.z, 0, 1e-5) << entry.id;
    }
  }
  if (catalogs == 0) GTEST_SKIP() << "SKIPPED: no .sh3f files in " << folder;
  EXPECT_GT(total_entries, 100u);
}

}  // namespace
}  // namespace kbuild
