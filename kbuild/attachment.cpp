// guessAttachment: proportion rules for the attachment side (see attachment.h).
#include "kbuild/attachment.h"

#include <algorithm>
#include <cmath>

namespace kbuild {

namespace {
// True when extent is small against both others (which must not be zero themselves).
bool smallAgainst(double extent, double other_a, double other_b) {
  double smaller = std::min(other_a, other_b);
  return smaller > 0 && extent <= kThinRatio * smaller;
}
}  // namespace

kb::Side guessAttachment(kb::Vec3 size_m, bool wall_piece) {
  if (wall_piece) return kb::Side::Back;
  const double x = size_m.x, y = size_m.y, z = size_m.z;
  const bool valid = std::isfinite(x) && std::isfinite(y) && std::isfinite(z) && x >= 0 && y >= 0 &&
                     z >= 0 && std::max({x, y, z}) > 0;
  if (!valid) return kb::Side::Bottom;
  if (smallAgainst(y, x, z)) return kb::Side::Back;
  if (smallAgainst(z, x, y)) return kb::Side::Bottom;
  if (smallAgainst(x, y, z)) return kb::Side::Left;
  return kb::Side::Bottom;
}

}  // namespace kbuild
