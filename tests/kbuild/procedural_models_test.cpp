// The procedural models: valid, closed, canonical, sized like the real thing, and coloured.
#include "kbuild/procedural_models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace kbuild {
namespace {

const std::vector<ProceduralModel>& models() {
  static const std::vector<ProceduralModel> all = proceduralModels();
  return all;
}

const ProceduralModel* byId(const std::string& id) {
  for (const ProceduralModel& m : models()) {
    if (m.entry.id == id) return &m;
  }
  return nullptr;
}

using Key = std::tuple<long, long, long>;
Key key(const kb::Mesh& mesh, uint32_t index) {
  auto q = [](float v) { return std::lround(v * 1e5); };
  return {q(mesh.positions[3 * index]), q(mesh.positions[3 * index + 1]),
          q(mesh.positions[3 * index + 2])};
}

TEST(ProceduralModels, CoverTheCategoriesTheCatalogsLack) {
  std::set<std::string> categories;
  for (const ProceduralModel& m : models()) categories.insert(m.category);
  for (const char* category :
       {"monitor", "computer mouse", "keyboard", "book", "painting", "mirror", "pillow", "sandwich",
        "bowl", "computer tower", "floor lamp", "dishwasher", "mouse pad"}) {
    EXPECT_TRUE(categories.count(category)) << category;
  }
  int books = 0;
  for (const ProceduralModel& m : models()) books += m.category == "book";
  EXPECT_GE(books, 3);
}

TEST(ProceduralModels, EntriesCarryProvenanceAndUniqueIds) {
  std::set<std::string> ids;
  for (const ProceduralModel& m : models()) {
    const CatalogEntry& e = m.entry;
    EXPECT_TRUE(ids.insert(e.id).second) << e.id;
    EXPECT_EQ(e.id.rfind("proc:", 0), 0u) << e.id;
    EXPECT_EQ(e.source, kb::ModelSource::Procedural);
    EXPECT_EQ(e.creator, "sceneseer project");
    EXPECT_EQ(e.license, "CC0-1.0");
    EXPECT_FALSE(e.name.empty());
    EXPECT_EQ(e.up_axis, "z");
    EXPECT_EQ(e.front_axis, "-y");
  }
  EXPECT_NE(byId("proc:book-red"), nullptr);
}

TEST(ProceduralModels, MeshesAreWellFormedAndFlatShaded) {
  for (const ProceduralModel& m : models()) {
    const kb::Mesh& mesh = m.mesh;
    SCOPED_TRACE(m.entry.id);
    ASSERT_GT(mesh.triangleCount(), 0u);
    ASSERT_EQ(mesh.indices.size() % 3, 0u);
    ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
    ASSERT_EQ(mesh.triangle_material.size(), mesh.triangleCount());
    for (uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertexCount());
    for (uint32_t material : mesh.triangle_material) ASSERT_LT(material, mesh.materials.size());
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
      kb::Vec3 a = mesh.vertex(mesh.indices[3 * t]), b = mesh.vertex(mesh.indices[3 * t + 1]),
               c = mesh.vertex(mesh.indices[3 * t + 2]);
      kb::Vec3 face = cross(b - a, c - a);
      ASSERT_GT(length(face), 1e-12);
      face = face * (1.0 / length(face));
      for (int k = 0; k < 3; ++k) {  // each corner's normal is the face's (flat, outward order)
        uint32_t i = mesh.indices[3 * t + k];
        kb::Vec3 n{mesh.normals[3 * i], mesh.normals[3 * i + 1], mesh.normals[3 * i + 2]};
        EXPECT_NEAR(length(n), 1.0, 1e-4);
        EXPECT_GT(dot(n, face), 0.999);
      }
    }
  }
}

TEST(ProceduralModels, EverySurfaceIsClosed) {
  // Closed: every directed edge a->b of a triangle is matched by an edge b->a.
  for (const ProceduralModel& m : models()) {
    SCOPED_TRACE(m.entry.id);
    std::map<std::pair<Key, Key>, int> edges;
    const kb::Mesh& mesh = m.mesh;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
      for (int k = 0; k < 3; ++k) {
        Key a = key(mesh, mesh.indices[3 * t + k]),
            b = key(mesh, mesh.indices[3 * t + (k + 1) % 3]);
        ++edges[{a, b}];
      }
    }
    int open = 0;
    for (const auto& [edge, count] : edges) {
      auto opposite = edges.find({edge.second, edge.first});
      if (opposite == edges.end() || opposite->second != count) ++open;
    }
    EXPECT_EQ(open, 0);
  }
}

