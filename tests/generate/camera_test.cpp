// The view function: the score's terms, LookAt and the overview.
#include "generate/camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "generate/relations.h"

namespace generate {
namespace {

SceneObject box(const std::string& id, kb::Vec3 position, kb::Vec3 size, double yaw = 0) {
  SceneObject o;
  o.id = id;
  o.category = id.substr(0, id.find('-'));
  o.position_m = position;
  o.size_m = size;
  o.yaw_rad = yaw;
  return o;
}

Scene livingRoom() {
  Scene s;
  s.id = "living";
  s.room.polygon = {{0, 0}, {5, 0}, {5, 4}, {0, 4}};
  s.room.height_m = 2.6;
  s.objects = {box("table-1", {2.5, 2, 0}, {1.2, 0.8, 0.45}),
               box("vase-1", {2.5, 2, 0.45}, {0.15, 0.15, 0.3}),
               box("sofa-1", {2.5, 3.5, 0}, {2.0, 0.9, 0.8}),
               box("lamp-1", {4.5, 3.5, 0}, {0.3, 0.3, 1.6})};
  s.objects[1].support_parent = "table-1";
  s.objects[1].has_front = false;
  return s;
}

TEST(ScreenBonus, RampsFromPointTwoToPointFour) {
  EXPECT_DOUBLE_EQ(screenBonus(0.1), 0);
  EXPECT_DOUBLE_EQ(screenBonus(0.2), 0);
  EXPECT_DOUBLE_EQ(screenBonus(0.3), 0.5);
  EXPECT_DOUBLE_EQ(screenBonus(0.4), 1);
  EXPECT_DOUBLE_EQ(screenBonus(0.9), 1);
}

TEST(CameraScore, AddsSelectedVisibleBonusAndShareOfAllVisible) {
  const Scene s = livingRoom();
  // A fake visibility: table and vase visible, the vase covering a 0.5 x 0.6 rectangle.
  VisibilityFn fake = [](const Camera&) {
    std::vector<ObjectView> v(4);
    v[0].visible = true;
    v[0].screen_rect = {0.1, 0.1, 0.2, 0.2};
    v[1].visible = true;
    v[1].screen_rect = {0.2, 0.2, 0.7, 0.8};
    return v;
  };
  const CameraScore score = cameraScore(s, {"vase-1", "sofa-1", "nobody"}, Camera{}, fake);
  EXPECT_DOUBLE_EQ(score.vis_sel, 1);
  EXPECT_NEAR(score.scr_sel, 0.3, 1e-12);
  EXPECT_NEAR(score.bonus, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(score.vis_all, 0.5);
  EXPECT_NEAR(score.total, 2.0, 1e-12);
}

TEST(RayVisibility, SeesAnUnoccludedBoxAndNotOneBehindAWall) {
  Scene s = livingRoom();
  kb::Result<VisibilityFn> vis = rayVisibility(s, nullptr);
  ASSERT_TRUE(vis.ok()) << vis.error().message;
  const Camera inside{{2.5, 0.5, 1.5}, {2.5, 2, 0.4}, {0, 0, 1}, 60};
  std::vector<ObjectView> views = (*vis)(inside);
  ASSERT_EQ(views.size(), 4u);
  EXPECT_TRUE(views[0].visible);
  EXPECT_TRUE(views[1].visible);
  EXPECT_GT(views[1].screen_rect[2], views[1].screen_rect[0]);
  // Looking away from everything: nothing is in the frame.
  const Camera away{{2.5, 0.5, 1.5}, {2.5, -3, 1.5}, {0, 0, 1}, 60};
  for (const ObjectView& v : (*vis)(away)) EXPECT_FALSE(v.visible);
}

TEST(RayVisibility, TallBoxHidesWhatIsBehindIt) {
  Scene s = livingRoom();
  s.objects.push_back(
      box("screen-1", {2.5, 1.2, 0}, {2.5, 0.05, 2.4}));  // a partition south of the table
  kb::Result<VisibilityFn> vis = rayVisibility(s, nullptr);
  ASSERT_TRUE(vis.ok());
  const Camera south{{2.5, 0.4, 1.2}, {2.5, 2, 0.5}, {0, 0, 1}, 60};
  const std::vector<ObjectView> views = (*vis)(south);
  EXPECT_FALSE(views[1].visible);  // the vase
  EXPECT_TRUE(views[4].visible);   // the partition itself
}

TEST(LookAt, ChoosesAViewThatSeesTheSelectionAroundAnOccluder) {
  Scene s = livingRoom();
  s.objects.push_back(box("screen-1", {2.5, 1.2, 0}, {2.5, 0.05, 2.4}));
  kb::Result<VisibilityFn> vis = rayVisibility(s, nullptr);
  ASSERT_TRUE(vis.ok());
  const Camera c = chooseCamera(s, {"vase-1"}, *vis);
  const CameraScore score = cameraScore(s, {"vase-1"}, c, *vis);
  EXPECT_EQ(score.vis_sel, 1);
  // Aimed at the vase, from just above it, from the partition's free side.
  EXPECT_NEAR(c.target.x, 2.5, 1e-9);
  EXPECT_NEAR(c.target.z, 0.6, 1e-9);
  EXPECT_NEAR(c.position.z, 0.75 + 0.3, 1e-9);
  EXPECT_GT(c.position.y, 1.2);
  // No other of the ring scores higher.
  for (int k = 0; k < 12; ++k) {
    Camera other = c;
    const double a = k * kb::kPi / 6, r = std::hypot(c.position.x - 2.5, c.position.y - 2);
    other.position = {2.5 + r * std::cos(a), 2 + r * std::sin(a), c.position.z};
    EXPECT_LE(cameraScore(s, {"vase-1"}, other, *vis).total, score.total + 1e-9);
  }
}

TEST(LookAt, WallObjectIsSeenFromTheRoom) {
  Scene s = livingRoom();
  SceneObject painting = box("painting-1", {1.0, 3.985, 1.3}, {0.8, 0.03, 0.6});
  painting.support_parent = "wall";
  s.objects.push_back(painting);
  kb::Result<VisibilityFn> vis = rayVisibility(s, nullptr);
  ASSERT_TRUE(vis.ok());
  const Camera c = chooseCamera(s, {"painting-1"}, *vis);
  EXPECT_LT(c.position.y, 3.9);  // in the room, in front of the wall
  EXPECT_EQ(cameraScore(s, {"painting-1"}, c, *vis).vis_sel, 1);
}

TEST(Overview, SeesEveryObjectFromARaisedCorner) {
  const Scene s = livingRoom();
  kb::Result<VisibilityFn> vis = rayVisibility(s, nullptr);
  ASSERT_TRUE(vis.ok());
  const Camera c = chooseCamera(s, {}, *vis);
  EXPECT_GT(c.position.z, s.room.height_m);
  std::vector<std::string> all;
  for (const SceneObject& o : s.objects) all.push_back(o.id);
  EXPECT_DOUBLE_EQ(cameraScore(s, all, c, *vis).vis_all, 1.0);
}

}  // namespace
}  // namespace generate
