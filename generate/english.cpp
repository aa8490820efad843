// The indefinite article by the first sound of a word, from its spelling: vowels take "an",
// except the "you" sound of uni-, use-, usu-, uti- and eu-; a silent h (hour, honest, honour,
// heir) takes "an".
#include "generate/english.h"

#include <array>
#include <cctype>

namespace generate {

namespace {

bool startsWith(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

bool vowelSound(const std::string& word) {
  if (word.empty()) return false;
  std::string w;
  for (char c : word) w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* you : {"uni", "use", "usu", "uti", "ure", "eu", "one", "once"}) {
    if (startsWith(w, you)) return false;
  }
  for (const char* silent : {"hour", "honest", "honour", "honor", "heir"}) {
    if (startsWith(w, silent)) return true;
  }
  return w[0] == 'a' || w[0] == 'e' || w[0] == 'i' || w[0] == 'o' || w[0] == 'u';
}

}  // namespace

std::string withIndefiniteArticle(const std::string& noun) {
  return (vowelSound(noun) ? "an " : "a ") + noun;
}

}  // namespace generate
