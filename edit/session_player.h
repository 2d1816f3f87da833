#pragma once
// A session's timeline applied to a Document: the state at time T is the
// scene with every event whose t <= T applied, in file order, each through
// Document::execute (so listeners and the change report see them as edits).
//
//   SessionFile session = readSessionFile(path);
//   Document document(loadSceneFile(scenePath));
//   SessionPlayer player(document, session);   // every event checked first
//   player.advanceTo(2.5);                      // the state at t = 2.5 s
#include <set>
#include <string>

#include "edit/document.h"
#include "io/session_file.h"

namespace dovetail {

class SessionPlayer {
public:
    // Checks every event before anything is applied, each against the scene
    // as the events before it leave it (objects named, keys, values; a
    // scalpel depth needs the path an earlier event added), on a copy of the
    // document's scene. Keys of "render" events in
    // `pinnedRenderKeys` ("width", "slices") are dropped, so values given on
    // the command line hold for the whole replay. Throws InputError naming
    // the session file and the line.
    SessionPlayer(Document& document, SessionFile session, std::set<std::string> pinnedRenderKeys = {});

    const SessionFile& session() const { return session_; }
    size_t eventCount() const { return session_.events.size(); }
    // The last event's t; 0 without events.
    double duration() const;
    double eventTime(size_t index) const { return session_.events[index].t; }
    // Events applied so far: the first applied() of the file.
    size_t applied() const { return next_; }

    // Applies every event not yet applied with t <= `time`; returns how many.
    size_t advanceTo(double time);
    // Applies the next event; false when none is left.
    bool step();

private:
    std::unique_ptr<Command> command(const SessionEvent& event, const Scene& scene) const;
    std::string source(const SessionEvent& event) const;

    Document& document_;
    SessionFile session_;
    std::set<std::string> pinnedRenderKeys_;
    size_t next_ = 0;
};

}  // namespace dovetail
