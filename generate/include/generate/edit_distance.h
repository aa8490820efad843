// Edit distance for near-miss suggestions ("tabel": did you mean table?).
//
// Optimal string alignment distance (Levenshtein plus adjacent transpositions, each costing
// one), with an early exit once the distance exceeds a bound: suggestions only ever need
// distances of 0-2, and the candidate lists hold a few thousand words.
#pragma once

#include <string>

namespace generate {

/// The optimal string alignment distance between a and b, or max_distance + 1 when it is
/// larger than max_distance. Bytes are compared as they are (the lexicon is ASCII).
int editDistance(const std::string& a, const std::string& b, int max_distance);

}  // namespace generate
