#pragma once
// A recorded session played in the viewer (`dovetail view --replay`): a
// timeline over the session's own times, driving the Document through
// SessionPlayer, so the state at time T is what `dovetail replay` shows at T
// (every event with t <= T, in file order). Playing advances T by the wall
// clock times the speed; a slow frame skips frames, never events. Seeking
// back restores the scene file's values of every recordable property and
// applies the events again from the start (stateChanges below).
//
// The user may take over at any moment: a change to the document that the
// timeline did not make (a drag, a transfer-function point, the camera, an
// undo) pauses playback, and the user's edits are ordinary edits from then
// on. Playing, stepping or seeking again goes back to the session's state.
//
//   ReplayTimeline timeline(document, readSessionFile(path), scenePath);
//   timeline.play();
//   each frame: timeline.advance(secondsSinceLastFrame);
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "edit/document.h"
#include "edit/session_player.h"
#include "io/session_file.h"

namespace dovetail {

// One event change (the JSON form of a command) per recordable property of
// the scene, set to its current value: the render settings, the camera, each
// volume's transfer function, opacity scale and visibility, each mesh's pose,
// appearance and visibility.
std::vector<nlohmann::json> stateChanges(const Scene& scene);

class ReplayTimeline {
public:
    static constexpr double kSlowest = 0.25, kFastest = 4.0;

    // The document must hold the session's scene as read from its file.
    // Checks every event against it (throws InputError naming the session
    // file and the line, like `dovetail replay`), then shows the state at
    // time 0. `scenePath` is the scene file as the viewer opened it (a
    // continued recording names it).
    ReplayTimeline(Document& document, SessionFile session, std::string scenePath);
    ~ReplayTimeline();
    ReplayTimeline(const ReplayTimeline&) = delete;
    ReplayTimeline& operator=(const ReplayTimeline&) = delete;

    const SessionFile& session() const { return session_; }
    const std::string& scenePath() const { return scenePath_; }
    size_t eventCount() const { return session_.events.size(); }
    // The last event's t (0 without events).
    double duration() const;
    // The time the state shows.
    double time() const { return time_; }
    // Events applied: the state is the scene and the first applied() events.
    size_t applied() const;
    // The events applied, as in the file.
    std::vector<SessionEvent> appliedEvents() const;

    bool playing() const { return playing_; }
    // From the start again when at the end.
    void play();
    void pause() { playing_ = false; }
    double speed() const { return speed_; }
    // Clamped to [kSlowest, kFastest].
    void setSpeed(double speed);
    // While playing: T += wallSeconds * speed (up to the end, where it
    // pauses) and every event up to T is applied. False when nothing moved.
    bool advance(double wallSeconds);

    // The state at `time` (clamped to [0, duration]); pauses.
    void seek(double time);
    // The state after the next (previous) event; T becomes that event's t. Pause.
    void stepForward();
    void stepBack();

    // The user changed the document since the timeline last did.
    bool takenOver() const { return takenOver_; }

private:
    // The state after the first `count` events, T left to the caller.
    void goToEvent(size_t count);
    void rewind();
    size_t eventsUpTo(double time) const;

    Document& document_;
    SessionFile session_;
    std::string scenePath_;
    std::vector<nlohmann::json> initialState_;
    std::unique_ptr<SessionPlayer> player_;
    Document::ListenerId listener_ = 0;
    double time_ = 0.0;
    double speed_ = 1.0;
    bool playing_ = false;
    bool applying_ = false;  // the timeline's own changes are not a takeover
    bool takenOver_ = false;
};

}  // namespace dovetail
