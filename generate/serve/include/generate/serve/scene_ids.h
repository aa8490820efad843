// Scene ids of the studio: 128 random bits from the operating system (getrandom through
// std::random_device), written as 32 lower-case hex digits. Unguessable, so that one client
// cannot reach another's scenes, and safe as a folder name by construction.
#pragma once

#include <string>
#include <string_view>

namespace generate::serve {

/// A new random id.
std::string newSceneId();
/// True when `id` has the form newSceneId() returns (checked before it names a folder).
bool isSceneId(std::string_view id);

}  // namespace generate::serve
