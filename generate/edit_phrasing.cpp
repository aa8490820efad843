// Edit commands as people say them (edit_phrasing.h). Each rewrite is one regular expression
// over the lower-cased command, applied in a fixed order; each reading of a special clause is
// a verb, an object phrase and a tail that says how much or which colour.
#include "generate/edit_phrasing.h"

#include <cctype>
#include <regex>
#include <set>

namespace generate {
namespace {

const std::set<std::string>& commandVerbs() {
  static const std::set<std::string> verbs = {
      "add",  "insert", "put",   "place",   "set",   "remove",  "delete",   "take",
      "get",  "erase",  "throw", "replace", "swap",  "change",  "exchange", "substitute",
      "move", "shift",  "push",  "slide",   "drag",  "bring",   "turn",     "rotate",
      "spin", "make",   "paint", "colour",  "color", "enlarge", "shrink",   "scale",
      "grow", "select", "look",  "show",    "focus", "zoom",    "hang",     "clear",
      "face", "pull",   "lower", "raise",   "undo",  "redo",    "include",  "pick"};
  return verbs;
}

std::string trim(std::string s) {
  while (!s.empty() && (std::isspace(static_cast<unsigned char>(s.back())) || s.back() == '.' ||
                        s.back() == '!' || s.back() == ',' || s.back() == '?'))
    s.pop_back();
  size_t b = 0;
  while (b < s.size() && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  return s.substr(b);
}

std::string lower(const std::string& text) {
  std::string s;
  for (char c : text) s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string replaceAll(const std::string& s, const char* pattern, const char* with) {
  return std::regex_replace(s, std::regex(pattern), with);
}

/// "chairs" -> "chair", "shelves" -> "shelf", "boxes" -> "box" (a plain rule; the parser
/// understands plurals anyway).
std::string singular(const std::string& w) {
  auto ends = [&](const char* e) {
    const std::string x = e;
    return w.size() > x.size() && w.compare(w.size() - x.size(), x.size(), x) == 0;
  };
  if (ends("ies")) return w.substr(0, w.size() - 3) + "y";
  if (ends("ves")) return w.substr(0, w.size() - 3) + "f";
  if (ends("ches") || ends("shes") || ends("sses") || ends("xes")) return w.substr(0, w.size() - 2);
  if (ends("s") && !ends("ss")) return w.substr(0, w.size() - 1);
  return w;
}

std::string article(const std::string& noun) {
  return std::string("aeiou").find(noun.empty() ? 'x' : noun[0]) != std::string::npos ? "an "
                                                                                      : "a ";
}

/// "the left armchair" -> "the armchair on the left"; "to the left by", "on the left of" and
/// "the left side" stay as they are.
std::string viewSideAdjective(const std::string& s) {
  static const std::regex side(R"(([a-z]+) the (left|right|leftmost|rightmost) ([a-z]+))");
  static const std::set<std::string> before = {"to", "on", "at", "from", "of", "in", "towards"};
  static const std::set<std::string> after = {"by",     "of",   "and", "side", "hand", "wall",
                                              "corner", "then", "one", "end",  "half", "edge"};
  std::string out;
  auto begin = s.cbegin();
  std::smatch m;
  while (std::regex_search(begin, s.cend(), m, side)) {
    out.append(begin, m[0].first);
    if (before.count(m[1].str()) || after.count(m[3].str())) {
      out += m[0].str();
    } else {
      const std::string dir = m[2].str().substr(0, m[2].str().find("most"));
      out += m[1].str() + " the " + m[3].str() + " on the " + dir;
    }
    begin = m[0].second;
  }
  out.append(begin, s.cend());
  return out;
}

}  // namespace

std::vector<std::string> splitCommands(const std::string& line) {
  std::string s = " " + lower(line) + " ";
  s = replaceAll(s, R"(\b(please|can you|could you|now)\b)", " ");
  // Hard separators first, then "and" / "," before a command verb.
  s = replaceAll(s, R"(\s*(\.|;|,?\s+and then|,\s*then|\s+then)\s+)", " | ");
  std::vector<std::string> words;
  std::string w;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!w.empty()) words.push_back(w);
      w.clear();
    } else {
      w += c;
    }
  }
  std::vector<std::string> out;
  std::string current;
  auto flush = [&] {
    std::string t = trim(current);
    if (!t.empty()) out.push_back(t);
    current.clear();
  };
  for (size_t i = 0; i < words.size(); ++i) {
    std::string word = words[i];
    if (word == "|") {
      flush();
      continue;
    }
    const bool comma = word.size() > 1 && word.back() == ',';
    const std::string bare = comma ? word.substr(0, word.size() - 1) : word;
    const bool next_verb = i + 1 < words.size() && commandVerbs().count(words[i + 1]);
    const bool next_and_verb =
        i + 2 < words.size() && words[i + 1] == "and" && commandVerbs().count(words[i + 2]);
    if (bare == "and" && next_verb && !current.empty()) {
      flush();
      continue;
    }
    // A comma that does not part two commands stays ("add two nightstands, one on each side").
    const bool parts = comma && (next_verb || next_and_verb);
    current += (current.empty() ? "" : " ") + (parts ? bare : word);
    if (parts) flush();
  }
  flush();
  // "look at the chairs and remove the left one": "one" is the last noun of the part before.
  static const std::regex one(
      R"(\bthe (left|right|big|bigger|biggest|small|smaller|smallest|larger|largest) one\b)");
  for (size_t k = 1; k < out.size(); ++k) {
    if (!std::regex_search(out[k], one)) continue;
    const std::string& before = out[k - 1];
    const size_t space = before.find_last_of(' ');
    const std::string noun =
        singular(space == std::string::npos ? before : before.substr(space + 1));
    out[k] = std::regex_replace(out[k], one, "the $1 " + noun);
  }
  return out;
}

