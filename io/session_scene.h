#pragma once
// The scene a session starts from (docs/session-format.md): the copy its
// header embeds (version 2), or else the scene file it names, checked
// against the recorded SHA-256.
#include <string>
#include <vector>

#include "io/session_file.h"
#include "scene/scene.h"

namespace dovetail {

// The embedded copy is read as the scene file was, its file names from the
// scene file's folder; a broken copy throws InputError naming the session
// file and "line 1: scene_json". Without a copy, the scene file must exist
// and match the hash; `force` replays a changed one, with a warning added
// to `warnings`.
Scene sessionStartScene(const SessionFile& session, bool force, std::vector<std::string>& warnings);

// The scene file the header names, as reached from here.
std::string sessionScenePath(const SessionFile& session);

}  // namespace dovetail
