#pragma once
// Records a Document's edits as a session file (docs/session-format.md): a
// listener that writes and flushes one line per command as applied
// (executed, undone as its inverse, redone), so a killed process loses at
// most the line being written.
//
//   Document document(loadSceneFile(scenePath));
//   SessionRecorder recorder(document, "rehearsal.jsonl", scenePath);
//   ... edits through document ...        // each one line, t from the clock
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "edit/document.h"
#include "io/session_file.h"

namespace dovetail {

class SessionRecorder {
public:
    // Seconds since recording started; injectable so tests write exact times.
    using Clock = std::function<double()>;
    // The steady clock, zero now.
    static Clock steadyClock();

    // Writes the header to `sessionPath` (replacing it) naming `scenePath`,
    // relative to the session's folder, with its SHA-256, and starts
    // listening. With `writeCurrentState`, the document's state is written
    // first as events at t = 0 (recording a document already edited since
    // the scene file was read). Throws InputError naming the scene when names
    // of its objects clash (events name objects), or the session file when
    // it cannot be written. `leadingEvents` (a replayed session continued,
    // docs/session-format.md) are written first as they are; the current
    // state then follows at the clock's time. The header embeds the scene
    // file's JSON as read now (replay starts from it, whatever is saved over
    // the file meanwhile), or `startScene` with its hash when given (a
    // continued session keeps the scene its events started from).
    SessionRecorder(Document& document, const std::string& sessionPath, const std::string& scenePath,
                    Clock clock = steadyClock(), bool writeCurrentState = false,
                    const std::vector<SessionEvent>& leadingEvents = {}, const nlohmann::json& startScene = nullptr,
                    const std::string& startSceneSha256 = "");
    ~SessionRecorder();
    SessionRecorder(const SessionRecorder&) = delete;
    SessionRecorder& operator=(const SessionRecorder&) = delete;

    size_t eventsWritten() const { return events_; }
    const std::string& path() const { return path_; }

private:
    void write(double t, const Command& command);
    void writeLine(const std::string& line);

    Document& document_;
    std::string path_;
    Clock clock_;
    std::FILE* file_ = nullptr;
    Document::ListenerId listener_ = 0;
    double lastTime_ = 0.0;
    size_t events_ = 0;
};

}  // namespace dovetail