std::string rewritePhrasing(const std::string& command) {
  std::string s = " " + command + " ";
  // Amounts: a distance before the direction goes after it; "half a metre" is 50 cm.
  s = replaceAll(s, R"(\bhalf a (metre|meter|m)\b)", "50 cm");
  s = replaceAll(s, R"(\ba (metre|meter)\b)", "1 m");
  s = replaceAll(s, R"(\ba foot\b)", "1 foot");
  s = replaceAll(s, R"(\b(much|a lot|far) (further|farther) (to the )?(left|right)\b)",
                 "to the $4 by 1 m");
  s = replaceAll(s, R"(\b(further|farther) (to the )?(left|right)\b)", "to the $3");
  s = replaceAll(s, R"(\b(further|farther) (away )?from\b)", "away from");
  s = replaceAll(
      s,
      R"(\b(\d+(\.\d+)?) ?(cm|centimetres|centimeters|metres|meters|metre|meter|m|feet|foot|ft|inches|inch) (to the left|to the right|left|right|forwards|forward|backwards|backward|back|to the front|to the back|closer to [a-z ]+?|away from [a-z ]+?)(?= *$| and )\b)",
      "$4 by $1 $3");
  // Groups and choices.
  s = std::regex_replace(s, std::regex(R"(\bone of the ([a-z]+)\b)"), "a $1~");
  s = replaceAll(s, R"(\b(two|three|four|five|six|\d+) more\b)", "$1");
  s = replaceAll(s, R"(\banother\b)", "a");
  s = viewSideAdjective(s);
  s = replaceAll(s, R"(\bthe (bigger|larger|biggest|largest) )", "the big ");
  s = replaceAll(s, R"(\bthe (smaller|smallest) )", "the small ");
  // Places.
  s = replaceAll(s, R"(\b(to|into|at) the (middle|center|centre) of\b)", "in the $2 of");
  s = replaceAll(s, R"(\b(to|into|at) the (middle|center|centre)\b)", "in the $2");
  s = replaceAll(s, R"(\b(to|into) (the|a) corner\b)", "in the corner");
  s = replaceAll(s, R"(\b(to|against|along|by) the (far|back|opposite) wall\b)",
                 "against the wall (far wall)");
  s = replaceAll(s, R"(\bto the wall\b)", "against the wall");
  s = replaceAll(s, R"(\bbetween (the [a-z ]+?) and the wall\b)", "next to $1");
  // Scale words the parser lacks.
  s = replaceAll(s, R"(\bmake (.+) lower\b)", "make $1 shorter");
  // Facing: "face the sofa towards the tv".
  s = replaceAll(s, R"(^ face (.+) (towards|toward|to) (.+)$)", " turn $1 to face $3");
  // Singularise what "one of the" left marked.
  std::smatch m;
  const std::regex marked(R"(([a-z]+)~)");
  while (std::regex_search(s, m, marked)) {
    const std::string noun = singular(m[1].str());
    const size_t at = static_cast<size_t>(m.position(0));
    s = s.substr(0, at) + noun + s.substr(at + m.length(0));
    // "a armchair" -> "an armchair"
    if (at >= 2 && s.compare(at - 2, 2, "a ") == 0 && article(noun) == "an ") s.insert(at - 1, "n");
  }
  s = replaceAll(s, R"(\(far wall\))", "");
  s = replaceAll(s, R"(\s+)", " ");
  // "swap the coffee table for a round one": "one" is the replaced object's noun.
  if (std::regex_search(
          s, m,
          std::regex(
              R"(^ (replace|swap|change|exchange|substitute) (the |a |an )?(.+?) (with|for|by|to|into) (a|an|the) (.*)\bone\b(.*)$)"))) {
    std::string object = m[3].str();
    object = std::regex_replace(object, std::regex(R"( (on|in|at|next|by|near|from|to) .*$)"), "");
    s = " " + m[1].str() + " " + m[2].str() + m[3].str() + " " + m[4].str() + " " + m[5].str() +
        " " + m[6].str() + object + m[7].str();
  }
  return trim(s);
}

