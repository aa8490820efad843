// Reader for ProcTHOR houses (procthor-1k: train/val .jsonl.gz, one JSON house a line) with
// the asset database that gives each asset's object type and bounding box.
//
// Conversion, from the files' Unity frame (left-handed, +Y up, metres):
//  - ours = (x, z, y). Swapping two axes turns Unity's left-handed frame into our right-handed
//    +Z-up one (the rotation (x, -z, y) would keep the handedness and mirror every house).
//  - An asset's front is its local +Z (checked on the data: beds, sofas, fridges face away
//    from the wall they stand against). rotation.y (degrees, clockwise seen from above in
//    Unity) turns that front to (sin t, cos t) in our XY, so yaw_rad = pi - t (canonical front
//    -Y). rotation.x and .z (24 objects in procthor-1k) are ignored. size_m = (bb.x, bb.z,
//    bb.y) from the asset's boundingBox.
//  - position is the box centre: the bottom centre is (x, z, y - bb.y / 2).
//  - One scene per room, id "<stem>/<line>/<room id>" ("train/17/room|2"), room_name the
//    roomType, polygon from floorPolygon (x, z) made counter-clockwise, room_height_m the
//    highest wall point of the room. Scene types: Kitchen, LivingRoom, Bedroom, Bathroom ->
//    kitchen, living room, bedroom, bathroom (others: inferSceneType, marked inferred).
//  - Top-level objects go to the room containing their centre (else the nearest room within
//    0.5 m); their `children` follow their parent's room and get SupportKind::Object with the
//    parent's index (not derived). Top-level objects get their support from inferSupport
//    (floor, or wall for paintings and wall shelves). Labels are objectTypes ("DiningTable"),
//    model_id the assetId. Doors and windows are not read.
// Problems: an unknown assetId is an ImportIssue (line = the JSON line) and that object is
// skipped (its children stay, support inferred); a line that is not a JSON house is an
// ImportIssue and the house is skipped; a file that cannot be opened or decompressed is an
// Error.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "kb/geometry.h"
#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// One asset of the database.
struct ProcthorAsset {
  std::string object_type;  ///< "DiningTable", "Laptop".
  kb::Vec3 box_size_m;      ///< boundingBox as in the file: x width, y height, z depth. [m]
};

class ProcthorAssets {
 public:
  /// Loads asset-database.json (objectType -> [ {assetId, boundingBox{x,y,z}, ...} ]). Error
  /// naming the file when it cannot be read, is not JSON or has not that shape; entries
  /// without an assetId or a numeric boundingBox are passed over (see skipped()).
  static kb::Result<ProcthorAssets> load(const std::string& asset_database_json);

  /// Builds the table from JSON text; `file` names it in messages.
  static kb::Result<ProcthorAssets> parse(const std::string& json_text, const std::string& file);

  /// The asset, or nullptr for an unknown id.
  const ProcthorAsset* find(const std::string& asset_id) const;
  size_t size() const { return assets_.size(); }
  /// Database entries passed over for lack of an id or a box.
  int skipped() const { return skipped_; }

 private:
  std::unordered_map<std::string, ProcthorAsset> assets_;
  int skipped_ = 0;
};

/// Reads every house of a ProcTHOR .jsonl.gz (plain .jsonl works too: zlib reads both) into
/// one scene per room (rules above).
kb::Result<std::vector<CorpusScene>> readProcthorHouses(const std::string& jsonl_gz_path,
                                                        const ProcthorAssets& assets,
                                                        ImportIssues& issues);

/// The same from the decompressed text; `file` names it in messages and gives the id stem.
std::vector<CorpusScene> readProcthorJsonl(const std::string& text, const std::string& file,
                                           const ProcthorAssets& assets, ImportIssues& issues);

}  // namespace kbuild
