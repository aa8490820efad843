// The JSON text forms the KB stores for lists of words and for polygons, shared by the
// writer (kbuild) and the readers (kb) so that both agree on one encoding.
#pragma once

#include <string>
#include <vector>

#include "kb/geometry.h"

namespace kb {

std::string wordsToJson(const std::vector<std::string>& words);
/// Lenient: malformed text gives an empty list (the writer only ever stores valid JSON).
std::vector<std::string> wordsFromJson(const std::string& text);
std::string polygonToJson(const Polygon2& polygon);
Polygon2 polygonFromJson(const std::string& text);

}  // namespace kb
