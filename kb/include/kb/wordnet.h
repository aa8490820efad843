// WordNet 3.0 nouns for kbuild: lemmas of plurals, hypernym chains and synonyms.
//
// A thin wrapper over the C library of Debian's wordnet-dev (data in wordnet-base). The C
// library keeps its files and result buffers in globals and is not thread-safe, so every call
// goes through one process-wide mutex and every answer is cached; wn.h is included only in
// wordnet.cpp. Names use spaces ("coffee table"); WordNet's underscores never leave the file.
//
// For objects WordNet's first sense is often the wrong one (mug -> mugful, plate -> home
// plate, monitor -> proctor), so sense-dependent answers use the noun's preferred sense: the
// first sense of an artifact (lexicographer file noun.artifact, else any sense under
// artifact.n.01), else the first sense of a physical thing (food, plant, animal, person,
// object, substance), and the first sense only when there is none of these.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kb/result.h"

namespace kb {

/// One synset, in our spelling.
struct WordNetSynset {
  /// Its canonical name, WordNet's first word and that word's sense number: "sofa.n.01"
  /// (underscores, as WordNet spells it: "coffee_table.n.01").
  std::string name;
  /// The lexicographer file, e.g. "noun.artifact", "noun.food", "noun.person".
  std::string lexicographer_file;
  std::vector<std::string> words;  ///< "sofa", "couch", "lounge"
};

class WordNet {
 public:
  /// The process-wide instance. Opens the database on first use (WNSEARCHDIR, else the
  /// library's default /usr/share/wordnet). Error, every time, when the data files are
  /// missing: install wordnet-base. The pointer stays valid until the process ends.
  static kb::Result<WordNet*> instance();

  /// The base form of a noun: "chairs" -> "chair", "coffee tables" -> "coffee table",
  /// "shelves" -> "shelf"; a word already in base form returns itself when WordNet has it as a
  /// noun. Input is lower-cased and trimmed; nullopt when WordNet knows no such noun.
  std::optional<std::string> lemma(const std::string& noun) const;

  /// Lemmas up the hypernym tree from the noun's preferred sense (see the file comment):
  /// first the other words of the sense's own synset, then each hypernym synset's words in
  /// turn, following the first hypernym at each level, up to "entity". "couch" -> {"sofa",
  /// "lounge", "seat", "furniture", "piece of furniture", ...}. Empty for unknown nouns. The
  /// noun may be a plural; it is lemmatised first.
  std::vector<std::string> hypernymChain(const std::string& noun) const;

  /// The synsets behind hypernymChain(): the noun's preferred sense first, then its first
  /// hypernym at each level up to entity. Empty for unknown nouns.
  std::vector<WordNetSynset> hypernymSynsets(const std::string& noun) const;

  /// The synset a sense name ("television.n.03", any of its words) denotes, or nullopt when
  /// there is no such sense.
  std::optional<WordNetSynset> synset(const std::string& sense_name) const;

  /// The other words of the noun's preferred sense ("couch" -> {"sofa", "lounge"}).
  std::vector<std::string> synonyms(const std::string& noun) const;

  /// The preferred sense as "lemma.n.NN" ("xylophone.n.01"), or nullopt for unknown nouns.
  std::optional<std::string> senseName(const std::string& noun) const;

  /// True when WordNet has the word (or its base form) as a noun.
  bool isNoun(const std::string& word) const;

  WordNet(const WordNet&) = delete;
  WordNet& operator=(const WordNet&) = delete;

 private:
  WordNet() = default;
};

}  // namespace kb
