#include "ui/session_recording.h"

namespace dovetail {

std::unique_ptr<SessionRecorder> startSessionRecording(Document& document, const std::string& sessionPath,
                                                       const std::string& scenePath, const ReplayTimeline* timeline,
                                                       SessionRecorder::Clock clock) {
    // The whole state is written first in either case: the document may have
    // been edited since the scene file was read.
    if (!timeline) return std::make_unique<SessionRecorder>(document, sessionPath, scenePath, std::move(clock), true);
    const double start = timeline->time();
    SessionRecorder::Clock continued = [start, clock = std::move(clock)] { return start + clock(); };
    // The continued events start where the replayed ones did: from its scene copy, when it has one.
    const SessionHeader& replayed = timeline->session().header;
    return std::make_unique<SessionRecorder>(document, sessionPath, timeline->scenePath(), std::move(continued), true,
                                             timeline->appliedEvents(), replayed.sceneJson, replayed.sceneSha256);
}

}  // namespace dovetail
