// The WordNet wrapper against Debian's wordnet-base: lemmas, artifact-first senses, chains.
#include "kb/wordnet.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <thread>

#include "kb/taxonomy_file.h"

namespace kb {
using kb::WordNet;
using kb::WordNetSynset;
namespace {

const WordNet* wordNetOrNull() {
  auto wn = WordNet::instance();
  return wn.ok() ? wn.value() : nullptr;
}

#define REQUIRE_WORDNET(wn)            \
  const WordNet* wn = wordNetOrNull(); \
  if (wn == nullptr) GTEST_SKIP() << "SKIPPED: WordNet data absent (install wordnet-base)"

bool contains(const std::vector<std::string>& words, const std::string& word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

TEST(WordNet, LemmatisesPluralsIncludingCompounds) {
  REQUIRE_WORDNET(wn);
  EXPECT_EQ(wn->lemma("chairs"), "chair");
  EXPECT_EQ(wn->lemma("Coffee Tables"), "coffee table");
  EXPECT_EQ(wn->lemma("shelves"), "shelf");
  EXPECT_EQ(wn->lemma("mice"), "mouse");
  EXPECT_EQ(wn->lemma("chair"), "chair");
  EXPECT_FALSE(wn->lemma("nightstand"));  // missing from WordNet 3.0
  EXPECT_FALSE(wn->lemma("qwertyuiop"));
}

TEST(WordNet, PrefersTheArtifactSense) {
  REQUIRE_WORDNET(wn);
  // First senses: mug -> face, monitor -> person; the artifact senses are the objects.
  EXPECT_TRUE(contains(wn->hypernymChain("mug"), "container"));
  EXPECT_TRUE(contains(wn->hypernymChain("monitor"), "artifact"));
  EXPECT_TRUE(contains(wn->hypernymChain("mouse"), "computer mouse"));
  EXPECT_EQ(wn->senseName("xylophone"), "xylophone.n.01");
}

TEST(WordNet, HypernymChainClimbsFromSynonymsToEntity) {
  REQUIRE_WORDNET(wn);
  std::vector<std::string> chain = wn->hypernymChain("couch");
  ASSERT_FALSE(chain.empty());
  EXPECT_EQ(chain.front(), "sofa");
  EXPECT_TRUE(contains(chain, "seat"));
  EXPECT_TRUE(contains(chain, "furniture"));
  EXPECT_EQ(chain.back(), "entity");
  EXPECT_FALSE(contains(chain, "couch"));
  EXPECT_TRUE(contains(wn->hypernymChain("coffee tables"), "table"));
  EXPECT_TRUE(wn->hypernymChain("qwertyuiop").empty());
}

TEST(WordNet, SynonymsShareTheSense) {
  REQUIRE_WORDNET(wn);
  EXPECT_TRUE(contains(wn->synonyms("couch"), "sofa"));
  EXPECT_TRUE(contains(wn->synonyms("tv"), "television"));
  EXPECT_TRUE(wn->synonyms("qwertyuiop").empty());
}

TEST(WordNet, KnowsNounsButNotProperNamesOnly) {
  REQUIRE_WORDNET(wn);
  EXPECT_TRUE(wn->isNoun("lamp"));
  EXPECT_TRUE(wn->isNoun("lamps"));
  EXPECT_FALSE(wn->isNoun("qwertyuiop"));
  EXPECT_FALSE(wn->isNoun("barnum"));  // only the showman, an individual
}

TEST(WordNet, PrefersTheSenseFromTheArtifactFile) {
  REQUIRE_WORDNET(wn);
  std::vector<WordNetSynset> tv = wn->hypernymSynsets("television");
  ASSERT_FALSE(tv.empty());
  EXPECT_EQ(tv.front().lexicographer_file, "noun.artifact");  // not the broadcasting
  std::vector<WordNetSynset> lettuce = wn->hypernymSynsets("lettuce");
  ASSERT_FALSE(lettuce.empty());
  EXPECT_NE(lettuce.front().lexicographer_file, "noun.possession");  // not slang for money
}

TEST(WordNet, NamesSynsetsByTheirFirstWord) {
  REQUIRE_WORDNET(wn);
  std::optional<WordNetSynset> tv = wn->synset("television.n.03");
  ASSERT_TRUE(tv);
  EXPECT_EQ(tv->name, "television_receiver.n.01");
  EXPECT_EQ(tv->lexicographer_file, "noun.artifact");
  EXPECT_TRUE(contains(tv->words, "tv set"));
  std::optional<WordNetSynset> sofa = wn->synset("couch.n.01");
  ASSERT_TRUE(sofa);
  EXPECT_EQ(sofa->name, "sofa.n.01");
  EXPECT_FALSE(wn->synset("sofa.n.99"));
  EXPECT_FALSE(wn->synset("qwertyuiop.n.01"));
  EXPECT_FALSE(wn->synset("sofa"));
  std::vector<WordNetSynset> chain = wn->hypernymSynsets("couches");
  ASSERT_GE(chain.size(), 3u);
  EXPECT_EQ(chain[0].name, "sofa.n.01");
  EXPECT_EQ(chain.back().name, "entity.n.01");
}

TEST(WordNet, EveryCuratedSenseExistsAndNamesOneCategory) {
  REQUIRE_WORDNET(wn);
  auto taxonomy = kb::loadTaxonomyFile(std::string(SCENESEER_DATA_DIR) + "/taxonomy.tsv");
  ASSERT_TRUE(taxonomy.ok()) << taxonomy.error().message;
  std::map<std::string, std::string> owner;
  int senses = 0;
  for (const kb::CategoryInfo* info : taxonomy->topologicalOrder()) {
    if (info->wordnet.empty()) continue;
    ++senses;
    std::optional<WordNetSynset> synset = wn->synset(info->wordnet);
    ASSERT_TRUE(synset) << info->name << ": " << info->wordnet;
    auto [at, fresh] = owner.emplace(synset->name, info->name);
    EXPECT_TRUE(fresh) << info->name << " and " << at->second << " share " << synset->name;
  }
  EXPECT_GT(senses, 200);
}

TEST(WordNet, ServesThreadsConcurrently) {
  REQUIRE_WORDNET(wn);
  std::vector<std::thread> threads;
  std::vector<int> found(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (const char* word : {"chairs", "tables", "lamps", "beds", "sofas", "mugs", "vases"}) {
        if (wn->lemma(word) && !wn->hypernymChain(word).empty()) ++found[t];
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(found, std::vector<int>(4, 7));
}

}  // namespace
}  // namespace kb
