// Model keyword search: SQLite FTS5 (BM25) re-ranked with the taxonomy.
//
// BM25 alone ranks "Wall lamp artwork" close to "Lamp" for the query "lamp". The re-ranking
// finds the longest word sequence of the query that names a category ("coffee table",
// "lamp") and puts models of that category or below first; the remaining words (colours,
// materials, tags) add to the score when the model has them. Candidates come from an OR
// query so that a model matching only some words can still be found.
#include <algorithm>
#include <cctype>
#include <unordered_set>

#include "kb/json_lists.h"
#include "kb/knowledge_base.h"
#include "kb/sqlite_db.h"

namespace kb {

namespace {

std::vector<std::string> queryWords(const std::string& query) {
  std::vector<std::string> words;
  std::string word;
  for (char c : query) {
    unsigned char u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || u >= 0x80) {
      word += static_cast<char>(std::tolower(u));
    } else if (!word.empty()) {
      words.push_back(std::move(word));
      word.clear();
    }
  }
  if (!word.empty()) words.push_back(std::move(word));
  return words;
}

// The category a phrase names, trying simple English plural endings.
std::optional<std::string> resolvePhrase(const Taxonomy& taxonomy, const std::string& phrase) {
  if (auto c = taxonomy.resolve(phrase)) return c;
  for (const char* ending : {"es", "s"}) {
    std::string e(ending);
    if (phrase.size() > e.size() + 2 && phrase.compare(phrase.size() - e.size(), e.size(), e) == 0) {
      if (auto c = taxonomy.resolve(phrase.substr(0, phrase.size() - e.size()))) return c;
    }
  }
  return std::nullopt;
}

struct CategoryPhrase {
  std::string category;
  size_t begin = 0, end = 0;  // word range [begin, end)
};

// The longest run of words that names a category; ties go to the rightmost (the head noun).
std::optional<CategoryPhrase> findCategoryPhrase(const Taxonomy& taxonomy,
                                                 const std::vector<std::string>& words) {
  for (size_t len = words.size(); len >= 1; --len) {
    for (size_t begin = words.size() - len + 1; begin-- > 0;) {
      std::string phrase;
      for (size_t i = begin; i < begin + len; ++i) phrase += (i > begin ? " " : "") + words[i];
      if (auto c = resolvePhrase(taxonomy, phrase)) return CategoryPhrase{*c, begin, begin + len};
    }
  }
  return std::nullopt;
}

}  // namespace

Result<std::vector<ModelHit>> KnowledgeBase::searchModels(const std::string& query,
                                                          int limit) const {
  std::vector<std::string> words = queryWords(query);
  if (words.empty() || limit <= 0) return std::vector<ModelHit>();
  std::optional<CategoryPhrase> phrase = findCategoryPhrase(taxonomy_, words);

  // Candidates: any word, each quoted so that FTS syntax in the query cannot break it.
  std::string match;
  for (const std::string& w : words) match += (match.empty() ? "\"" : " OR \"") + w + "\"";
  auto stmt = db_->prepare(
      "SELECT s.id, bm25(model_search, 0.0, 4.0, 6.0, 3.0, 1.0, 3.0, 3.0), m.category, "
      "m.colours, m.materials FROM model_search s JOIN models m ON m.id = s.id "
      "WHERE model_search MATCH ? AND m.fit != 'kept out' ORDER BY bm25(model_search, 0.0, 4.0, 6.0, 3.0, 1.0, 3.0, 3.0) "
      "LIMIT 500");
  if (!stmt) return stmt.error();
  stmt->bind(1, match);

  struct Candidate {
    std::string id;
    double score;
  };
  std::vector<Candidate> candidates;
  for (auto row = stmt->step(); ; row = stmt->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    double score = -stmt->real(1);  // bm25: lower is better
    const std::string category = stmt->text(2);
    if (phrase && taxonomy_.isA(category, phrase->category)) {
      score += 10.0;
      if (category == phrase->category) score += 1.0;
    }
    std::vector<std::string> colours = wordsFromJson(stmt->text(3));
    std::vector<std::string> materials = wordsFromJson(stmt->text(4));
    for (size_t i = 0; i < words.size(); ++i) {
      if (phrase && i >= phrase->begin && i < phrase->end) continue;
      if (std::find(colours.begin(), colours.end(), words[i]) != colours.end()) score += 3.0;
      if (std::find(materials.begin(), materials.end(), words[i]) != materials.end()) score += 3.0;
    }
    candidates.push_back({stmt->text(0), score});
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.score != b.score) return a.score > b.score;
    return a.id < b.id;
  });

  std::vector<ModelHit> hits;
  for (const Candidate& c : candidates) {
    if (static_cast<int>(hits.size()) >= limit) break;
    auto m = readModel(c.id);
    if (!m) return m.error();
    hits.push_back({std::move(m).value(), c.score});
  }
  return hits;
}

}  // namespace kb
