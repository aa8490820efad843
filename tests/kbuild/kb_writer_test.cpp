// The atomic KB writer: what it writes reads back, and a failed or killed write leaves the
// previous KB as it was.
#include "kbuild/kb_writer.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/schema.h"

namespace {

namespace fs = std::filesystem;

kb::Taxonomy smallTaxonomy() {
  kb::Taxonomy t;
  EXPECT_TRUE(t.add({"object", "", {}, "", "curated"}).ok());
  EXPECT_TRUE(t.add({"furniture", "object", {}, "", "curated"}).ok());
  EXPECT_TRUE(t.add({"bookcase", "furniture", {"bookshelf"}, "", "curated"}).ok());
  return t;
}

kb::ModelRecord bookcase(const std::string& id) {
  kb::ModelRecord m;
  m.id = id;
  m.name = "Bookcase";
  m.category = "bookcase";
  m.category_how = "curated";
  m.tags = {"shelves", "books"};
  m.source_path = "test.sh3f";
  m.content_hash = "0123";
  m.size_m = {0.8, 0.3, 1.8};
  m.bbox.grow({-0.4, -0.15, 0});
  m.bbox.grow({0.4, 0.15, 1.8});
  m.attachment = kb::Side::Back;
  m.colours = {"brown"};
  m.materials = {"wood"};
  m.mesh_path = "models/b.glb";
  m.triangle_count = 120;
  kb::SupportSurface low{0, 0.4, {{-0.38, -0.14}, {0.38, -0.14}, {0.38, 0.14}, {-0.38, 0.14}}, 0.21, 0.55, true};
  kb::SupportSurface top{1, 1.8, {{-0.4, -0.15}, {0.4, -0.15}, {0.4, 0.15}, {-0.4, 0.15}}, 0.24};
  m.surfaces = {low, top};
  return m;
}

std::string fileBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool hasTemporaries(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
  }
  return false;
}

TEST(KbWriter, ModelsAndSurfacesReadBackAsWritten) {
  kbtest::TempDir dir;
  kb::Taxonomy taxonomy = smallTaxonomy();
  kbuild::KbContents contents;
  contents.taxonomy = &taxonomy;
  contents.models = {bookcase("b1")};
  contents.inputs = {{"test.sh3f", "sh3f", "abcd", 1, 0}};
  contents.issues = {{"test.sh3f", "x#2", 7, "bad number", true}};
  const std::string path = (dir.path() / "w.kb").string();
  ASSERT_TRUE(kbuild::writeKb(path, contents).ok());

  auto opened = kb::KnowledgeBase::open(path);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  EXPECT_EQ((*opened)->taxonomy().resolve("bookshelf").value_or(""), "bookcase");
  auto m = (*opened)->model("b1");
  ASSERT_TRUE(m.ok() && m->has_value());
  const kb::ModelRecord& r = m->value();
  EXPECT_EQ(r.tags, (std::vector<std::string>{"shelves", "books"}));
  EXPECT_EQ(r.attachment, kb::Side::Back);
  ASSERT_EQ(r.surfaces.size(), 2u);
  EXPECT_DOUBLE_EQ(r.surfaces[0].height_m, 0.4);
  EXPECT_DOUBLE_EQ(r.surfaces[0].clearance_m, 0.55);
  EXPECT_TRUE(r.surfaces[0].interior);
  EXPECT_TRUE(std::isinf(r.surfaces[1].clearance_m));
  EXPECT_FALSE(r.surfaces[1].interior);
  EXPECT_EQ(r.surfaces[1].polygon.size(), 4u);
  auto issues = (*opened)->importIssues();
  ASSERT_TRUE(issues.ok());
  ASSERT_EQ(issues->size(), 1u);
  EXPECT_EQ(issues->front().line, 7);
  EXPECT_EQ((*opened)->meta("schema_version"), std::to_string(kb::kSchemaVersion));
  EXPECT_FALSE(hasTemporaries(dir.path()));
}

