#pragma once
// The panel's session section: the replay timeline (`dovetail view --replay`:
// play, pause, step, scrub, speed) and Record / Stop with a path field. The
// logic is in ui/replay_timeline.h and ui/session_recording.h; this draws it
// and reads its keys (Space: play / pause, '.' / ',': next / previous event,
// ']' / '[': twice / half the speed).
#include <array>
#include <chrono>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "edit/session_recorder.h"
#include "ui/input_queue.h"
#include "ui/replay_timeline.h"
#include "ui/viewer_context.h"

namespace dovetail {

class SessionPanel {
public:
    // `scenePath`: the scene file the document was read from.
    SessionPanel(Document& document, std::string scenePath);

    // Plays `sessionPath` (its scene must be the document's). Errors go to `messages`.
    void startReplay(const std::string& sessionPath, ViewerMessages& messages);
    // `view --record`: the document as the scene file gave it, recorded from now.
    void recordFromStart(const std::string& sessionPath, ViewerMessages& messages);

    bool replaying() const { return timeline_ != nullptr; }
    bool playing() const { return timeline_ && timeline_->playing(); }
    // Each frame: the timeline moves on by the wall clock since the last call.
    void advance();
    void keys(const FrameInput& input);
    void draw(ViewerMessages& messages);
    // For the viewer's state file (window tests): the timeline, the recording,
    // every mesh's pose, and the buttons in window pixels.
    nlohmann::json state(double pixelsPerUnit) const;

private:
    void record(ViewerMessages& messages);
    void stop();

    using Clock = std::chrono::steady_clock;
    Document& document_;
    std::string scenePath_;
    std::unique_ptr<ReplayTimeline> timeline_;
    std::unique_ptr<SessionRecorder> recorder_;
    std::string lastRecorded_;
    std::array<char, 1024> pathField_{};
    Clock::time_point lastAdvance_ = Clock::now();
    nlohmann::json buttons_ = nlohmann::json::object();  // ImGui units, as last drawn
};

}  // namespace dovetail
