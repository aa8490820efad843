// `kbuild build` gives the same KB (as a canonical dump) whatever the thread count, records
// its sample cap, and a cap below a key's samples bounds the rows while the totals stay exact;
// shards merged (their partials carried as text or in the compact form), and a corpus added
// to a KB (--add), give the KB of the single full build.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/sqlite_db.h"
#include "kb/taxonomy_file.h"
#include "kbuild/corpus_build.h"
#include "kbuild/kb_dump.h"
#include "kbuild/kb_writer.h"
#include "kbuild/partial_file.h"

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
  auto total = (*db)->prepare(
      "SELECT n FROM relpos_bandwidth WHERE obj = 'book' AND ref = 'book' AND relation = "
      "'sibling'");
  ASSERT_TRUE(total.ok() && total->step().value());
  EXPECT_GT(total->integer(0), 1000);  // the embedded corpus's shelves of books, all counted
  auto meta = (*db)->prepare("SELECT value FROM meta WHERE key = 'corpus_relpos_cap'");
  ASSERT_TRUE(meta.ok() && meta->step().value());
  EXPECT_EQ(meta->text(0), "10");
}

// Three shards of the embedded corpus, their partials' paths.
std::vector<std::string> writeShards(const kbuild::CorpusBuildOptions& base, const fs::path& dir,
                                     bool split_scenes = false) {
  std::vector<std::string> paths;
  for (int k = 1; k <= 3; ++k) {
    kbuild::CorpusBuildOptions o = base;
    o.shard_index = k;
    o.shard_count = 3;
    o.split_scenes = split_scenes;
    paths.push_back((dir / ("shard" + std::to_string(k) + ".part")).string());
    kb::Status s = kbuild::buildPartial(o, paths.back());
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().message);
  }
  return paths;
}

TEST_F(BuildDeterminism, MergedShardsGiveTheSingleProcessKb) {
  auto single = options(freshKb("single.kb"));
  single.mining.relpos_cap = 50;  // below some keys' counts: the reservoirs must merge exactly
  ASSERT_TRUE(kbuild::buildPriors(single).ok());
  auto sharded = options(freshKb("sharded.kb"));
  sharded.mining.relpos_cap = 50;
  std::vector<std::string> parts = writeShards(sharded, dir_.path());
  std::swap(parts[0], parts[2]);  // any order
  auto merged = kbuild::mergePartials(parts, sharded);
  ASSERT_TRUE(merged.ok()) << merged.error().message;
  EXPECT_EQ(dump(single.kb_path), dump(sharded.kb_path));
}

// Shards that split every file's scenes (as MPI ranks do) merge to the single-process KB too:
// samples, counts, and each file reported once.
TEST_F(BuildDeterminism, ShardsSplittingScenesGiveTheSingleProcessKb) {
  auto single = options(freshKb("single.kb"));
  single.mining.relpos_cap = 50;
  single.replicate = 2;  // scenes split across replicas too
  ASSERT_TRUE(kbuild::buildPriors(single).ok());
  auto sharded = options(freshKb("split.kb"));
  sharded.mining.relpos_cap = 50;
  sharded.replicate = 2;
  std::vector<std::string> parts = writeShards(sharded, dir_.path(), /*split_scenes=*/true);
  auto merged = kbuild::mergePartials(parts, sharded);
  ASSERT_TRUE(merged.ok()) << merged.error().message;
  EXPECT_EQ(dump(single.kb_path), dump(sharded.kb_path));
}

// The compact form MPI ranks exchange carries a partial exactly: read back, it writes the
// same text partial as the one it was made from (samples, totals and all).
TEST_F(BuildDeterminism, TheCompactFormCarriesAPartialExactly) {
  auto o = options(freshKb("compact.kb"));
  o.mining.relpos_cap = 50;
  const std::string path = (dir_.path() / "one.part").string();
  ASSERT_TRUE(kbuild::buildPartial(o, path).ok());
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  auto part = kbuild::decodePartial(text.str(), path);
  ASSERT_TRUE(part.ok()) << part.error().message;
  ASSERT_GT(part->run.priors.state().relpos.size(), 0u);
  const std::string compact = kbuild::encodePartialCompact(part->header, part->run);
  EXPECT_LT(compact.size(), text.str().size());
  auto back = kbuild::decodePartialCompact(compact, "rank 1");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(kbuild::encodePartial(back->header, back->run), text.str());

  auto cut = kbuild::decodePartialCompact(compact.substr(0, compact.size() - 5), "rank 1");
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("rank 1: in the compact partial's samples: the partial is "
                                     "truncated"),
            std::string::npos)
      << cut.error().message;
  auto text_form = kbuild::decodePartialCompact(text.str(), "rank 1");
  ASSERT_FALSE(text_form.ok());
  EXPECT_NE(text_form.error().message.find("not a compact kbuild partial"), std::string::npos);
}

