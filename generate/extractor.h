// The extractor: the items of each sentence (chunker.h) into template objects, constraints
// and operations, private to the generate library (see text_parser.h and docs/parser.md).
//
// One Extractor reads a whole text, sentence by sentence, so that one discourse registry
// serves every sentence ("the plate" and "it" find the object named before). Its member
// functions live in one file per phase: extract_clauses.cpp (clause splitting),
// extract_mentions.cpp (mentions and their phrases), extract_discourse.cpp (the registry),
// extract_relations.cpp (phrases into constraints), extract_description.cpp and
// extract_command.cpp (the two kinds of clause), extract_report.cpp (what was not used).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "chunker.h"
#include "generate/lexicon.h"
#include "generate/parsed_text.h"
#include "generate/tokenizer.h"

namespace generate {

struct Mention;

// A spatial phrase after a mention and the mentions it names.
struct Attach {
  PhraseEntry entry;
  std::string words;             // the phrase as written
  std::vector<Mention> objects;  // 0 (no object), 1, or 2 ("between X and Y")
  std::string part;              // "second shelf" in "on the second shelf of the bookcase"
  std::string direction;         // the same words read as a move direction ("to the left")
  int token = 0;                 // first token of the phrase
  int token_end = 0;
};

struct Mention {
  int item = -1;
  NounPhrase np;
  bool pronoun = false;
  std::string pronoun_word;
  std::vector<Attach> attaches;
  bool placed_by_participle = false;  ///< "a TV mounted on the wall": put somewhere of its own.
  std::vector<Mention> with_items;
  bool with_each = false;  // ", each with Y": one Y (or the count given) per instance
  std::vector<Mention> of_items;
  std::string id;  // set when materialised
};

// Clause context for pronouns and "on top".
struct Context {
  std::string with_head;
  std::string subject;
  std::string exclude;             // the object a pronoun cannot be (the one the phrase is about)
  std::vector<std::string> group;  // the clause's subjects so far ("each other")
};

inline bool isSupportRelation(Relation r) {
  return r == Relation::On || r == Relation::Under || r == Relation::Inside ||
         r == Relation::Above || r == Relation::OnWall || r == Relation::AgainstWall;
}

class Extractor {
 public:
  Extractor(const Lexicon& lexicon, ParsedText& out) : lexicon_(lexicon), out_(out) {}

  /// Reads one sentence's items. Returns an error message for unsupported commands.
  std::string sentence(const std::vector<Token>& tokens, std::vector<Item> items, int index);
  /// Writes the registry's template objects into the result, in order of first mention.
  void finish();

 private:
  // extract_discourse.cpp
  ObjectSpec* object(const std::string& id);
  void refresh(ObjectSpec& spec);
  void touch(const std::string& id);
  bool compatible(const ObjectSpec& existing, const NounPhrase& np) const;
  // The object a noun phrase denotes: an earlier one for definite phrases that match one,
  // else a new one. `in_template`: a new object belongs to the description.
  // `exclude`: an object the phrase cannot be (the subject of the relation it is the object of).
  std::string materialise(const NounPhrase& np, bool definite, bool in_template,
                          const std::string& exclude = "");
  void markTemplate(const std::string& id);
  std::string lastObject(bool plural, const std::string& exclude = "");
  // The object of a mention, or "" when it names none (unknown head, scene, wall...).
  std::string resolve(Mention& m, const Context& context, bool in_template,
                      bool force_definite = false);

  // extract_clauses.cpp
  std::vector<std::pair<int, int>> clauses();
  std::string clause(int b, int e);
  std::string clauseText(int b, int e) const;

  // extract_mentions.cpp
  bool isMentionStart(int p, int e) const;
  std::optional<Mention> mention(int& p, int e, bool allow_with, bool allow_spatial);
  std::vector<Mention> list(int& p, int e, bool allow_with, bool allow_spatial);
  // A spatial phrase at p and its objects. False (p unchanged) when it needs an object and
  // none follows.
  bool spatial(int& p, int e, Attach& attach);
  static std::string ordinalWord(const std::string& ordinal);