TEST(ProceduralModels, AreCanonicalAndMatchTheirEntrySize) {
  for (const ProceduralModel& m : models()) {
    SCOPED_TRACE(m.entry.id);
    kb::Box3 box = m.mesh.bounds();
    EXPECT_NEAR(box.min.z, 0.0, 1e-6);
    EXPECT_NEAR(box.min.x + box.max.x, 0.0, 1e-6);
    EXPECT_NEAR(box.min.y + box.max.y, 0.0, 1e-6);
    EXPECT_NEAR(m.entry.width_m, box.size().x, 1e-6);
    EXPECT_NEAR(m.entry.depth_m, box.size().y, 1e-6);
    EXPECT_NEAR(m.entry.height_m, box.size().z, 1e-6);
  }
}

TEST(ProceduralModels, HaveBelievableSizes) {
  // Ranges in metres: {min, max} of width, depth, height.
  struct Range {
    const char* id;
    double w0, w1, d0, d1, h0, h1;
  };
  for (const Range& r : std::vector<Range>{
           {"proc:monitor", 0.45, 0.7, 0.1, 0.3, 0.35, 0.6},
           {"proc:computer-mouse", 0.05, 0.08, 0.09, 0.13, 0.02, 0.05},
           {"proc:keyboard", 0.35, 0.5, 0.1, 0.2, 0.015, 0.04},
           {"proc:computer-tower", 0.15, 0.25, 0.35, 0.55, 0.35, 0.55},
           {"proc:book-red", 0.015, 0.06, 0.12, 0.25, 0.15, 0.32},
           {"proc:painting-landscape", 0.4, 1.5, 0.01, 0.06, 0.3, 1.2},
           {"proc:mirror", 0.3, 1.0, 0.01, 0.06, 0.5, 1.8},
           {"proc:pillow-white", 0.4, 0.75, 0.3, 0.55, 0.08, 0.2},
           {"proc:sandwich", 0.08, 0.18, 0.06, 0.15, 0.03, 0.08},
           {"proc:bowl-blue", 0.1, 0.25, 0.1, 0.25, 0.05, 0.12},
           {"proc:floor-lamp", 0.25, 0.6, 0.25, 0.6, 1.4, 1.9},
           {"proc:table-lamp-red", 0.15, 0.4, 0.15, 0.4, 0.3, 0.7},
           {"proc:chair-red", 0.38, 0.55, 0.4, 0.6, 0.8, 1.05},
           {"proc:side-table", 0.35, 0.7, 0.35, 0.7, 0.45, 0.7},
           {"proc:sideboard", 1.2, 2.2, 0.35, 0.6, 0.7, 1.0},
           {"proc:console-table", 0.8, 1.6, 0.25, 0.45, 0.7, 0.9},
       }) {
    const ProceduralModel* m = byId(r.id);
    ASSERT_NE(m, nullptr) << r.id;
    kb::Vec3 s = m->mesh.bounds().size();
    EXPECT_TRUE(s.x >= r.w0 && s.x <= r.w1) << r.id << " width " << s.x;
    EXPECT_TRUE(s.y >= r.d0 && s.y <= r.d1) << r.id << " depth " << s.y;
    EXPECT_TRUE(s.z >= r.h0 && s.z <= r.h1) << r.id << " height " << s.z;
  }
}

TEST(ProceduralModels, AreColouredAndNamedForTheirMaterials) {
  for (const ProceduralModel& m : models()) {
    SCOPED_TRACE(m.entry.id);
    ASSERT_FALSE(m.mesh.materials.empty());
    for (const kb::Material& material : m.mesh.materials) {
      EXPECT_FALSE(material.name.empty());
      for (float c : material.base_colour) {
        EXPECT_GE(c, 0.0f);
        EXPECT_LE(c, 1.0f);
      }
    }
  }
  // The coloured variants are mostly their colour.
  auto dominant = [](const ProceduralModel& m) {
    std::array<float, 3> c = m.mesh.materials[m.mesh.triangle_material[0]].base_colour;
    return c;
  };
  std::array<float, 3> red = dominant(*byId("proc:book-red"));
  EXPECT_GT(red[0], 2 * red[1]);
  std::array<float, 3> blue = dominant(*byId("proc:bowl-blue"));
  EXPECT_GT(blue[2], 2 * blue[0]);
}

TEST(ProceduralModels, WallPiecesFaceForwardAndHangAboveTheFloor) {
  for (const char* id :
       {"proc:painting-landscape", "proc:painting-abstract", "proc:mirror", "proc:picture-frame"}) {
    const ProceduralModel* m = byId(id);
    ASSERT_NE(m, nullptr) << id;
    EXPECT_GT(m->entry.elevation_m, 0.8) << id;
    EXPECT_LT(m->mesh.bounds().size().y, 0.06) << id;  // flat against the wall
  }
}

TEST(ProceduralModels, AreTheSameOnEveryCall) {
  std::vector<ProceduralModel> again = proceduralModels();
  ASSERT_EQ(again.size(), models().size());
  for (size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(again[i].entry.id, models()[i].entry.id);
    EXPECT_EQ(again[i].mesh.positions, models()[i].mesh.positions);
  }
}

}  // namespace
}  // namespace kbuild
