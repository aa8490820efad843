// Scene type inference: a guess at the kind of room a scene shows (bedroom, kitchen...) from
// the names of the objects in it, for corpora that give no room type (the Stanford scenes,
// unnamed Sweet Home 3D rooms).
//
// Each label is split into lower-case words (CamelCase, '_', '-' and spaces separate words:
// "DiningTable" -> "dining table", "Double bed" -> "double bed"), then keyword evidence is
// scored per type:
//   bathroom    +3 per toilet, bathtub, bath, shower, washbasin, bidet
//   bedroom     +3 per bed (the word "bed"; "sofa bed" counts as a sofa), bunk, crib, cradle;
//               +1 per nightstand, bedside table, wardrobe
//   kitchen     +2 per stove, oven, cooker, refrigerator, fridge, dishwasher, hob, cooktop,
//               range hood, microwave; +1 per other label with the word "kitchen"
//   office      +2 per desk, when some monitor, computer, laptop, keyboard or pc is present,
//               or office furniture (a label with the word "office" such as "office chair",
//               a file cabinet)
//   dining room +2 once, when a dining table (the words "dining" and "table" in one label)
//               and at least two chairs are present, or a table and two dining chairs
//   living room +1 per sofa, couch, tv, television, armchair ("ArmChair" too; it is no
//               dining chair), coffee table, fireplace
// The highest score wins; ties go to the earlier type in the order above. No evidence gives
// "unknown".
#pragma once

#include <string>
#include <vector>

namespace kbuild {

/// The scene type for a scene holding objects with these labels or categories (any case, any
/// of the spellings above; SSG labels may carry their attribute words: "dining table").
/// Returns one of "bathroom", "bedroom", "kitchen", "office", "dining room", "living room"
/// or "unknown".
std::string inferSceneType(const std::vector<std::string>& labels_or_categories);

/// The words of a label as used above: "TVStand" -> {"tv", "stand"}, "Desk lamp" ->
/// {"desk", "lamp"}, "floor_lamp" -> {"floor", "lamp"}.
std::vector<std::string> labelWords(const std::string& label);

}  // namespace kbuild