TEST_F(BuildDeterminism, AMissingShardIsNamed) {
  auto o = options(freshKb("missing.kb"));
  std::vector<std::string> parts = writeShards(o, dir_.path());
  parts.erase(parts.begin() + 1);
  auto merged = kbuild::mergePartials(parts, o);
  ASSERT_FALSE(merged.ok());
  EXPECT_NE(merged.error().message.find("shard 2 of 3 is missing"), std::string::npos)
      << merged.error().message;
}

// The embedded corpus's scene files split in two folders: the first `n` files, and the rest.
std::pair<std::string, std::string> splitCorpus(const fs::path& dir, size_t n) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(SCENESEER_DATA_DIR) / "scenes"))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  const fs::path a = dir / "corpus-a", b = dir / "corpus-b";
  fs::create_directories(a);
  fs::create_directories(b);
  for (size_t i = 0; i < files.size(); ++i)
    fs::copy_file(files[i], (i < n ? a : b) / files[i].filename());
  return {a.string(), b.string()};
}

TEST_F(BuildDeterminism, AddingACorpusGivesTheKbOfAFullBuild) {
  const auto [a, b] = splitCorpus(dir_.path(), 20);
  auto full = options(freshKb("full.kb"));
  full.inputs = {a, b};
  full.mining.relpos_cap = 50;  // below some keys' counts: the added samples must be re-chosen
  ASSERT_TRUE(kbuild::buildPriors(full).ok());
  auto first = options(freshKb("added.kb"));
  first.inputs = {a};
  first.mining.relpos_cap = 50;
  ASSERT_TRUE(kbuild::buildPriors(first).ok());
  const std::string before = dump(first.kb_path);
  auto added = kbuild::addCorpora({b}, options(first.kb_path));
  ASSERT_TRUE(added.ok()) << added.error().message;
  const std::string after = dump(first.kb_path);
  EXPECT_NE(before, after);
  EXPECT_EQ(dump(full.kb_path), after);
  // The same corpus twice is refused, naming it.
  auto again = kbuild::addCorpora({b}, options(first.kb_path));
  ASSERT_FALSE(again.ok());
  EXPECT_NE(again.error().message.find("already one of the corpora"), std::string::npos)
      << again.error().message;
}

TEST_F(BuildDeterminism, AddingToAKbWithoutMergeStateSaysToRebuildIt) {
  auto o = options(freshKb("no-state.kb"));  // models only: no priors, no merge state
  auto added = kbuild::addCorpora({(fs::path(SCENESEER_DATA_DIR) / "scenes").string()}, o);
  ASSERT_FALSE(added.ok());
  EXPECT_NE(added.error().message.find("holds no merge state"), std::string::npos)
      << added.error().message;
  {  // a KB written before the table existed
    auto db = kb::Database::open(o.kb_path, kb::Database::Mode::Create);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE((*db)->exec("DROP TABLE corpus_state").ok());
  }
  auto old = kbuild::addCorpora({(fs::path(SCENESEER_DATA_DIR) / "scenes").string()}, o);
  ASSERT_FALSE(old.ok());
  EXPECT_NE(old.error().message.find("holds no merge state"), std::string::npos)
      << old.error().message;
}

TEST(PartialFile, ADamagedOrTruncatedPartialIsRejectedNamingTheLine) {
  kbuild::MiningRun run{kbuild::PriorAccumulator{}};
  run.input_scenes = {0};
  const std::string text = kbuild::encodePartial({}, run);
  ASSERT_TRUE(kbuild::decodePartial(text, "p.part").ok());

  auto not_partial = kbuild::decodePartial("{\"hello\": 1}\n", "x.part");
  ASSERT_FALSE(not_partial.ok());
  EXPECT_NE(not_partial.error().message.find("x.part:1: not a kbuild partial"), std::string::npos);

  const std::string truncated =
      text.substr(0, text.rfind('\n', text.size() - 2) + 1);  // no end line
  auto cut = kbuild::decodePartial(truncated, "cut.part");
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("truncated"), std::string::npos) << cut.error().message;

  std::string out_of_range = text;
  const size_t at = out_of_range.find("\"t\":\"scene_types\"");
  ASSERT_NE(at, std::string::npos);
  const size_t line_start = out_of_range.rfind('\n', at) + 1;
  out_of_range.replace(line_start, out_of_range.find('\n', at) - line_start,
                       "{\"t\":\"scene_types\",\"v\":[[99,1]]}");
  auto range = kbuild::decodePartial(out_of_range, "range.part");
  ASSERT_FALSE(range.ok());  // an index past the string table
  EXPECT_NE(range.error().message.find("range.part:4: string index 99 out of range"),
            std::string::npos)
      << range.error().message;
}

}  // namespace
