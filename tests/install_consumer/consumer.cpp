// The install consumer: calls kb's API through the installed headers and archive. Reads the
// installed taxonomy (the package's SceneSeer_DATA_DIR), resolves a synonym through it, checks
// the library's version, and opens a KB when one is given.
//   consumer VERSION [KB]     exit 0 when every check holds, 1 with the failed one on stderr
#include <cstdio>
#include <filesystem>
#include <string>

#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/taxonomy_file.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: consumer VERSION [KB]\n");
    return 2;
  }
  if (kb::projectVersion() != argv[1]) {
    std::fprintf(stderr, "consumer: library version %s, expected %s\n",
                 kb::projectVersion().c_str(), argv[1]);
    return 1;
  }
  auto taxonomy = kb::loadTaxonomyFile(std::string(CONSUMER_DATA_DIR) + "/taxonomy.tsv");
  if (!taxonomy) {
    std::fprintf(stderr, "consumer: %s\n", taxonomy.error().message.c_str());
    return 1;
  }
  auto sofa = taxonomy->resolve("couch");
  if (!sofa || *sofa != "sofa") {
    std::fprintf(stderr, "consumer: 'couch' resolved to '%s', not 'sofa'\n",
                 sofa ? sofa->c_str() : "(nothing)");
    return 1;
  }
  std::printf("taxonomy: %zu categories; couch is %s\n", taxonomy->size(), sofa->c_str());
  if (argc > 2 && std::filesystem::exists(argv[2])) {
    auto opened = kb::KnowledgeBase::open(argv[2]);
    if (!opened) {
      std::fprintf(stderr, "consumer: %s\n", opened.error().message.c_str());
      return 1;
    }
    auto count = (*opened)->modelCount();
    if (!count) {
      std::fprintf(stderr, "consumer: %s\n", count.error().message.c_str());
      return 1;
    }
    std::printf("KB %s: %d models\n", argv[2], *count);
  }
  return 0;
}
