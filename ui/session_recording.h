#pragma once
// Record from the viewer's panel: a new session of the document from now on.
// While a session is replayed (ui/replay_timeline.h) the recording continues
// it, so that it replays to the same state (docs/session-format.md,
// "Recording from a replay"): the replayed session's scene in the header,
// then the events applied so far as they are in its file, then the state at
// the timeline's time (the user's edits since a takeover), then each edit at
// that time plus the seconds since Record.
#include <memory>
#include <string>

#include "edit/document.h"
#include "edit/session_recorder.h"
#include "ui/replay_timeline.h"

namespace dovetail {

// `scenePath`: the scene file the viewer opened. `timeline`: the session
// replayed, or null. Throws InputError (the session file cannot be written,
// names clash). `clock`: seconds since Record (tests give their own).
std::unique_ptr<SessionRecorder> startSessionRecording(Document& document, const std::string& sessionPath,
                                                       const std::string& scenePath, const ReplayTimeline* timeline,
                                                       SessionRecorder::Clock clock = SessionRecorder::steadyClock());

}  // namespace dovetail