EditClause readClause(const std::string& command) {
  EditClause c;
  const std::string s = trim(lower(command));
  std::smatch m;
  // Turning by an angle, or around.
  static const std::regex turn(
      R"(^(rotate|turn|spin|twist) (.+?)( by)?( (-?\d+(\.\d+)?) ?(degrees|degree|deg)| a quarter( turn)?| a half( turn)?| halfway( round| around)?| all the way (round|around)| (round|around)| (clockwise)| (anticlockwise|counterclockwise|counter-clockwise))?( (to the )?(left|right))?$)");
  if (std::regex_match(s, m, turn) && s.find(" face") == std::string::npos &&
      s.find(" toward") == std::string::npos && s.find(" to face") == std::string::npos) {
    c.kind = EditClause::Kind::Turn;
    c.object = m[2].str();
    c.text = s;
    const std::string how = m[4].str();
    if (m[5].matched) {
      c.turn_deg = std::stod(m[5].str());
    } else if (how.find("quarter") != std::string::npos ||
               how.find("anticlockwise") != std::string::npos ||
               how.find("counter") != std::string::npos) {
      c.turn_deg = 90;
    } else if (how.find("clockwise") != std::string::npos) {
      c.turn_deg = -90;
    } else if (!how.empty()) {
      c.turn_deg = 180;
    } else {
      c.turn_deg = 90;  // "rotate the table": a quarter turn
    }
    if (m[17].matched && m[17].str() == "right") c.turn_deg = -std::abs(c.turn_deg);
    return c;
  }
  if (s == "rotate" || s == "turn" || s == "spin") {
    c.kind = EditClause::Kind::Refused;
    c.message =
        "say what to turn and how far (\"rotate the chair by 90 degrees\", \"turn the "
        "chair to face the bed\")";
    return c;
  }
  // Colour and material: "make / paint / colour the sofa blue".
  static const std::regex recolour(R"(^(make|paint|colour|color|dye|stain|turn) (.+) ([a-z]+)$)");
  if (std::regex_match(s, m, recolour) && m[2].str().find(" to ") == std::string::npos &&
      m[2].str().find(" toward") == std::string::npos) {
    c.kind = EditClause::Kind::Recolour;
    c.object = m[2].str();
    c.word = m[3].str();
    c.text = s;
    return c;
  }
  // Clearing a surface.
  static const std::regex clear(
      R"(^(remove|delete|clear|take away|take off|get rid of|erase) (everything|all the things|all things|the things|things|all the objects|the objects|all objects|all items|the items|whatever is|what is|all that is|everything that is) (on|from|off|on top of) (.+)$)");
  if (std::regex_match(s, m, clear)) {
    c.kind = EditClause::Kind::ClearOn;
    c.object = m[4].str();
    c.text = s;
    return c;
  }
  static const std::regex clear_verb(R"(^clear (off )?(.+)$)");
  if (std::regex_match(s, m, clear_verb)) {
    c.kind = EditClause::Kind::ClearOn;
    c.object = m[2].str();
    c.text = s;
    return c;
  }
  c.text = rewritePhrasing(s);
  return c;
}

}  // namespace generate
