// Small pieces of English for the messages generate writes: the indefinite article.
#pragma once

#include <string>

namespace generate {

/// The noun phrase with "a" or "an" by its first sound: "a rug", "an area rug", "an hour
/// glass", "a unicycle". An empty noun gives "a".
std::string withIndefiniteArticle(const std::string& noun);

}  // namespace generate
