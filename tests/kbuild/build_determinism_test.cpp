// `kbuild build` gives the same KB (as a canonical dump) whatever the thread count, records
// its sample cap, and a cap below a key's samples bounds the rows while the totals stay exact.
#include <gtest/gtest.h>

#include <filesystem>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/sqlite_db.h"
#include "kb/taxonomy_file.h"
#include "kbuild/corpus_build.h"
#include "kbuild/kb_dump.h"
#include "kbuild/kb_writer.h"

namespace {

namespace fs = std::filesystem;

class BuildDeterminism : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto t = kb::loadTaxonomyFile(std::string(SCENESEER_DATA_DIR) + "/taxonomy.tsv");
    ASSERT_TRUE(t.ok()) << t.error().message;
    taxonomy_ = new kb::Taxonomy(std::move(t).value());
  }
  static void TearDownTestSuite() { delete taxonomy_; }
  // A KB holding one model, ready for `kbuild build`.
  std::string freshKb(const std::string& name) {
    const std::string path = (dir_.path() / name).string();
    kb::ModelRecord lamp;
    lamp.id = "proc:test-lamp";
    lamp.name = "Lamp";
    lamp.category = "lamp";
    lamp.size_m = {0.3, 0.3, 0.5};
    lamp.mesh_path = "models/lamp.glb";
    kbuild::KbContents contents;
    contents.taxonomy = taxonomy_;
    contents.models = {lamp};
    EXPECT_TRUE(kbuild::writeKb(path, contents).ok());
    return path;
  }
  kbuild::CorpusBuildOptions options(const std::string& kb_path) {
    kbuild::CorpusBuildOptions o;
    o.kb_path = kb_path;
    o.data_dir = SCENESEER_DATA_DIR;
    return o;
  }
  std::string dump(const std::string& path) {
    auto d = kbuild::canonicalDump(path);
    EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
    return d.ok() ? d.value() : "";
  }
  static kb::Taxonomy* taxonomy_;
  kbtest::TempDir dir_;
};
kb::Taxonomy* BuildDeterminism::taxonomy_ = nullptr;

TEST_F(BuildDeterminism, OneAndThreeThreadsGiveTheSameKb) {
  auto one = options(freshKb("one.kb"));
  one.threads = 1;
  auto three = options(freshKb("three.kb"));
  three.threads = 3;
  ASSERT_TRUE(kbuild::buildPriors(one).ok());
  ASSERT_TRUE(kbuild::buildPriors(three).ok());
  const std::string a = dump(one.kb_path);
  EXPECT_NE(a.find("relpos_samples|"), std::string::npos);
  EXPECT_EQ(a, dump(three.kb_path));
}

TEST_F(BuildDeterminism, TheCapBoundsSampleRowsKeepsTotalsAndIsRecorded) {
  auto capped = options(freshKb("capped.kb"));
  capped.mining.relpos_cap = 10;
  capped.threads = 2;
  ASSERT_TRUE(kbuild::buildPriors(capped).ok());
  auto db = kb::Database::open(capped.kb_path, kb::Database::Mode::ReadOnly);
  ASSERT_TRUE(db.ok());
  auto most = (*db)->prepare(
      "SELECT MAX(c) FROM (SELECT COUNT(*) AS c FROM relpos_samples GROUP BY obj, ref, relation)");
  ASSERT_TRUE(most.ok() && most->step().value());
  EXPECT_EQ(most->integer(0), 10);
  auto total = (*db)->prepare("SELECT n FROM relpos_bandwidth WHERE obj = 'book' AND ref = 'book' AND relation = 'sibling'");
  ASSERT_TRUE(total.ok() && total->step().value());
  EXPECT_GT(total->integer(0), 1000);  // the embedded corpus's shelves of books, all counted
  auto meta = (*db)->prepare("SELECT value FROM meta WHERE key = 'corpus_relpos_cap'");
  ASSERT_TRUE(meta.ok() && meta->step().value());
  EXPECT_EQ(meta->text(0), "10");
}

}  // namespace