  // extract_relations.cpp
  void addConstraint(std::vector<Constraint>& list, Relation relation, const std::string& a,
                     const std::string& b, const std::string& part = "");
  // Is this category floor furniture, which "X with Y" does not put on X?
  bool standsOnFloor(const std::string& category) const;
  bool isContainer(const std::string& category) const;
  // The relation "head with item" states.
  std::optional<Relation> withRelation(const std::string& head, const std::string& item);
  // Applies a spatial phrase to the object `a`. Returns true when it stated a support.
  bool apply(const std::string& a, Attach& attach, const Context& context,
             std::vector<Constraint>& out, bool in_template, bool command_goal = false);
  void reciprocal(const std::string& a, const Attach& attach, const Context& context,
                  std::vector<Constraint>& out);
  void eachSide(const std::string& a, const std::string& b, std::vector<Constraint>& out);
  // "a bowl of fruit": fruit (an object) inside the bowl; "a bottle of wine": contents.
  void readOf(Mention& m, std::vector<Constraint>& out, bool in_template);
  std::string itemWords(int item) const;
  void consumeWords(int item);

  // extract_description.cpp
  // Reads a mention of a description: its object, its phrases, its "with" list, its "of".
  std::string readMention(Mention& m, const Context& context, std::vector<Constraint>& out);
  void applyDescription(const std::string& id, Attach& attach, const Context& context,
                        std::vector<Constraint>& out);
  void readWith(const std::string& head, std::vector<Mention>& items, std::vector<Constraint>& out,
                bool each = false);
  void distribute(const std::string& id, const std::string& over);
  void description(int p, int e);
  std::vector<Attach> readFronted(int& p, int e);
  void applyFronted(std::vector<Attach>& fronted, const std::vector<std::string>& ids);
  void readPredicate(int& p, int e, std::vector<std::string>& ids);
  void readLeftovers(int p, int e, std::vector<std::string>& ids);
  static void mergeAttributes(Attributes& into, const Attributes& from);

  // extract_command.cpp
  // The spec of a command's object: resolved against the text's objects when definite.
  std::string commandObject(Mention& m, bool definite, bool allow_selection);
  std::string command(int p, int e);
  void applyGoal(Operation& op, const std::string& id, Attach& attach, const Context& context);
  void replacement(Operation& op, int& p, int e);
  void readWithCommand(const std::string& head, std::vector<Mention>& items, Operation& op);
  // "by 2", "by 50 cm", "2 times", "by half". Returns false when nothing was read.
  bool readAmount(Operation& op, int& p, int e);

  // extract_capacity.cpp: "for two people", "a table for six".
  struct Capacity {
    int people = 0;
    int item = -1;         // the table's item in its sentence, until resolved
    std::string table_id;  // the table it is for, or empty for the room
    std::string words;
  };
  void readCapacity();
  void resolveCapacity();
  void seatPeople();
  std::string ensure(const std::string& category, int n);

  // extract_report.cpp
  void addUnused(int begin, int end, const std::string& reason,
                 std::vector<std::string> suggestions);
  void reportUnconsumed();
  // Every noun phrase naming a known thing that no reading used goes into the template (in a
  // description) or is reported; then one MentionRecord per such phrase.
  void accountForMentions();
  std::vector<std::string> suggest(const std::string& word) const;
  void recordItem(const Mention& m);
  // What a pronoun may stand for: one object ("it"), any ("them"), the members of a group
  // ("both", "each one", "the other one").
  enum class PronounKind { Single, Plural, Member };
  static PronounKind pronounKind(const std::string& word);
  // "each chair", "every table", "each one": one of whatever it is told about per instance.
  static bool distributive(const Mention& m);
  void reportStyleWords(const NounPhrase& np);

  const Lexicon& lexicon_;
  ParsedText& out_;
  const std::vector<Token>* tokens_ = nullptr;
  std::vector<Item> items_;
  std::vector<bool> consumed_;
  int sentence_ = 0;
  std::vector<ObjectSpec> objects_;
  std::vector<bool> in_template_;
  std::vector<std::string> recent_;
  std::vector<std::string> pending_of_;
  std::set<std::pair<int, int>> contents_items_;
  std::string previous_subject_;
  std::vector<std::string> item_object_;  // per item of the sentence: the object it became
  bool description_clause_ = false;       // the sentence has a description clause
  int with_depth_ = 0;                    // how many "with" lists are being read
  std::vector<Capacity> capacity_;        // "for two people", in text order
};

}  // namespace generate
