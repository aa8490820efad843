// Furniture roles by taxonomy, most specific group first.
#include "generate/furniture_roles.h"

#include <utility>

namespace generate {

namespace {

// Most specific first: the first group the category belongs to decides.
const std::pair<const char*, FurnitureRole> kGroups[] = {
    {"door", FurnitureRole::Door},
    {"window", FurnitureRole::Window},
    {"rug", FurnitureRole::FloorCovering},
    {"nightstand", FurnitureRole::Nightstand},
    {"bed", FurnitureRole::Bed},
    {"sofa", FurnitureRole::Sofa},
    {"armchair", FurnitureRole::Armchair},
    {"chair", FurnitureRole::Chair},
    {"stool", FurnitureRole::Stool},
    {"bench", FurnitureRole::Bench},
    {"coffee table", FurnitureRole::CoffeeTable},
    {"side table", FurnitureRole::SideTable},
    {"dining table", FurnitureRole::DiningTable},
    {"desk", FurnitureRole::Desk},
    {"drafting table", FurnitureRole::Desk},
    {"tv stand", FurnitureRole::TvStand},
    {"television", FurnitureRole::Television},
    {"fireplace", FurnitureRole::Fireplace},
    {"radiator", FurnitureRole::Radiator},
    {"table", FurnitureRole::Table},
    {"storage furniture", FurnitureRole::Storage},
    {"counter", FurnitureRole::Counter},
    {"refrigerator", FurnitureRole::KitchenAppliance},
    {"freezer", FurnitureRole::KitchenAppliance},
    {"oven", FurnitureRole::KitchenAppliance},
    {"stove", FurnitureRole::KitchenAppliance},
    {"dishwasher", FurnitureRole::KitchenAppliance},
    {"washing machine", FurnitureRole::KitchenAppliance},
    {"dryer", FurnitureRole::KitchenAppliance},
    {"bathroom fixture", FurnitureRole::BathroomFixture},
    {"floor lamp", FurnitureRole::FloorLamp},
    {"lamp", FurnitureRole::Lamp},
    {"speaker", FurnitureRole::Speaker},
    {"plant", FurnitureRole::Plant},
    {"piano", FurnitureRole::Piano},
    {"trash can", FurnitureRole::TrashCan},
    {"painting", FurnitureRole::Painting},
    {"picture frame", FurnitureRole::Painting},
    {"mirror", FurnitureRole::Painting},
    {"clock", FurnitureRole::Painting},
    {"tapestry", FurnitureRole::Painting},
};

}  // namespace

FurnitureRole furnitureRole(const std::string& category, const kb::Taxonomy* taxonomy) {
  const bool known = taxonomy != nullptr && taxonomy->contains(category);
  for (const auto& [group, role] : kGroups) {
    if (category == group) return role;
    if (known && taxonomy->contains(group) && taxonomy->isA(category, group)) return role;
  }
  return FurnitureRole::Other;
}

const char* furnitureRoleName(FurnitureRole role) {
  switch (role) {
    case FurnitureRole::Other: return "other";
    case FurnitureRole::Bed: return "bed";
    case FurnitureRole::Nightstand: return "nightstand";
    case FurnitureRole::Sofa: return "sofa";
    case FurnitureRole::Armchair: return "armchair";
    case FurnitureRole::Chair: return "chair";
    case FurnitureRole::Stool: return "stool";
    case FurnitureRole::Bench: return "bench";
    case FurnitureRole::CoffeeTable: return "coffee table";
    case FurnitureRole::SideTable: return "side table";
    case FurnitureRole::DiningTable: return "dining table";
    case FurnitureRole::Desk: return "desk";
    case FurnitureRole::Table: return "table";
    case FurnitureRole::TvStand: return "tv stand";
    case FurnitureRole::Television: return "television";
    case FurnitureRole::Fireplace: return "fireplace";
    case FurnitureRole::Storage: return "storage";
    case FurnitureRole::Counter: return "counter";
    case FurnitureRole::KitchenAppliance: return "kitchen appliance";
    case FurnitureRole::BathroomFixture: return "bathroom fixture";
    case FurnitureRole::Door: return "door";
    case FurnitureRole::Window: return "window";
    case FurnitureRole::FloorCovering: return "floor covering";
    case FurnitureRole::FloorLamp: return "floor lamp";
    case FurnitureRole::Lamp: return "lamp";
    case FurnitureRole::Speaker: return "speaker";
    case FurnitureRole::Plant: return "plant";
    case FurnitureRole::Piano: return "piano";
    case FurnitureRole::Radiator: return "radiator";
    case FurnitureRole::TrashCan: return "trash can";
    case FurnitureRole::Painting: return "painting";
  }
  return "other";
}

bool isSeat(FurnitureRole r) {
  return r == FurnitureRole::Sofa || r == FurnitureRole::Armchair || r == FurnitureRole::Chair ||
         r == FurnitureRole::Stool || r == FurnitureRole::Bench;
}

bool isTableLike(FurnitureRole r) {
  return r == FurnitureRole::DiningTable || r == FurnitureRole::CoffeeTable || r == FurnitureRole::SideTable ||
         r == FurnitureRole::Desk || r == FurnitureRole::Table || r == FurnitureRole::Counter;
}

bool backToWall(FurnitureRole r) {
  switch (r) {
    case FurnitureRole::Bed: case FurnitureRole::Storage: case FurnitureRole::TvStand:
    case FurnitureRole::Fireplace: case FurnitureRole::Counter: case FurnitureRole::KitchenAppliance:
    case FurnitureRole::BathroomFixture: case FurnitureRole::Piano: case FurnitureRole::Radiator:
    case FurnitureRole::Door:
      return true;
    default: return false;
  }
}

bool isFocus(FurnitureRole r) {
  return r == FurnitureRole::Television || r == FurnitureRole::TvStand || r == FurnitureRole::Fireplace;
}

}  // namespace generate
