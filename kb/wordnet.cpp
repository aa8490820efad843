// WordNet wrapper: the only file that includes <wn.h>.
//
// The C library reads its files through globals and returns pointers into static buffers,
// so one mutex serialises every call into it, and every public answer is cached (the importer
// asks about the same few hundred nouns again and again). Synsets are read by offset with
// read_synset() and freed at once; nothing of the library's types escapes this file.
#include "kb/wordnet.h"

#include <wn.h>

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <set>
#include <unordered_map>
#include <vector>

namespace kb {

namespace {

// One lock for the whole C library (it is not thread-safe) and for the caches below.
std::mutex& libraryMutex() {
  static std::mutex mutex;
  return mutex;
}

// Keeps the library's messages off stderr: libraries here never print.
int silentMessage(char*) { return -1; }

// Lower case, trimmed, inner whitespace runs as one underscore (WordNet's spelling).
std::string toWordNetSpelling(const std::string& text) {
  std::string out;
  bool pending_space = false;
  for (unsigned char c : text) {
    if (std::isspace(c) || c == '_') {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out += '_';
    pending_space = false;
    out += static_cast<char>(std::tolower(c));
  }
  return out;
}

// WordNet's spelling back to ours: underscores as spaces, lower case.
std::string fromWordNetSpelling(const char* word) {
  std::string out;
  for (const char* p = word; *p; ++p) {
    char c = *p;
    if (c == '_') c = ' ';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// A synset read from the data file, reduced to what this file needs.
struct SynsetData {
  long offset = 0;
  std::vector<std::string> words;  // our spelling
  std::string first_word;          // WordNet's spelling of the first word, lower case
  std::string lexicographer_file;  // "noun.artifact"
  std::vector<long> hypernyms;     // hypernym offsets, in file order
  bool instance = false;           // a named individual ("Chevrolet" the person), not a kind
};

// A sense: the synset offset and its 1-based sense number for the looked-up word.
struct Sense {
  long offset = 0;
  int number = 0;
};

// Everything below runs with libraryMutex() held.
class Database {
 public:
  bool open() {
    if (opened_) return true;
    display_message = silentMessage;
    if (wninit() != 0 || !OpenDB) return false;
    opened_ = true;
    // artifact.n.01, the root of the senses preferred for objects.
    auto senses = sensesOf("artifact");
    if (!senses.empty()) artifact_offset_ = senses.front().offset;
    return true;
  }

  // The senses of a noun in WordNet's order; empty when it is not in index.noun.
  std::vector<Sense> sensesOf(const std::string& spelling) {
    std::vector<Sense> out;
    if (spelling.empty() || spelling.size() >= WORDBUF) return out;
    std::vector<char> buffer(spelling.begin(), spelling.end());
    buffer.push_back('\0');
    IndexPtr index = index_lookup(buffer.data(), NOUN);
    if (index == nullptr) return out;
    for (int i = 0; i < index->off_cnt; ++i) {
      out.push_back({static_cast<long>(index->offset[i]), i + 1});
    }
    free_index(index);
    return out;
  }

  const SynsetData& synset(long offset) {
    auto found = synsets_.find(offset);
    if (found != synsets_.end()) return found->second;
    SynsetData data;
    data.offset = offset;
    char empty[] = "";
    SynsetPtr s = read_synset(NOUN, offset, empty);
    if (s != nullptr) {
      for (int i = 0; i < s->wcount; ++i) data.words.push_back(fromWordNetSpelling(s->words[i]));
      if (s->wcount > 0) data.first_word = toWordNetSpelling(s->words[0]);
      if (s->fnum >= 0 && s->fnum <= MAXFNUM && lexfiles[s->fnum] != nullptr) {
        data.lexicographer_file = lexfiles[s->fnum];
      }
      for (int i = 0; i < s->ptrcount; ++i) {
        if (s->ppos[i] != NOUN) continue;
        if (s->ptrtyp[i] == HYPERPTR) data.hypernyms.push_back(s->ptroff[i]);
        if (s->ptrtyp[i] == INSTANCE) data.instance = true;
      }
      free_synset(s);
    }
    return synsets_.emplace(offset, std::move(data)).first->second;
  }

  // True when artifact.n.01 is among the synset's hypernyms (any path), or is the synset.
  bool underArtifact(long offset) {
    auto found = under_artifact_.find(offset);
    if (found != under_artifact_.end()) return found->second;
    bool result = false;
    std::vector<long> todo{offset};
    std::set<long> seen;
    while (!todo.empty() && !result) {
      long current = todo.back();
      todo.pop_back();
      if (!seen.insert(current).second || seen.size() > 500) continue;
      if (current == artifact_offset_) result = true;
      for (long up : synset(current).hypernyms) todo.push_back(up);
    }
    under_artifact_[offset] = result;
    return result;
  }

  // The sense that most likely names a thing in a room: the first from the artifact
  // lexicographer file ("television" the set, not the broadcasting, which also lies under
  // artifact through "medium"), else the first under artifact.n.01, else the first from a
  // file of physical things (food, plants, animals, people, objects: "lettuce" the leaves, not
  // the slang for money), else the first. Senses naming individuals (proper nouns such as
  // "Barnum" the showman) are never kinds of object and are skipped.
  std::optional<Sense> preferredSense(const std::string& spelling) {
    std::vector<Sense> senses;
    for (const Sense& sense : sensesOf(spelling)) {
      if (!synset(sense.offset).instance) senses.push_back(sense);
    }
    if (senses.empty()) return std::nullopt;
    for (const Sense& sense : senses) {
      if (synset(sense.offset).lexicographer_file == "noun.artifact") return sense;
    }
    for (const Sense& sense : senses) {
      if (underArtifact(sense.offset)) return sense;
    }
    for (const Sense& sense : senses) {
      const std::string& file = synset(sense.offset).lexicographer_file;
      for (const char* physical : {"noun.food", "noun.plant", "noun.animal", "noun.person",
                                   "noun.object", "noun.substance"}) {
        if (file == physical) return sense;
      }
    }
    return senses.front();
  }

  // "firstword.n.NN": the synset's first word and the synset's sense number for it.
  std::string canonicalName(long offset) {
    const SynsetData& data = synset(offset);
    int number = 0;
    for (const Sense& sense : sensesOf(data.first_word)) {
      if (sense.offset == offset) number = sense.number;
    }
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, ".n.%02d", number);
    return data.first_word + suffix;
  }

  // The synset of "lemma.n.N", or nullopt.
  std::optional<long> senseOffset(const std::string& sense_name) {
    size_t dot = sense_name.rfind(".n.");
    if (dot == std::string::npos || dot == 0) return std::nullopt;
    int number = std::atoi(sense_name.c_str() + dot + 3);
    for (const Sense& sense : sensesOf(toWordNetSpelling(sense_name.substr(0, dot)))) {
      if (sense.number == number) return sense.offset;
    }
    return std::nullopt;
  }

  // morphstr's first base form, or the word itself when it is a noun, or nullopt.
  std::optional<std::string> baseForm(const std::string& spelling) {
    if (spelling.empty() || spelling.size() >= WORDBUF) return std::nullopt;
    std::vector<char> buffer(spelling.begin(), spelling.end());
    buffer.push_back('\0');
    if (const char* base = morphstr(buffer.data(), NOUN); base != nullptr) {
      return toWordNetSpelling(base);
    }
    if (!sensesOf(spelling).empty()) return spelling;
    return std::nullopt;
  }

 private:
  bool opened_ = false;
  long artifact_offset_ = -1;
  std::unordered_map<long, SynsetData> synsets_;
  std::unordered_map<long, bool> under_artifact_;
};

Database& database() {
  static Database db;
  return db;
}

// Per-noun answers, keyed by WordNet spelling.
struct NounAnswers {
  std::optional<std::string> lemma;  // WordNet spelling
  bool has_sense = false;
  Sense sense;
  std::vector<std::string> synonyms;
  std::vector<std::string> chain;
  std::vector<long> chain_offsets;  // the preferred sense, then its first hypernyms
};

std::unordered_map<std::string, NounAnswers>& answerCache() {
  static std::unordered_map<std::string, NounAnswers> cache;
  return cache;
}

// The cached answers for a noun. Caller holds libraryMutex().
const NounAnswers& answersFor(const std::string& noun) {
  std::string spelling = toWordNetSpelling(noun);
  auto& cache = answerCache();
  auto found = cache.find(spelling);
  if (found != cache.end()) return found->second;

  Database& db = database();
  NounAnswers answers;
  answers.lemma = db.baseForm(spelling);
  if (answers.lemma) {
    if (auto sense = db.preferredSense(*answers.lemma)) {
      answers.has_sense = true;
      answers.sense = *sense;
      std::string self = fromWordNetSpelling(answers.lemma->c_str());
      // Own synset first, then up the first hypernym at each level.
      std::set<std::string> emitted{self};
      std::set<long> visited;
      long offset = sense->offset;
      bool own = true;
      while (visited.insert(offset).second && visited.size() < 64) {
        answers.chain_offsets.push_back(offset);
        const SynsetData& s = db.synset(offset);
        for (const std::string& word : s.words) {
          if (own && word != self) answers.synonyms.push_back(word);
          if (emitted.insert(word).second) answers.chain.push_back(word);
        }
        own = false;
        if (s.hypernyms.empty()) break;
        offset = s.hypernyms.front();
      }
    }
  }
  return cache.emplace(spelling, std::move(answers)).first->second;
}

// Caller holds libraryMutex().
WordNetSynset describe(long offset) {
  Database& db = database();
  const SynsetData& data = db.synset(offset);
  return {db.canonicalName(offset), data.lexicographer_file, data.words};
}

}  // namespace

kb::Result<WordNet*> WordNet::instance() {
  std::lock_guard<std::mutex> lock(libraryMutex());
  static WordNet* wordnet = nullptr;
  if (wordnet != nullptr) return wordnet;
  if (!database().open()) {
    const char* dir = std::getenv("WNSEARCHDIR");
    return kb::fail(std::string("cannot open the WordNet database in ") +
                    (dir ? dir : "/usr/share/wordnet") +
                    ": install the wordnet-base package or set WNSEARCHDIR");
  }
  wordnet = new WordNet();  // lives for the process, like the library's own globals
  return wordnet;
}

std::optional<std::string> WordNet::lemma(const std::string& noun) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  const NounAnswers& answers = answersFor(noun);
  if (!answers.lemma) return std::nullopt;
  return fromWordNetSpelling(answers.lemma->c_str());
}

std::vector<std::string> WordNet::hypernymChain(const std::string& noun) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  return answersFor(noun).chain;
}

std::vector<WordNetSynset> WordNet::hypernymSynsets(const std::string& noun) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  std::vector<WordNetSynset> out;
  for (long offset : answersFor(noun).chain_offsets) out.push_back(describe(offset));
  return out;
}

std::optional<WordNetSynset> WordNet::synset(const std::string& sense_name) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  std::optional<long> offset = database().senseOffset(sense_name);
  if (!offset) return std::nullopt;
  return describe(*offset);
}

std::vector<std::string> WordNet::synonyms(const std::string& noun) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  return answersFor(noun).synonyms;
}

std::optional<std::string> WordNet::senseName(const std::string& noun) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  const NounAnswers& answers = answersFor(noun);
  if (!answers.has_sense) return std::nullopt;
  char number[16];
  std::snprintf(number, sizeof number, ".n.%02d", answers.sense.number);
  return *answers.lemma + number;
}

bool WordNet::isNoun(const std::string& word) const {
  std::lock_guard<std::mutex> lock(libraryMutex());
  return answersFor(word).has_sense;
}

}  // namespace kb
