// checkCounts(): the text's numbers first (signs and zeros the parse no longer shows), then the
// parsed counts per category and in total.
#include "generate/count_limits.h"

#include <cctype>
#include <map>
#include <set>

#include "generate/tokenizer.h"

namespace generate {

namespace {

const std::string kAdvice = "ask for 1 to " + std::to_string(kMaxObjectsPerCategory) +
                            " of a kind and at most " + std::to_string(kMaxObjectsPerScene) +
                            " objects in a scene";

bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

// The number at text[begin] with the word after it: "-3 chairs".
std::string numberWithWord(const std::string& text, size_t begin) {
  size_t end = begin + 1;
  while (end < text.size() && (isDigit(text[end]) || text[end] == '.')) ++end;
  size_t word_begin = end;
  while (word_begin < text.size() && text[word_begin] == ' ') ++word_begin;
  size_t word_end = word_begin;
  while (word_end < text.size() && std::isalpha(static_cast<unsigned char>(text[word_end])))
    ++word_end;
  return text.substr(begin, word_end > word_begin ? word_end - begin : end - begin);
}

// Signs: "-3" at the start of a word. The tokenizer drops the sign.
kb::Status checkSigns(const std::string& text) {
  for (size_t i = 0; i + 1 < text.size(); ++i) {
    const bool word_start = i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1]));
    if (text[i] == '-' && word_start && isDigit(text[i + 1])) {
      return kb::fail("'" + numberWithWord(text, i) + "': a count cannot be negative; " + kAdvice);
    }
  }
  return kb::ok();
}

// Whole numbers written in digits that cannot be counts: zero, or too long to hold.
kb::Status checkDigits(const std::string& text) {
  for (const TokenizedSentence& sentence : tokenize(text).sentences) {
    for (size_t k = 0; k < sentence.tokens.size(); ++k) {
      const std::string& word = sentence.tokens[k].text;
      if (word.empty() || word.find_first_not_of("0123456789") != std::string::npos) continue;
      const std::string next =
          k + 1 < sentence.tokens.size() ? " " + sentence.tokens[k + 1].text : "";
      if (word.find_first_not_of('0') == std::string::npos) {
        return kb::fail("'" + word + next + "': a count must be at least 1; " + kAdvice);
      }
      if (word.size() - word.find_first_not_of('0') > 9) {
        return kb::fail("'" + word + next + "': far too many; " + kAdvice);
      }
    }
  }
  return kb::ok();
}

// One category's objects: how many, and how the text named them.
struct CategoryCount {
  long long n = 0;
  std::string words;
};

void count(const ObjectSpec& o, std::map<std::string, CategoryCount>& by_category,
           std::set<std::string>& seen) {
  if (!o.id.empty() && !seen.insert(o.id).second) return;  // one object named twice
  CategoryCount& c = by_category[o.category];
  c.n += o.count.n;
  if (c.words.empty())
    c.words = std::to_string(o.count.n) + " " + (o.word.empty() ? o.category : o.word);
}

}  // namespace

kb::Status checkCounts(const ParsedText& parsed, const std::string& text, int objects_in_scene) {
  if (kb::Status s = checkSigns(text); !s) return s;
  if (kb::Status s = checkDigits(text); !s) return s;
  std::map<std::string, CategoryCount> by_category;
  std::set<std::string> seen;
  for (const ObjectSpec& o : parsed.scene.objects) count(o, by_category, seen);
  for (const Operation& op : parsed.operations) {
    if (op.kind != OperationKind::Insert) continue;
    for (const ObjectSpec& o : op.targets) {
      if (!o.definite) count(o, by_category, seen);
    }
  }
  long long total = objects_in_scene;
  for (const auto& [category, c] : by_category) {
    if (c.n > kMaxObjectsPerCategory) {
      return kb::fail("'" + c.words + "': more than " + std::to_string(kMaxObjectsPerCategory) +
                      " of one kind; " + kAdvice);
    }
    total += c.n;
  }
  if (total > kMaxObjectsPerScene) {
    return kb::fail("that makes " + std::to_string(total) + " objects" +
                    (objects_in_scene > 0
                         ? " with the " + std::to_string(objects_in_scene) + " already in the scene"
                         : "") +
                    ", more than " + std::to_string(kMaxObjectsPerScene) + " in one scene; " +
                    kAdvice);
  }
  return kb::ok();
}

}  // namespace generate
