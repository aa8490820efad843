// Read-only access to a KB file: the taxonomy, the model library and its search, provenance.
//
// Opening checks the schema version and loads the taxonomy into memory (it is small and every
// query needs it); model records are read from SQLite on demand. One KnowledgeBase may be
// used from one thread at a time.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/model_record.h"
#include "kb/result.h"
#include "kb/taxonomy.h"

namespace kb {

class Database;
class Priors;

/// A model found by a keyword search, with the score it was ranked by (higher is better).
struct ModelHit {
  ModelRecord model;
  double score = 0;
};

/// Number of models whose category is this one (direct) or lies below it (total).
struct CategoryCount {
  std::string name;
  std::string parent;
  int depth = 0;
  int direct_models = 0;
  int total_models = 0;
};

/// A problem or note recorded by the import (see import_issues in schema/kb.sql).
struct RecordedIssue {
  std::string file, entry, message;
  int line = 0;
  bool skipped = false;
};

/// The model library as read once: records ordered by id and an index by id.
struct ModelSnapshot {
  std::vector<ModelRecord> records;
  std::unordered_map<std::string, size_t> by_id;
};

class KnowledgeBase {
 public:
  /// Opens a KB read-only and runs SQLite's quick_check over it. Errors: missing file, not a
  /// KB, a corrupted file (the message quotes SQLite and says to rebuild or restore it), or a
  /// schema version other than kSchemaVersion (the message says which versions and to rebuild
  /// with kbuild).
  static Result<std::unique_ptr<KnowledgeBase>> open(const std::string& path);
  ~KnowledgeBase();

  const std::string& path() const { return path_; }
  /// The folder holding the KB file; model mesh paths are relative to it.
  std::string folder() const;
  const Taxonomy& taxonomy() const { return taxonomy_; }

  /// A value from the meta table, or "" when absent.
  std::string meta(const std::string& key) const;

  /// One model by id; nullopt when there is none.
  Result<std::optional<ModelRecord>> model(const std::string& id) const;
  /// Every model, ordered by id, kept-out ones included.
  Result<std::vector<ModelRecord>> models() const;
  /// Models whose category is `category` or lies below it, ordered by id; not kept-out ones.
  Result<std::vector<ModelRecord>> modelsOfCategory(const std::string& category) const;

  /// Keyword search over names, tags, categories, colours and materials (FTS5). Words that
  /// name a category rank models of that category (and below) first; other words (colours,
  /// materials, tags) refine. Returns at most `limit` hits, best first; empty when nothing
  /// matches. Errors only for database failures.
  Result<std::vector<ModelHit>> searchModels(const std::string& query, int limit = 10) const;

  /// How many models the library holds.
  Result<int> modelCount() const;

  /// The full check behind `kb check`: SQLite's integrity_check of the file, then (when the
  /// file is sound) the KB's own rules: every model's category in the taxonomy, no surface or
  /// search row without its model, every mesh file present. Returns the problems found, one a
  /// line; empty when the KB is sound. Errors: no such file, not a KB of this schema.
  static Result<std::vector<std::string>> checkFile(const std::string& path);

  /// Every category in taxonomy order with its model counts (kept-out models not counted).
  Result<std::vector<CategoryCount>> categoryCounts() const;
  /// Everything the import recorded.
  Result<std::vector<RecordedIssue>> importIssues() const;

  /// The spatial priors (kb/priors.h), read on first use; empty when no corpus was mined.
  /// `k` is the backoff threshold of the first call.
  Result<const Priors*> priors(int k = 5) const;

 private:
  KnowledgeBase(std::string path, std::unique_ptr<Database> db);
  Status loadTaxonomy();
  Result<ModelRecord> readModel(const std::string& id) const;
  Result<std::vector<std::string>> checkRules() const;
  /// Every model record, read from the file once (the KB is open read-only, so the snapshot
  /// holds for the object's life); later calls share it.
  Result<std::shared_ptr<const ModelSnapshot>> snapshot() const;

  std::string path_;
  std::unique_ptr<Database> db_;
  Taxonomy taxonomy_;
  mutable std::unique_ptr<Priors> priors_;
  mutable std::mutex snapshot_mutex_;
  mutable std::shared_ptr<const ModelSnapshot> snapshot_;
};

}  // namespace kb
