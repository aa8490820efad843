// What a piece of furniture is for, as layout arranges it and the functional checks judge it:
// a bed has a head that goes against a wall, a nightstand stands at a bed's head, a sofa faces
// a focus, a desk has a chair in front of it, a rug lies under other things.
//
// Roles are decided by the taxonomy (a "bunk bed" is a bed), most specific first (a nightstand
// is a table, a tv stand a cabinet, an armchair a chair), so layout (layout_zones.cpp) and the
// evaluator (functional_checks.h) agree on one reading of every category.
#pragma once

#include <string>

#include "kb/taxonomy.h"

namespace generate {

enum class FurnitureRole {
  Other,
  Bed,
  Nightstand,
  Sofa,
  Armchair,
  Chair,          ///< Any other chair (dining, office...).
  Stool,
  Bench,
  CoffeeTable,
  SideTable,
  DiningTable,
  Desk,
  Table,          ///< Any other table (console, bar...).
  TvStand,
  Television,
  Fireplace,
  Storage,        ///< Wardrobe, bookcase, dresser, cabinet, shelves: back to a wall.
  Counter,
  KitchenAppliance,  ///< Floor-standing ones matter: refrigerator, oven, dishwasher...
  BathroomFixture,
  Door,
  Window,
  FloorCovering,  ///< Rug, mat, carpet: a layer under other objects.
  FloorLamp,
  Lamp,
  Speaker,
  Plant,
  Piano,
  Radiator,
  TrashCan,
  Painting,       ///< Pictures, mirrors, clocks...: hung on walls.
};

/// The role of a category (Other for a category the taxonomy does not know). Without a
/// taxonomy only exact names are recognised.
FurnitureRole furnitureRole(const std::string& category, const kb::Taxonomy* taxonomy);

/// The role's name for messages ("bed", "floor covering").
const char* furnitureRoleName(FurnitureRole role);

/// Seats people sit on facing something: sofas, armchairs, chairs, stools, benches.
bool isSeat(FurnitureRole role);
/// Tables a seat may stand at: dining, coffee, side tables, desks, other tables, counters.
bool isTableLike(FurnitureRole role);
/// Roles whose back belongs against a wall: beds (their head), storage, tv stands, fireplaces,
/// counters, kitchen appliances, bathroom fixtures, pianos, radiators, doors.
bool backToWall(FurnitureRole role);
/// What seating faces when there is one: a television (or its stand) or a fireplace.
bool isFocus(FurnitureRole role);

}  // namespace generate
