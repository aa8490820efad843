// Reader for Sweet Home 3D homes (.sh3d: a zip archive holding Home.xml and the meshes): one
// CorpusScene per room of the plan, with the furniture standing in it.
//
// Conversion, from Home.xml (lengths in cm, plan x to the right and y pointing down the
// screen, i.e. south; elevation up from the piece's level):
//  - ours = (x, -y, elevation) / 100. Flipping y turns the plan's left-handed screen frame
//    into our right-handed +Z-up one; a piece's `angle` (radians, clockwise on screen) becomes
//    yaw_rad = -angle. At angle 0 a model's front faces plan +y (the bottom of the screen),
//    which is our -Y: the canonical front, so no further offset. size_m = (width, depth,
//    height) / 100. pitch and roll (a few pieces) are ignored.
//  - Rooms: `<room>` point polygons (made counter-clockwise after the flip), on their level;
//    room_height_m is the level's height, else the home's wallHeight, else 0. z = 0 is the
//    room's level floor.
//  - Scenes: every named room, in document order, id "<stem>/<name>" ("#<n>" appended to a
//    repeated name); unnamed rooms only when furniture other than doors and windows stands
//    in them, id "<stem>/room<n>" (n = 1-based position among the home's rooms). The scene type
//    comes from the room name (sh3dRoomType); unknown names and unnamed rooms get inferSceneType
//    over the labels.
//  - Furniture: <pieceOfFurniture>, <light>, <doorOrWindow>; <furnitureGroup>s are flattened
//    (their pieces carry absolute coordinates). A piece belongs to the smallest room of its
//    level whose polygon contains its centre. Doors and windows sit in walls, outside the
//    room polygons, so they join every room of their level within 0.25 m + depth/2 of their
//    centre. Pieces in no room are dropped; one ImportIssue per home gives their count.
//    Invisible pieces (visible='false') are dropped.
//  - Labels are the pieces' `name`s (catalog names such as "Desk lamp"), model_id the
//    catalogId. Support: doors and windows -> Wall (attachment Back, not derived); the rest by
//    inferSupport (support_inference.h) with each piece's drop-on-top height (the
//    dropOnTopElevation ratio times its height, where in (0, 1]) and the faces of the level's
//    <wall>s as extra wall lines.
// Problems: a missing or broken zip, no Home.xml, or XML that does not parse is an Error
// naming the file (and the XML offset and line); a piece with a missing or non-numeric
// coordinate or size is an ImportIssue (line in Home.xml) and is skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// Reads the .sh3d home at `path` into one scene per room (rules above). Error naming the
/// file when the archive or its Home.xml cannot be read or parsed.
kb::Result<std::vector<CorpusScene>> readSh3dHome(const std::string& path, ImportIssues& issues);

/// The same from the text of a Home.xml; `file` names it in messages and gives the stem of
/// the scene ids ("dir/Studio.sh3d" -> "Studio").
kb::Result<std::vector<CorpusScene>> readSh3dHomeXml(std::string_view xml, const std::string& file,
                                                     ImportIssues& issues);

/// The scene type for a Sweet Home 3D room name, or "" when the name is not in the table.
/// Case and "#2"-style numbering are ignored; words are matched, so "Bedroom #1", "Bedrom #3",
/// "Master bedroom" -> bedroom. Table: bed(room) -> bedroom; living, salon, lounge -> living
/// room; kitchen -> kitchen; bath(room), toilet, wc, shower -> bathroom; office, study ->
/// office; dining -> dining room; corridor, hall, entrance, entry -> hallway; laundry ->
/// laundry; garage -> garage; dressing, closet -> closet; terrace, balcony -> balcony;
/// attic -> attic; basement, cellar -> basement.
std::string sh3dRoomType(const std::string& room_name);

}  // namespace kbuild
