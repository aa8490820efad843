// Physical plausibility of a scene, over all instances (../shared/design/metrics.md): the
// mesh collision rate, box overlaps (informative), unsupported, out-of-room and overhang
// rates, wall misuse, odd supports, size outliers, stand-ins, navigability and accessibility.
//
// The collision test is on the models' world-space triangles (MeshCollider, CGAL AABB trees):
// there is no "fits beneath" exemption, only the contact layer of a child on a support surface
// of its direct support parent. Without a KB every instance is judged as its box, and the
// figures that need the KB's priors (wall misuse, odd support, size outlier) count nothing.
// Every offence is also given in words, with its numbers, for `generate check` and the report.
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "generate/model_mesh.h"
#include "generate/scene.h"
#include "generate/scene_geometry.h"
#include "kb/knowledge_base.h"

namespace generate {

/// A share: met of total; rate() is 0 when there is nothing to count (check total first).
struct Figure {
  int met = 0;
  int total = 0;
  double rate() const { return total > 0 ? static_cast<double>(met) / total : 0.0; }
};

/// Tolerances of the plausibility rates. [m]
struct PlausibilityTolerances {
  static constexpr double kPenetration = 0.01;  ///< mesh depth; boxes shrunk by this per side
  static constexpr double kContactLayer = 0.03;  ///< child-on-parent contact skipped
  static constexpr double kSupportGap = 0.01;
  static constexpr double kRoomSlack = 0.01;
  static constexpr double kOverhangShare = 0.10;
  static constexpr double kWallBackShare = 0.20;  ///< attached by the back below this: misuse
  static constexpr double kFloorStanding = 0.80;  ///< P(floor) at or above: floor-standing
  static constexpr double kOddSupport = 0.01;
};

/// One pair of instances whose meshes interpenetrate.
struct Penetration {
  std::string a, b;
  double depth_m = 0;
};

struct Plausibility {
  Figure collision;     ///< instances whose mesh interpenetrates another's / all
  Figure box_overlap;   ///< instances whose shrunk boxes overlap another's / all (informative)
  Figure unsupported;   ///< instances above every support / all
  Figure out_of_room;   ///< instances leaving the room / all
  Figure overhang;      ///< supported instances overhanging their surface / supported ones
  Figure wall_misuse;   ///< misused walls, or floor-standing objects in the air / all
  Figure odd_support;   ///< object-supported instances on an odd parent / object-supported
  Figure size_outlier;  ///< instances outside [0.5 p10, 2 p90] of their category / sized ones
  Figure stand_in;      ///< instances without a real model / all
  Figure accessibility; ///< instances used from a side whose access strip is free / those
  double navigability = 1;  ///< largest walkable region / walkable area (0 with no door reach)
  std::vector<Penetration> penetrations;
  std::vector<std::string> colliding_ids, unsupported_ids, out_of_room_ids, overhanging_ids;
  /// Every offence in words ("nightstand-1 penetrates bed-1 by 0.25 m").
  std::vector<std::string> findings;
};

/// What the checker may use beyond the geometry.
struct PlausibilityContext {
  const Scene* scene = nullptr;              ///< Needed for meshes (with kb).
  const kb::KnowledgeBase* kb = nullptr;     ///< Meshes, priors, taxonomy.
  ModelMeshCache* meshes = nullptr;          ///< Default: sharedModelMeshCache().
  /// (child, parent) categories the text asked to stand on each other: never odd.
  std::vector<std::pair<std::string, std::string>> asked_supports;
  bool walkable = true;  ///< Compute navigability and accessibility (a 1 cm raster).
  /// When set, collisions are tested only for pairs with at least one of these ids (what an
  /// edit changed); the other pairs are neither tested nor reported.
  const std::set<std::string>* collide_only_with = nullptr;
  /// Collisions by layout's PosedMeshCollider (each model's shape built once per process, free
  /// cells cached) instead of MeshCollider's trees built for this scene: the same answer for
  /// closed meshes, and much faster when one scene is judged again and again (the editor). A
  /// pair they find touching is measured again by MeshCollider, whose answer stands.
  bool posed_meshes = false;
};

/// The rates of metrics.md over a scene. Errors never: a KB read failure leaves the figures
/// that need it at zero totals and adds a finding saying so.
Plausibility plausibility(const SceneGeometry& geometry, const PlausibilityContext& context = {});

}  // namespace generate
