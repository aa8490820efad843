// Reader for the Stanford scene database as scene graphs (.ssg, Fisher et al. 2012 scenes as
// parsed by Ma et al. 2018): one file is one room, read into one CorpusScene.
//
// The format, as found in ../shared/corpora/stanford-ssg (133 files):
//   StanfordSceneDatabase / modelCount N / per model: newModel <index> <modelId>, transform
//   (16 numbers, column-major 4x4, model -> world), position, frontDir, upDir (model-space
//   directions), bbTopPlane (world corners of the box's top face), parentId, parentPlaneUVH /
//   nodeNum N and node lines "id,object,<category>,..", "id,attribute,<word>,,<object id>",
//   "id,pair_relation,<kind>,<a>,<b>", "id,group_relation_anno,.." / edgeNum M and edges.
// Findings the reader relies on (checked on every file): object node k is model k; model 0 is
// the room (parentId -1); every other model has parentId and exactly one of vertsupport or
// horizonsupport to that parent; `position` is the world centre of the model's bottom face
// when the model stands upright (R * upDir = +Z), and the world Z axis is up.
//
// Conversion to the corpus frame:
//  - z is measured from the floor: floor_z = median bottom of the models standing on the room
//    (parentId 0, no horizonsupport); x, y are kept; all lengths times metres_per_unit.
//  - Room: polygon from the room box's top corners, height = its top - floor_z.
//  - Upright models: yaw from the world front R * frontDir (canonical front -Y), width and
//    depth from the top corners along the model's own axes, height = top - bottom.
//  - Models not upright (about 12%: books, clothes, food lying on their side; their files'
//    top corners are not a top face): has_orientation = false, yaw 0, and the box is the
//    axis-aligned box of the top corners and the position. An approximation, documented.
//  - Support: parentId 0 -> Floor, or Wall (attachment Back) with horizonsupport to the room;
//    parentId k -> Object k (attachment Back with horizonsupport, e.g. a magnet on a fridge).
//    A parent that was skipped leaves the child Unknown (inferSupport can fill it).
//  - Labels are the node categories; attribute words go to CorpusObject::attributes; the
//    scene type is inferred from "<attributes> <label>" strings (scene_type_inference.h).
//  - Pair relations between two kept objects go to CorpusScene::relations in the project's
//    words: vertsupport and horizonsupport -> on, front -> in_front_of, back -> behind,
//    near, under, and leftside -> right_of, rightside -> left_of. The last two swap because
//    the corpus puts a "leftside" object at the reference's +X (checked: 2844 of 3213), its
//    own left as it would see it, while the project names sides as a viewer in front of the
//    object sees them (left = -X). onleft/onright/oncenter, pairaround, pairaligned,
//    group_relation_anno nodes and the edge list are not read.
// Problems: a missing or broken header (first line, modelCount) is an Error for the scene;
// a malformed line, a missing field, NaN or a singular transform is an ImportIssue with the
// file and line and skips that model (skipped = true); the rest of the file is read.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// Reads one .ssg text. `file` names it in messages and gives the scene id (its stem).
/// `metres_per_unit` scales every length (see estimateSsgUnitScale). [Limit: > 0]
/// Error when the header is missing or broken; per-model problems go to `issues`.
kb::Result<CorpusScene> readSsgScene(std::string_view text, const std::string& file,
                                     double metres_per_unit, ImportIssues& issues);

/// Reads the .ssg file at `path`. Error naming the file when it cannot be read, else as
/// readSsgScene.
kb::Result<CorpusScene> readSsgFile(const std::string& path, double metres_per_unit,
                                    ImportIssues& issues);

/// One reference category of the unit-scale estimate.
struct SsgScaleReference {
  std::string what;             ///< "desk", "dining table", "kitchen counter".
  double real_top_m = 0;        ///< Assumed real height of its top above the floor. [m]
  int count = 0;                ///< Upright floor-standing instances found.
  double median_top_units = 0;  ///< Median height of their box tops above the floor. [units]
  double metres_per_unit = 0;   ///< real_top_m / median_top_units; 0 when count < kMin.
};

struct SsgScaleEstimate {
  /// The estimate; NaN when no reference category had enough instances.
  double metres_per_unit = 0;
  std::vector<SsgScaleReference> references;
  int files_read = 0;
};

/// Estimates the SSG unit from furniture of standard height standing on the floor: desks
/// (top 0.75 m), tables with the attribute "dining" (0.74 m) and kitchen counters (0.91 m).
/// Per reference: the median height of the box tops above the floor over the upright
/// instances; a reference needs at least 5 of them. The estimate is the median of the
/// per-reference factors (the mean of the middle two for an even count), so one odd category
/// cannot pull it far. Unreadable files are passed over.
SsgScaleEstimate estimateSsgUnitScaleDetailed(const std::vector<std::string>& paths);

/// estimateSsgUnitScaleDetailed(paths).metres_per_unit: metres per SSG unit, NaN when the
/// files hold no usable reference furniture. On the 133 corpus files: about 0.0173.
double estimateSsgUnitScale(const std::vector<std::string>& paths);

}  // namespace kbuild
