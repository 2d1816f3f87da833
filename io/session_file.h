#pragma once
// Session files (docs/session-format.md): JSON Lines, a header then one event
// per line, each a time "t" in seconds and one change in the edit commands'
// JSON form (edit/scene_commands.h). This reads and writes the lines; what an
// event does to a scene is the edit model's business (edit/session_player.h).
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace dovetail {

// 2: the header carries the starting scene ("scene_json"); 1 is still read.
constexpr int kSessionFormatVersion = 2;

struct SessionHeader {
    std::string scene;        // the scene file, relative to the session file's folder
    std::string sceneSha256;  // of the scene file's bytes, lower-case hex
    std::string recorded;     // ISO 8601 UTC, informational
    // The scene file's JSON as it was when recording started (version 2), so
    // the session replays from there whatever is saved over the file later;
    // null in version 1 sessions. Its file names resolve from the folder of
    // `scene`, as the original's did.
    nlohmann::json sceneJson;
};

struct SessionEvent {
    double t = 0.0;          // seconds since the start
    nlohmann::json change;   // the event less "t": one command's JSON form
    int line = 0;            // 1-based line in the file, for messages
};

struct SessionFile {
    SessionHeader header;
    std::vector<SessionEvent> events;  // t non-decreasing
    std::vector<std::string> warnings; // a truncated last line
    std::string label;                 // the file as named in messages
    std::string directory;             // where `header.scene` is relative to
};

// Reads a session file. A last line without its newline that is not JSON is a
// write cut short (the recorder flushes whole lines): skipped, with a warning.
// Any other bad line throws InputError naming the file and "line N".
SessionFile readSessionFile(const std::string& path);
// The same from text; `label` names it in messages.
SessionFile parseSessionText(const std::string& text, const std::string& label, const std::string& directory);

// One line each, newline included.
std::string sessionHeaderLine(const SessionHeader& header);
std::string sessionEventLine(double t, const nlohmann::json& change);

// The file's SHA-256, lower-case hex. Throws InputError when unreadable.
std::string fileSha256(const std::string& path);
// The same of bytes in memory.
std::string textSha256(const std::string& bytes);
// Now, as "2026-12-14T01:30:00Z".
std::string isoTimeNow();

}  // namespace dovetail
