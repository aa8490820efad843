// The studio's pieces that need no server: static file resolution (the path attacks of the
// issue), the rate limiter, scene ids and the direct-placement and selection command texts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "generate/edit_operations.h"
#include "generate/serve/rate_limiter.h"
#include "generate/serve/scene_ids.h"
#include "generate/serve/static_files.h"
#include "kb/kb_fixture.h"

namespace generate::serve {
namespace {

namespace fs = std::filesystem;

struct PageFolder {
  kbtest::TempDir dir;
  std::string root;
  PageFolder() {
    root = (dir.path() / "page").string();
    fs::create_directories(dir.path() / "page" / "assets");
    std::ofstream(dir.path() / "page" / "index.html") << "<!doctype html>";
    std::ofstream(dir.path() / "page" / "assets" / "app.js") << "1";
    std::ofstream(dir.path() / "page" / ".hidden") << "x";
    std::ofstream(dir.path() / "secret.txt") << "secret";
    fs::create_symlink(dir.path() / "secret.txt", dir.path() / "page" / "link-out.txt");
    fs::create_symlink(dir.path() / "page" / "assets" / "app.js", dir.path() / "page" / "link-in.js");
    fs::create_directory_symlink(dir.path(), dir.path() / "page" / "up");
  }
};

TEST(StaticFiles, ServesFilesInsideTheRoot) {
  PageFolder page;
  EXPECT_EQ(resolveStaticPath(page.root, "").status, 200);  // index.html
  StaticLookup js = resolveStaticPath(page.root, "assets/app.js");
  EXPECT_EQ(js.status, 200);
  EXPECT_EQ(fs::path(js.path).filename(), "app.js");
  EXPECT_EQ(resolveStaticPath(page.root, "link-in.js").status, 200);  // a link that stays inside
  EXPECT_EQ(resolveStaticPath(page.root, "missing.js").status, 404);
}

TEST(StaticFiles, RefusesDotDotSegmentsHoweverTheyArrive) {
  PageFolder page;
  // A decoded "%2e%2e" is "..": the resolver sees only decoded paths.
  for (const char* path : {"../secret.txt", "assets/../../secret.txt", "..", "assets/..", "./index.html",
                           "assets//app.js"}) {
    StaticLookup r = resolveStaticPath(page.root, path);
    EXPECT_EQ(r.status, 400) << path;
    EXPECT_FALSE(r.message.empty()) << path;
  }
}

TEST(StaticFiles, RefusesAbsolutePathsNulAndControlBytesAndBackslashes) {
  PageFolder page;
  EXPECT_EQ(resolveStaticPath(page.root, "/etc/passwd").status, 400);
  EXPECT_EQ(resolveStaticPath(page.root, std::string("index.html\0.png", 15)).status, 400);
  EXPECT_EQ(resolveStaticPath(page.root, "index.html\n").status, 400);
  EXPECT_EQ(resolveStaticPath(page.root, "..\\secret.txt").status, 400);
}

TEST(StaticFiles, RefusesVeryLongPaths) {
  PageFolder page;
  std::string long_path;
  while (long_path.size() <= kMaxStaticPathBytes) long_path += "assets/";
  long_path += "app.js";
  StaticLookup r = resolveStaticPath(page.root, long_path);
  EXPECT_EQ(r.status, 400);
  EXPECT_NE(r.message.find("long"), std::string::npos);
}

TEST(StaticFiles, RefusesSymlinksLeadingOutOfTheRoot) {
  PageFolder page;
  EXPECT_EQ(resolveStaticPath(page.root, "link-out.txt").status, 404);
  EXPECT_EQ(resolveStaticPath(page.root, "up/secret.txt").status, 404);
  EXPECT_EQ(resolveStaticPath(page.root, "up/page/index.html").status, 200);  // back inside: fine
}

TEST(StaticFiles, HidesDotFilesAndFolders) {
  PageFolder page;
  EXPECT_EQ(resolveStaticPath(page.root, ".hidden").status, 404);
  EXPECT_EQ(resolveStaticPath(page.root, "assets").status, 404);  // a folder is not a file
}

TEST(StaticFiles, AMissingRootServesNothing) {
  EXPECT_EQ(resolveStaticPath("/nonexistent/studio-page", "index.html").status, 404);
}

TEST(StaticFiles, NamesContentTypesByExtension) {
  EXPECT_EQ(contentTypeFor("a/index.html"), "text/html; charset=utf-8");
  EXPECT_EQ(contentTypeFor("x.js"), "text/javascript; charset=utf-8");
  EXPECT_EQ(contentTypeFor("m.glb"), "model/gltf-binary");
  EXPECT_EQ(contentTypeFor("noext"), "application/octet-stream");
}

TEST(RateLimiter, AllowsABurstThenRefusesUntilRefilled) {
  RateLimiter limiter(10, 5);
  const auto t0 = RateLimiter::Clock::now();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(limiter.take("a", 1, t0), 0) << i;
  const double wait = limiter.take("a", 1, t0);
  EXPECT_GT(wait, 0);
  EXPECT_LE(wait, 0.11);
  EXPECT_EQ(limiter.take("b", 1, t0), 0);  // another client has its own bucket
  EXPECT_EQ(limiter.take("a", 1, t0 + std::chrono::milliseconds(150)), 0);
}

TEST(RateLimiter, ZeroRateMeansNoLimit) {
  RateLimiter limiter(0, 0);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(limiter.take("a"), 0);
}

TEST(SceneIds, AreRandom128BitHex) {
  std::set<std::string> seen;
  for (int i = 0; i < 200; ++i) {
    const std::string id = newSceneId();
    EXPECT_TRUE(isSceneId(id)) << id;
    seen.insert(id);
  }
  EXPECT_EQ(seen.size(), 200u);
  EXPECT_FALSE(isSceneId("../etc"));
  EXPECT_FALSE(isSceneId(std::string(32, 'g')));
  EXPECT_FALSE(isSceneId(std::string(31, 'a')));
}

TEST(PlacementCommand, RoundTripsAndRefusesMalformedNumbers) {
  const std::string text = placementCommand({"vase-1", 1.25, -0.5, 1.5708});
  EXPECT_EQ(text, "@place vase-1 1.2500 -0.5000 1.5708");
  auto p = parsePlacementCommand(text);
  ASSERT_TRUE(p && *p);
  EXPECT_EQ((*p)->id, "vase-1");
  EXPECT_DOUBLE_EQ((*p)->x_m, 1.25);
  EXPECT_FALSE(parsePlacementCommand("place the vase on the table"));
  EXPECT_FALSE(parsePlacementCommand("@placement x"));
  auto bad = parsePlacementCommand("@place vase-1 1 nan 0");
  ASSERT_TRUE(bad);
  EXPECT_FALSE(*bad);
  auto short_one = parsePlacementCommand("@place vase-1 1");
  ASSERT_TRUE(short_one);
  EXPECT_FALSE(*short_one);
}

TEST(SelectionCommand, RoundTrips) {
  EXPECT_EQ(selectionCommand({"a-1", "b-2"}), "@select a-1 b-2");
  auto ids = parseSelectionCommand("@select a-1 b-2");
  ASSERT_TRUE(ids);
  EXPECT_EQ(*ids, (std::vector<std::string>{"a-1", "b-2"}));
  EXPECT_TRUE(parseSelectionCommand("@select")->empty());
  EXPECT_FALSE(parseSelectionCommand("select the chair"));
}

}  // namespace
}  // namespace generate::serve
