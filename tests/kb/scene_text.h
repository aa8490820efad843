// Scene file text for the tests of the scene codec (kb_tests) and of kbuild's scene reader
// (kbuild_tests): a valid scene around an "objects" array, and a desk to put in it.
#pragma once

#include <string>

namespace kbtest {

/// A valid scene around the given "objects" array text; `extra` adds top-level members. The
/// first object starts on line 4 when `extra` has no newline.
inline std::string sceneWith(const std::string& objects, const std::string& extra = "") {
  return R"({"format": "sceneseer-scene", "version": 1, "id": "test-scene", "scene_type": "office",
 "room": {"name": "study", "polygon": [[0, 0], [4, 0], [4, 3], [0, 3]], "height_m": 2.5},)" +
         extra + "\n \"objects\": [\n" + objects + "\n]}";
}

/// A desk on the floor, id "desk-1", against the north wall of sceneWith's room.
inline constexpr const char* kDesk =
    R"({"id": "desk-1", "category": "desk", "position_m": [2, 2.6, 0], "yaw_rad": 0,
  "size_m": [1.4, 0.7, 0.75], "support": {"parent": "floor"}})";

}  // namespace kbtest
