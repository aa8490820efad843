// Scene type inference by keyword evidence over the words of the scene's object labels.
//
// A label's last word is taken as its head noun ("desk lamp" is a lamp, "dining table" a
// table), which keeps "Desk lamp" from counting as a desk and "Bedside table" as a bed; a few
// strong words (stove, sofa...) count wherever they appear. Scores and tie order are in the
// header; the table below is the whole rule set.
#include "kbuild/scene_type_inference.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace kbuild {

namespace {

bool isOneOf(const std::string& word, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* w) { return word == w; });
}

bool anyWordOneOf(const std::vector<std::string>& words, std::initializer_list<const char*> set) {
  return std::any_of(words.begin(), words.end(),
                     [&](const std::string& w) { return isOneOf(w, set); });
}

bool hasWord(const std::vector<std::string>& words, const char* word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

}  // namespace

std::vector<std::string> labelWords(const std::string& label) {
  std::vector<std::string> words;
  std::string current;
  auto flush = [&] {
    if (!current.empty()) words.push_back(current);
    current.clear();
  };
  for (size_t i = 0; i < label.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(label[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    // CamelCase boundaries: "aB" and the last capital of a run before a lower-case letter
    // ("TVStand" -> "TV" "Stand").
    if (std::isupper(c) && !current.empty()) {
      const unsigned char prev = static_cast<unsigned char>(label[i - 1]);
      const bool next_lower =
          i + 1 < label.size() && std::islower(static_cast<unsigned char>(label[i + 1]));
      if (std::islower(prev) || std::isdigit(prev) || (std::isupper(prev) && next_lower)) flush();
    }
    current += static_cast<char>(std::tolower(c));
  }
  flush();
  return words;
}

std::string inferSceneType(const std::vector<std::string>& labels_or_categories) {
  enum Type { kBathroom, kBedroom, kKitchen, kOffice, kDining, kLiving, kTypeCount };
  static const std::array<const char*, kTypeCount> kNames = {
      "bathroom", "bedroom", "kitchen", "office", "dining room", "living room"};
  std::array<int, kTypeCount> score{};
  int desks = 0, chairs = 0, dining_chairs = 0;
  bool computer = false, office_furniture = false, dining_table = false, table = false;

  // Evidence per label.
  for (const std::string& label : labels_or_categories) {
    const std::vector<std::string> words = labelWords(label);
    if (words.empty()) continue;
    const std::string& head = words.back();
    const bool sofa = anyWordOneOf(words, {"sofa", "couch"});
    const bool armchair = head == "armchair" || (head == "chair" && hasWord(words, "arm"));

    if (isOneOf(head,
                {"toilet", "bathtub", "bath", "shower", "showerhead", "washbasin", "bidet"}) ||
        (head == "basin" && hasWord(words, "wash"))) {
      score[kBathroom] += 3;
    }
    if (isOneOf(head, {"bed", "beds", "bunk", "crib", "cradle"}) && !sofa) score[kBedroom] += 3;
    if (isOneOf(head, {"nightstand", "wardrobe"}) ||
        (head == "table" && hasWord(words, "bedside"))) {
      score[kBedroom] += 1;
    }
    if (anyWordOneOf(words, {"stove", "oven", "cooker", "refrigerator", "fridge", "dishwasher",
                             "hob", "cooktop", "microwave"}) ||
        (head == "hood" && hasWord(words, "range"))) {
      score[kKitchen] += 2;
    } else if (hasWord(words, "kitchen") || head == "counter") {
      score[kKitchen] += 1;
    }
    if (head == "desk") ++desks;
    if ((hasWord(words, "office") && head != "desk") || head == "filecabinet" ||
        (head == "cabinet" && hasWord(words, "file"))) {
      office_furniture = true;
    }
    if (isOneOf(head, {"monitor", "computer", "laptop", "keyboard", "pc", "desktop"}) &&
        !hasWord(words, "piano")) {
      computer = true;
    }
    if ((head == "table" && hasWord(words, "dining")) || head == "diningtable") dining_table = true;
    if (head == "table" || head == "diningtable") table = true;
    if (isOneOf(head, {"chair", "chairs"}) && !sofa && !armchair) {
      ++chairs;
      if (hasWord(words, "dining")) ++dining_chairs;
    }
    if (sofa || armchair || isOneOf(head, {"tv", "television", "fireplace", "coffeetable"}) ||
        (head == "table" && hasWord(words, "coffee"))) {
      score[kLiving] += 1;
    }
  }
  if (computer || office_furniture) score[kOffice] += 2 * desks;
  if ((dining_table && chairs >= 2) || (table && dining_chairs >= 2)) score[kDining] += 2;

  // Highest score, earlier type on ties.
  int best = -1;
  for (int t = 0; t < kTypeCount; ++t) {
    if (score[t] > 0 && (best < 0 || score[t] > score[best])) best = t;
  }
  return best < 0 ? "unknown" : kNames[best];
}

}  // namespace kbuild
