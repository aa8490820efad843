// The preview renderer: what lands where in the picture, PNG output, speed.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <fstream>

#include "generate/model_fixture.h"
#include "generate/render_preview.h"
#include "generate/scene_instances.h"

namespace generate {
namespace {

std::array<int, 3> pixel(const std::vector<unsigned char>& rgb, int width, int x, int y) {
  const size_t i =
      3 * (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x));
  return {rgb[i], rgb[i + 1], rgb[i + 2]};
}

Scene oneChair() {
  Scene s;
  s.id = "r";
  s.room.polygon = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  SceneObject chair;
  chair.id = "chair-1";
  chair.category = "chair";
  chair.model_id = gentest::kChair;
  chair.position_m = {2, 2, 0};
  chair.size_m = {0.5, 0.5, 0.9};
  s.objects.push_back(chair);
  return s;
}

// Looking at the chair from the south, slightly down: floor below it, chair in the middle.
const Camera kView{{2, 0.3, 1.0}, {2, 2, 0.45}, {0, 0, 1}, 60};

TEST(RenderPreview, FloorAtTheBottomAndTheObjectColourAtTheCentre) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  const int w = 160, h = 120;
  kb::Result<std::vector<unsigned char>> rgb =
      renderToRgb(oneChair(), fixture.kb.get(), kView, w, h);
  ASSERT_TRUE(rgb.ok()) << rgb.error().message;
  ASSERT_EQ(rgb->size(), static_cast<size_t>(w * h * 3));
  // The chair is red: red dominates at the centre.
  const auto centre = pixel(*rgb, w, w / 2, h / 2);
  EXPECT_GT(centre[0], 2 * centre[1]) << centre[0] << " " << centre[1] << " " << centre[2];
  EXPECT_GT(centre[0], 2 * centre[2]);
  // The floor's brown at the bottom: red > green > blue, and not the chair's red.
  const auto bottom = pixel(*rgb, w, w / 2, h - 2);
  EXPECT_GT(bottom[0], bottom[1]);
  EXPECT_GT(bottom[1], bottom[2]);
  EXPECT_LT(bottom[0], 2 * bottom[1]);
}

TEST(RenderPreview, DrawsObjectsWithoutAModelAsCategoryColouredBoxes) {
  Scene s = oneChair();
  s.objects[0].model_id.clear();
  kb::Result<std::vector<unsigned char>> rgb = renderToRgb(s, nullptr, kView, 80, 60);
  ASSERT_TRUE(rgb.ok());
  const auto centre = pixel(*rgb, 80, 40, 30);
  const std::array<float, 3> c = categoryColour("chair");
  // Lit colour is a multiple of the albedo: compare channel order.
  EXPECT_EQ(c[0] > c[1], centre[0] > centre[1]);
  EXPECT_EQ(c[1] > c[2], centre[1] > centre[2]);
}

TEST(RenderPreview, CullsTheWallBetweenAnOutsideCameraAndTheRoom) {
  Scene s = oneChair();
  s.objects[0].model_id.clear();
  const Camera outside{{2, -3, 1.5}, {2, 2, 0.45}, {0, 0, 1}, 40};
  RenderOptions keep;
  keep.cull_walls = false;
  kb::Result<std::vector<unsigned char>> walled = renderToRgb(s, nullptr, outside, 80, 60, keep);
  kb::Result<std::vector<unsigned char>> culled = renderToRgb(s, nullptr, outside, 80, 60);
  ASSERT_TRUE(walled.ok() && culled.ok());
  const auto wall = pixel(*walled, 80, 40, 30), inside = pixel(*culled, 80, 40, 30);
  EXPECT_NE(wall, inside);
  const auto grey = kWallColour;
  EXPECT_NEAR(static_cast<double>(wall[0]) / wall[2], grey[0] / grey[2], 0.1);  // the wall's grey
}

TEST(RenderPreview, RejectsBadSizesAndDegenerateCameras) {
  EXPECT_FALSE(renderToRgb(oneChair(), nullptr, kView, 0, 10).ok());
  Camera same = kView;
  same.target = same.position;
  EXPECT_FALSE(renderToRgb(oneChair(), nullptr, same, 10, 10).ok());
  Camera down{{2, 2, 3}, {2, 2, 0}, {0, 0, 1}, 60};
  EXPECT_FALSE(renderToRgb(oneChair(), nullptr, down, 10, 10).ok());
}

TEST(RenderPreview, WritesAPngFile) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  const std::string path = (fixture.dir.path() / "preview.png").string();
  ASSERT_TRUE(renderPreview(oneChair(), *fixture.kb, kView, 64, 48, path).ok());
  std::ifstream in(path, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(RenderPreview, ThirtyObjectsAt800x600RenderInteractively) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  Scene s = oneChair();
  s.room.polygon = {{0, 0}, {6, 0}, {6, 5}, {0, 5}};
  s.objects.clear();
  for (int i = 0; i < 30; ++i) {
    SceneObject o;
    o.id = "chair-" + std::to_string(i);
    o.category = "chair";
    o.model_id = i % 3 == 0 ? gentest::kTable : gentest::kChair;
    o.position_m = {0.6 + (i % 6) * 1.0, 0.6 + (i / 6) * 0.95, 0};
    o.yaw_rad = i * 0.3;
    o.size_m = i % 3 == 0 ? kb::Vec3{0.8, 0.6, 0.75} : kb::Vec3{0.5, 0.5, 0.9};
    s.objects.push_back(o);
  }
  const Camera c{{-1, -1.5, 3.5}, {3, 2.5, 0.3}, {0, 0, 1}, 60};
  ASSERT_TRUE(renderToRgb(s, fixture.kb.get(), c, 800, 600).ok());  // warm the mesh cache
  const auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(renderToRgb(s, fixture.kb.get(), c, 800, 600).ok());
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("render_ms", std::to_string(ms));
  EXPECT_LT(ms, 1000);  // the target is 300 ms on 2 cores; loose here for loaded machines
}

}  // namespace
}  // namespace generate