TEST(KbWriter, FailedWriteLeavesPreviousKbUntouched) {
  kbtest::TempDir dir;
  kb::Taxonomy taxonomy = smallTaxonomy();
  kbuild::KbContents good;
  good.taxonomy = &taxonomy;
  good.models = {bookcase("b1")};
  const fs::path path = dir.path() / "keep.kb";
  ASSERT_TRUE(kbuild::writeKb(path.string(), good).ok());
  const std::string before = fileBytes(path);

  kbuild::KbContents bad = good;
  bad.models.push_back(bookcase("b2"));
  bad.models.back().category = "spaceship";  // not in the taxonomy
  kb::Status s = kbuild::writeKb(path.string(), bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("spaceship"), std::string::npos) << s.error().message;
  EXPECT_EQ(fileBytes(path), before);
  EXPECT_FALSE(hasTemporaries(dir.path()));

  kbuild::KbContents twice = good;
  twice.models.push_back(bookcase("b1"));
  ASSERT_FALSE(kbuild::writeKb(path.string(), twice).ok());
  EXPECT_EQ(fileBytes(path), before);
}

TEST(KbWriter, KilledWriteLeavesAReadableKbAndNextWriteCleansUp) {
  kbtest::TempDir dir;
  kb::Taxonomy taxonomy = smallTaxonomy();
  kbuild::KbContents small;
  small.taxonomy = &taxonomy;
  small.models = {bookcase("only")};
  const fs::path path = dir.path() / "killed.kb";
  ASSERT_TRUE(kbuild::writeKb(path.string(), small).ok());
  const std::string before = fileBytes(path);

  kbuild::KbContents big;
  big.taxonomy = &taxonomy;
  for (int i = 0; i < 60000; ++i) big.models.push_back(bookcase("m" + std::to_string(i)));

  // Kill writers at several moments; the KB must always be the old one or the whole new one.
  for (int delay_ms : {5, 40, 150}) {
    pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      kb::Status s = kbuild::writeKb(path.string(), big);
      _exit(s.ok() ? 0 : 1);
    }
    usleep(delay_ms * 1000);
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    auto opened = kb::KnowledgeBase::open(path.string());
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    auto models = (*opened)->models();
    ASSERT_TRUE(models.ok());
    if (WIFSIGNALED(status)) {
      EXPECT_TRUE(models->size() == 1 || models->size() == big.models.size());
      if (models->size() == 1) {
        EXPECT_EQ(fileBytes(path), before);
      }
    }
  }
  // A later write removes the temporaries the killed writers left behind.
  ASSERT_TRUE(kbuild::writeKb(path.string(), small).ok());
  EXPECT_FALSE(hasTemporaries(dir.path()));
}

TEST(KbWriter, ASymlinkedKbIsReplacedWhereTheLinkPoints) {
  kbtest::TempDir dir;
  kb::Taxonomy taxonomy = smallTaxonomy();
  kbuild::KbContents one;
  one.taxonomy = &taxonomy;
  one.models = {bookcase("b1")};
  fs::create_directories(dir.path() / "real");
  const fs::path target = dir.path() / "real" / "x.kb", link = dir.path() / "link.kb";
  ASSERT_TRUE(kbuild::writeKb(target.string(), one).ok());
  fs::create_symlink("real/x.kb", link);
  kbuild::KbContents two = one;
  two.models.push_back(bookcase("b2"));
  ASSERT_TRUE(kbuild::writeKb(link.string(), two).ok());
  EXPECT_TRUE(fs::is_symlink(link)) << "the link was replaced by a regular file";
  auto opened = kb::KnowledgeBase::open(target.string());
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  EXPECT_EQ(*(*opened)->modelCount(), 2) << "the target is stale";
}

TEST(KbWriter, TheNewKbKeepsThePermissionsOfTheOneItReplaces) {
  kbtest::TempDir dir;
  kb::Taxonomy taxonomy = smallTaxonomy();
  kbuild::KbContents one;
  one.taxonomy = &taxonomy;
  one.models = {bookcase("b1")};
  const fs::path path = dir.path() / "x.kb";
  ASSERT_TRUE(kbuild::writeKb(path.string(), one).ok());
  for (fs::perms mode : {fs::perms(0600), fs::perms(0444)}) {
    fs::permissions(path, mode, fs::perm_options::replace);
    ASSERT_TRUE(kbuild::writeKb(path.string(), one).ok());
    EXPECT_EQ(fs::status(path).permissions() & fs::perms::mask, mode);
  }
}

}  // namespace
