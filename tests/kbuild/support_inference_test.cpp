// Tests of geometric support inference on hand-made scenes: objects on objects (box top and
// drop-on-top surfaces, rotated footprints, stacks), the floor, walls and the ceiling.
#include "kbuild/support_inference.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kbuild {
namespace {

using kb::kPi;

CorpusObject box(const std::string& label, kb::Vec3 bottom_centre, kb::Vec3 size,
                 double yaw_rad = 0) {
  CorpusObject o;
  o.label = label;
  o.position_m = bottom_centre;
  o.size_m = size;
  o.yaw_rad = yaw_rad;
  return o;
}

/// A 4 m x 4 m room, 2.5 m high, with the given objects.
CorpusScene room(std::vector<CorpusObject> objects) {
  CorpusScene scene;
  scene.room_polygon = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  scene.room_height_m = 2.5;
  scene.objects = std::move(objects);
  return scene;
}

TEST(SupportInference, PutsAnObjectOnTheBoxBelowItsFootprintCentre) {
  CorpusScene scene =
      room({box("table", {2, 2, 0}, {1, 1, 0.75}), box("cup", {2.2, 2.1, 0.75}, {0.1, 0.1, 0.1})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[1].support, SupportKind::Object);
  EXPECT_EQ(scene.objects[1].support_parent, 0);
  EXPECT_EQ(scene.objects[1].attachment, kb::Side::Bottom);
  EXPECT_TRUE(scene.objects[1].support_derived);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Floor);
  EXPECT_TRUE(scene.objects[0].support_derived);
}

TEST(SupportInference, AcceptsAGapWithinTheToleranceOnly) {
  CorpusScene near_scene =
      room({box("table", {2, 2, 0}, {1, 1, 0.75}), box("cup", {2, 2, 0.77}, {0.1, 0.1, 0.1})});
  inferSupport(near_scene, 0.03);
  EXPECT_EQ(near_scene.objects[1].support, SupportKind::Object);

  CorpusScene far_scene =
      room({box("table", {2, 2, 0}, {1, 1, 0.75}), box("cup", {2, 2, 0.80}, {0.1, 0.1, 0.1})});
  inferSupport(far_scene, 0.03);
  EXPECT_EQ(far_scene.objects[1].support, SupportKind::Unknown);
  EXPECT_FALSE(far_scene.objects[1].support_derived);
}

TEST(SupportInference, IgnoresABoxWhoseFootprintDoesNotHoldTheCentre) {
  CorpusScene scene =
      room({box("table", {2, 2, 0}, {1, 1, 0.75}), box("cup", {2.6, 2, 0.75}, {0.4, 0.1, 0.1})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[1].support, SupportKind::Unknown);
}

TEST(SupportInference, UsesTheRotatedFootprint) {
  // A 2 m x 0.2 m shelf board turned 45 degrees: along the diagonal y = x through (2, 2).
  CorpusScene scene = room({box("board", {2, 2, 0.5}, {2, 0.2, 0.02}, kPi / 4),
                            box("on", {2.5, 2.5, 0.52}, {0.05, 0.05, 0.05}),
                            box("off", {2.5, 1.5, 0.52}, {0.05, 0.05, 0.05})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[1].support, SupportKind::Object);
  EXPECT_EQ(scene.objects[2].support, SupportKind::Unknown);
}

TEST(SupportInference, UsesTheDropOnTopHeightWhereGiven) {
  CorpusScene scene =
      room({box("sofa", {2, 2, 0}, {2, 0.9, 0.9}), box("cushion", {2, 2, 0.45}, {0.4, 0.4, 0.1})});
  CorpusScene without = scene;
  SupportInferenceOptions options;
  options.drop_on_top_m = {0.45, std::nan("")};
  inferSupport(scene, options);
  EXPECT_EQ(scene.objects[1].support, SupportKind::Object);
  EXPECT_EQ(scene.objects[1].support_parent, 0);
  inferSupport(without);
  EXPECT_EQ(without.objects[1].support, SupportKind::Unknown);
}

TEST(SupportInference, PrefersTheNearestSurfaceInAStack) {
  CorpusScene scene =
      room({box("table", {2, 2, 0}, {1, 1, 0.75}), box("tray", {2, 2, 0.75}, {0.5, 0.4, 0.02}),
            box("cup", {2.1, 2, 0.77}, {0.1, 0.1, 0.1})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[1].support_parent, 0);
  EXPECT_EQ(scene.objects[2].support_parent, 1);
}

TEST(SupportInference, NeverLetsFlatOrLevelObjectsHoldEachOtherUp) {
  // Two sheets at the same height on a desk: each rests on the desk, not on the other.
  CorpusScene scene =
      room({box("desk", {2, 2, 0}, {1.2, 0.6, 0.75}), box("paper", {2, 2, 0.75}, {0.3, 0.2, 0}),
            box("paper", {2.05, 2, 0.75}, {0.3, 0.2, 0})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[1].support_parent, 0);
  EXPECT_EQ(scene.objects[2].support_parent, 0);
}

TEST(SupportInference, PutsLowObjectsOnTheFloor) {
  CorpusScene scene =
      room({box("rug", {2, 2, 0.0}, {2, 1.5, 0.01}), box("chair", {1, 1, 0.02}, {0.5, 0.5, 0.9})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Floor);
  EXPECT_EQ(scene.objects[1].support, SupportKind::Floor);
}

TEST(SupportInference, HangsObjectsTouchingAWallLineOnIt) {
  // Faces +X (yaw pi/2), its back against the x = 0 wall.
  CorpusScene scene = room({box("picture", {0.02, 2, 1.5}, {0.6, 0.04, 0.4}, kPi / 2),
                            box("shelf", {2, 3.85, 1.2}, {0.8, 0.3, 0.03}),
                            box("clock", {2, 2, 1.5}, {0.3, 0.05, 0.3})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Wall);
  EXPECT_EQ(scene.objects[0].attachment, kb::Side::Back);
  EXPECT_TRUE(scene.objects[0].support_derived);
  // Facing -Y (yaw 0) with the y = 4 wall behind it: also its back.
  EXPECT_EQ(scene.objects[1].support, SupportKind::Wall);
  EXPECT_EQ(scene.objects[1].attachment, kb::Side::Back);
  // In the middle of the room at 1.5 m: nothing holds it.
  EXPECT_EQ(scene.objects[2].support, SupportKind::Unknown);
}

TEST(SupportInference, NamesTheSideThatTouchesTheWall) {
  // Yaw 0 (front -Y) with the x = 0 wall on its -X side: its left.
  CorpusScene scene = room({box("cabinet", {0.2, 2, 1.4}, {0.4, 0.3, 0.6})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Wall);
  EXPECT_EQ(scene.objects[0].attachment, kb::Side::Left);
}

TEST(SupportInference, UsesExtraWallLinesWithoutARoomOutline) {
  CorpusScene scene;
  scene.objects = {box("picture", {1, 0.03, 1.5}, {0.6, 0.04, 0.4}, kPi)};
  SupportInferenceOptions options;
  options.extra_walls = {{{0, 0}, {3, 0}}};
  inferSupport(scene, options);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Wall);
  EXPECT_EQ(scene.objects[0].attachment, kb::Side::Back);  // facing +Y, back to y = 0
}

TEST(SupportInference, HangsObjectsTouchingTheCeilingFromIt) {
  CorpusScene scene = room({box("pendant lamp", {2, 2, 2.0}, {0.4, 0.4, 0.5})});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Ceiling);
  EXPECT_EQ(scene.objects[0].attachment, kb::Side::Top);
  scene.objects[0].support = SupportKind::Unknown;
  scene.room_height_m = 0;  // unknown height: no ceiling rule
  inferSupport(scene);
  EXPECT_EQ(scene.objects[0].support, SupportKind::Unknown);
}

TEST(SupportInference, LeavesSupportTheCorpusGaveAlone) {
  CorpusObject shelf = box("book", {2, 2, 1.0}, {0.2, 0.1, 0.3});
  shelf.support = SupportKind::Object;
  shelf.support_parent = 0;
  CorpusScene scene = room({box("bookcase", {2, 2, 0}, {1, 0.4, 2}), shelf});
  inferSupport(scene);
  EXPECT_EQ(scene.objects[1].support, SupportKind::Object);
  EXPECT_EQ(scene.objects[1].support_parent, 0);
  EXPECT_FALSE(scene.objects[1].support_derived);
}

}  // namespace
}  // namespace kbuild
