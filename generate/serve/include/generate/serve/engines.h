// The studio's engines: each is one open KB with its lexicon and parser. A KnowledgeBase may be
// used from one thread at a time (kb/knowledge_base.h), so the server opens a few of the same
// file and lets each be used by one request at a time; sessions are spread over them, so as
// many commands run at once as there are engines (one per core is the point).
#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "generate/lexicon.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate::serve {

struct Engine {
  std::unique_ptr<kb::KnowledgeBase> kb;
  std::unique_ptr<Lexicon> lexicon;
  std::unique_ptr<TextParser> parser;
  std::mutex mutex;  ///< Held by whoever uses kb (and so the editors bound to it).
};

class EnginePool {
 public:
  /// Opens `count` engines (at least 1) on the KB file. Errors: the KB or the lexicon cannot
  /// be loaded (the message is the first engine's).
  static kb::Result<std::unique_ptr<EnginePool>> open(const std::string& kb_path, int count);

  size_t size() const { return engines_.size(); }
  Engine& engine(size_t i) { return *engines_[i]; }
  /// The engine a new session is bound to: round robin.
  Engine& next() { return *engines_[next_++ % engines_.size()]; }
  const std::string& kbPath() const { return kb_path_; }

 private:
  std::string kb_path_;
  std::vector<std::unique_ptr<Engine>> engines_;
  std::atomic<size_t> next_{0};
};

}  // namespace generate::serve
