#include "io/session_scene.h"

#include <filesystem>

#include "io/input_error.h"
#include "io/scene_file.h"

namespace dovetail {

namespace fs = std::filesystem;

std::string sessionScenePath(const SessionFile& session) {
    return (fs::path(session.directory) / session.header.scene).string();
}

Scene sessionStartScene(const SessionFile& session, bool force, std::vector<std::string>& warnings) {
    std::string scenePath = sessionScenePath(session);
    if (!session.header.sceneJson.is_null()) {
        std::string folder = fs::path(scenePath).parent_path().string();
        return parseSceneText(session.header.sceneJson.dump(), session.label + ": line 1: scene_json",
                              folder.empty() ? "." : folder);
    }
    if (!fs::exists(scenePath))
        throw InputError(session.label, "line 1: scene", "the scene file " + scenePath + " does not exist");
    std::string hash = fileSha256(scenePath);
    if (hash != session.header.sceneSha256) {
        std::string message = "the scene file " + scenePath + " is not the one recorded (SHA-256 " + hash +
                              ", recorded " + session.header.sceneSha256 + ")";
        if (!force) throw InputError(session.label, "line 1: scene_sha256", message + "; --force replays it anyway");
        warnings.push_back(session.label + ": " + message);
    }
    return loadSceneFile(scenePath);
}

}  // namespace dovetail
