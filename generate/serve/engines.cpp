// EnginePool::open(): the same KB file opened `count` times, each with its own lexicon.
#include "generate/serve/engines.h"

#include <algorithm>

namespace generate::serve {

kb::Result<std::unique_ptr<EnginePool>> EnginePool::open(const std::string& kb_path, int count) {
  auto pool = std::make_unique<EnginePool>();
  pool->kb_path_ = kb_path;
  for (int i = 0; i < std::max(1, count); ++i) {
    auto engine = std::make_unique<Engine>();
    auto opened = kb::KnowledgeBase::open(kb_path);
    if (!opened) return opened.error();
    engine->kb = std::move(opened).value();
    auto lexicon = makeStandardLexicon(engine->kb->taxonomy(), defaultLexiconPaths());
    if (!lexicon) return lexicon.error();
    engine->lexicon = std::move(lexicon).value();
    engine->parser = std::make_unique<TextParser>(*engine->lexicon);
    pool->engines_.push_back(std::move(engine));
  }
  return pool;
}

}  // namespace generate::serve
