#include "edit/session_recorder.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "edit/scene_commands.h"
#include "io/input_error.h"
#include "io/session_file.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

namespace fs = std::filesystem;

// The scene as the session's folder reaches it.
std::string sceneFromSession(const std::string& sessionPath, const std::string& scenePath) {
    fs::path folder = fs::absolute(fs::path(sessionPath)).parent_path();
    return fs::absolute(fs::path(scenePath)).lexically_normal().lexically_relative(folder.lexically_normal()).string();
}

}  // namespace

SessionRecorder::Clock SessionRecorder::steadyClock() {
    auto start = std::chrono::steady_clock::now();
    return [start] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
}

SessionRecorder::SessionRecorder(Document& document, const std::string& sessionPath, const std::string& scenePath,
                                 Clock clock, bool writeCurrentState,
                                 const std::vector<SessionEvent>& leadingEvents, const nlohmann::json& startScene,
                                 const std::string& startSceneSha256)
    : document_(document), path_(sessionPath), clock_(std::move(clock)) {
    std::vector<std::string> clashes = nameClashes(document.scene());
    if (!clashes.empty()) {
        std::string message;
        for (const std::string& clash : clashes) message += (message.empty() ? "" : "; ") + clash;
        throw InputError(scenePath, "name", message + ": sessions name objects, so names must be unique to record");
    }
    SessionHeader header;
    header.scene = sceneFromSession(sessionPath, scenePath);
    header.recorded = isoTimeNow();
    if (startScene.is_null()) {
        // The scene's bytes now, hashed and embedded from one read: a Ctrl+S
        // over the file later changes neither.
        std::ifstream in(scenePath, std::ios::binary);
        if (!in) throw InputError(scenePath, "", "cannot read the scene file to record it");
        std::stringstream bytes;
        bytes << in.rdbuf();
        header.sceneSha256 = textSha256(bytes.str());
        header.sceneJson = nlohmann::json::parse(bytes.str(), nullptr, false);
        if (header.sceneJson.is_discarded() || !header.sceneJson.is_object())
            throw InputError(scenePath, "", "not a JSON object: cannot record its scene");
    } else {
        header.sceneSha256 = startSceneSha256;
        header.sceneJson = startScene;
    }
    file_ = std::fopen(sessionPath.c_str(), "wb");
    if (!file_) throw InputError(sessionPath, "", "cannot write the session file");
    writeLine(sessionHeaderLine(header));
    for (const SessionEvent& event : leadingEvents) {
        lastTime_ = event.t;
        writeLine(sessionEventLine(event.t, event.change));
        ++events_;
    }
    const double stateTime = leadingEvents.empty() ? 0.0 : std::max(lastTime_, clock_());
    if (writeCurrentState)
        for (const auto& command : currentStateCommands(document.scene())) write(stateTime, *command);
    listener_ = document_.addListener([this](const Command& command, CommandOrigin) {
        // A clock that steps back (a test's, a changed one) must not break the file's order.
        write(std::max(lastTime_, clock_()), command);
    });
}

SessionRecorder::~SessionRecorder() {
    if (listener_) document_.removeListener(listener_);
    if (file_) std::fclose(file_);
}

void SessionRecorder::write(double t, const Command& command) {
    lastTime_ = t;
    writeLine(sessionEventLine(t, command.toJson(document_.scene())));
    ++events_;
}

void SessionRecorder::writeLine(const std::string& line) {
    // One write and a flush per line: what reaches the file is whole lines,
    // but for the one being written when the process dies.
    if (std::fwrite(line.data(), 1, line.size(), file_) != line.size() || std::fflush(file_) != 0)
        throw InputError(path_, "", "cannot append to the session file");
}

}  // namespace dovetail
