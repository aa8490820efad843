// The scene file codec: kb::Scene as "sceneseer-scene" version 1 JSON
// (schema/scene.schema.json, docs/scene_format.md), the one reader and the one writer of the
// format. generate reads and writes scenes through it, kbuild mines scene files through it, and
// tools/make_default_scenes writes the embedded corpus with it.
//
// One field list, one polygon validator (kb/polygon.h), and a ReadPolicy that states what
// happens to what the schema does not allow:
// - Strict (what `generate edit`, `generate check` and the studio open): the first problem
//   that would lose something the file says is an error naming the file, line, object and
//   field. That includes an unknown field (a typo such as "attachement"), since writing the
//   scene back would silently drop it.
// - Lenient (what `kbuild build` mines): an object with a bad field is left out and the rest
//   of the scene kept; an unknown field, a malformed provenance or warnings are ignored. Each is
//   a SceneIssue naming the file, line, object and field.
// Under both policies three repairs are made with a note (a SceneIssue that skips nothing): a
// clockwise room polygon is reversed (wall indices remapped), a malformed camera is dropped, and
// a surface index given for a floor, wall or ceiling parent is dropped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kb/scene.h"

namespace kb {

/// The value of "format" and the only "version" the codec reads and writes.
inline constexpr const char* kSceneFormat = "sceneseer-scene";
inline constexpr int kSceneVersion = 1;

/// What the reader does with what the schema does not allow (see the top of this file).
enum class ReadPolicy { Strict, Lenient };

/// A problem the reader found and what it did about it.
struct SceneIssue {
  std::string where;     ///< "objects[3] \"lamp-1\"", "room", "camera", ... or "" (top level).
  int line = 0;          ///< 1-based line in the text, or 0 when not known.
  std::string message;   ///< What was wrong and what was done ("... ignored").
  bool skipped = false;  ///< True when the object named by `where` was left out (Lenient).
};
using SceneIssues = std::vector<SceneIssue>;

/// "file:line: where: message", leaving out the parts that are empty or 0.
std::string formatSceneIssue(const std::string& file, const SceneIssue& issue);

/// Reads one scene file's text; `file` only names it in messages. Returns the scene with its
/// room (polygon made counter-clockwise), its objects in file order (under Lenient, those that
/// were kept; each has a support parent that is "floor", "wall", "ceiling" or a kept object's
/// id, and no support cycle), camera, provenance and warnings. Label is "" when the file gives
/// none or gives the category; attachment defaults to bottom, back for "wall", top for
/// "ceiling"; line is the object's line in the text.
/// Object problems (Strict: an error; Lenient: a SceneIssue with skipped = true): an element
/// that is not an object; a missing, empty, reserved ("floor", "wall", "ceiling") or duplicate
/// id; a missing or wrongly typed field; a non-finite number or a size <= 0; an unknown
/// attachment side; a wall index outside the room polygon or with a parent that is not "wall";
/// a support parent that names no object or an object that was left out; a support cycle.
/// Ignored (Strict: an error; Lenient: a SceneIssue): unknown fields, a provenance that is not
/// an object, warnings that are not an array of strings. Notes under both: see the top of
/// this file. Errors under both ("file:line: ..."): malformed JSON (line, column and byte), a
/// top level that is not an object, a wrong or missing format or version, a missing or
/// malformed id, scene_type or room (a simple polygon, kb::simplicityProblem, of finite
/// points; height_m > 0), no "objects" array, and under Lenient a scene none of whose objects
/// is usable. An empty "objects" array is a valid (empty) scene.
Result<Scene> readScene(std::string_view text, const std::string& file, ReadPolicy policy,
                        SceneIssues& issues);

/// The scene as pretty JSON text, ending in a newline. Meant to be diffed and committed: keys
/// in schema order, two-space indentation with short numeric arrays on one line, every number
/// rounded to 1e-4 (0.1 mm, 0.0001 rad) and integral ones printed without ".0", fields equal
/// to their defaults (label = category, has_front = true, the default attachment of the
/// parent, no surface or wall index) left out. Deterministic: the same scene, the same bytes.
std::string writeScene(const Scene& scene);

}  // namespace kb
