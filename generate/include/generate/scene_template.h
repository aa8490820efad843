// The scene template: what a description says about a scene, before any inference.
//
// Objects (a category from the KB taxonomy, how many, attributes), constraints between them in
// the relation vocabulary of the evaluation (../shared/design/metrics.md), the scene type when
// one is named, and every word the parser could not use. Plain structs with no behaviour, so
// that the parser, the JSON writer, the scene generator and the tests share one format.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace generate {

/// The spatial relations a template or an operation may state. The names (relationName) are
/// the evaluation's: on, under, above, inside, next_to, near, left_of, right_of, in_front_of,
/// behind, facing, around, against_wall, on_wall. The last two take no second object.
enum class Relation {
  On,
  Under,
  Above,
  Inside,
  NextTo,
  Near,
  LeftOf,
  RightOf,
  InFrontOf,
  Behind,
  Facing,
  Around,
  AgainstWall,
  OnWall,
};

/// The evaluation's spelling of a relation ("next_to").
const char* relationName(Relation relation);
/// The relation a name denotes, or nullopt for names outside the vocabulary.
std::optional<Relation> relationFromName(const std::string& name);
/// True for against_wall and on_wall, which relate an object to the room, not to an object.
bool isUnary(Relation relation);

/// How many instances: exactly `n`, or at least `n` when `at_least` ("some books" -> >= 2).
struct Count {
  int n = 1;
  bool at_least = false;
  bool operator==(const Count&) const = default;
};

/// Words that qualify an object. Colour and material are canonical words (data/colours.tsv,
/// data/materials.tsv: "wooden" -> "wood"); size is "big" or "small"; modifiers are the other
/// words written before the noun ("round", "vintage"), in text order.
struct Attributes {
  std::string colour;
  std::string material;
  std::string size;       ///< "big" or "small"
  /// The size word as written ("long", "tall", "wide", "low"): which axes it means. Not
  /// part of equality ("a large table" and "a big table" ask for the same thing).
  std::string size_word;
  std::vector<std::string> modifiers;
  bool empty() const { return colour.empty() && material.empty() && size.empty() && modifiers.empty(); }
  bool operator==(const Attributes& o) const {
    return colour == o.colour && material == o.material && size == o.size && modifiers == o.modifiers;
  }
};

/// One object the text names. Repeated mentions ("a plate ... the plate", "it") are one object.
struct ObjectSpec {
  std::string id;        ///< "o1", "o2"... unique within one parse, in order of first mention.
  std::string category;  ///< A category of the taxonomy ("dining table").
  std::string word;      ///< The words as written for the head noun ("coffee tables").
  Count count;
  Attributes attributes;
  bool definite = false;  ///< First mentioned with "the"/"this"/a pronoun: may exist already.
  std::string region;     ///< Room-relative place when said: "corner", "center", "left"..., or empty.
  /// Rank among alike objects by the region's side, from 1: 2 in "the second chair from the
  /// left". 0 when not said.
  int ordinal = 0;
  std::string contents;   ///< What it holds when that is not an object: "wine" in "a bottle of wine".
  /// Distributive quantity: the id of the object each of whose instances has its share of this
  /// one ("two desks, each with a monitor": the monitors' each_of is the desks). `count` is the
  /// total; inference makes count / each_of's count per instance of each_of.
  std::string each_of;
  int sentence = 0;       ///< 0-based index of the sentence of first mention.
};

/// relation(a, b) over object ids; b is empty for against_wall and on_wall. `part` names a
/// part of b when the text does ("second shelf" in "on the second shelf of the bookcase").
struct Constraint {
  Relation relation = Relation::Near;
  std::string a;
  std::string b;
  std::string part;
  bool operator==(const Constraint&) const = default;
};

/// A word of the text the parser could not use, with why and the nearest known names.
struct UnusedWord {
  std::string word;
  int sentence = 0;  ///< 0-based sentence index.
  int position = 0;  ///< 0-based word index within the sentence.
  std::string reason;                    ///< "not a known object", "not understood"...
  std::vector<std::string> suggestions;  ///< Closest categories/words ("table" for "tabel").
};

/// What a description states about a scene.
struct SceneTemplate {
  std::string scene_type;  ///< "living room", "kitchen"..., or empty when none is named.
  std::vector<ObjectSpec> objects;
  std::vector<Constraint> constraints;

  /// The object with this id, or nullptr.
  const ObjectSpec* find(const std::string& id) const;
};

}  // namespace generate
