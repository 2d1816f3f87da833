#include "edit/session_player.h"

#include <stdexcept>

#include "edit/command_registry.h"
#include "io/input_error.h"

namespace dovetail {

SessionPlayer::SessionPlayer(Document& document, SessionFile session, std::set<std::string> pinnedRenderKeys)
    : document_(document), session_(std::move(session)), pinnedRenderKeys_(std::move(pinnedRenderKeys)) {
    // Played on a copy: what an event may name (a scalpel's path) can depend
    // on the events before it.
    Scene ahead = document_.scene();
    for (const SessionEvent& event : session_.events) {
        std::unique_ptr<Command> checked = command(event, ahead);
        if (!checked) continue;
        try {
            checked->check(ahead);
        } catch (const std::invalid_argument& error) {
            throw InputError(session_.label, "line " + std::to_string(event.line), error.what());
        }
        checked->apply(ahead);
    }
}

double SessionPlayer::duration() const { return session_.events.empty() ? 0.0 : session_.events.back().t; }

std::string SessionPlayer::source(const SessionEvent& event) const {
    return session_.label + ": line " + std::to_string(event.line);
}

// Null when pinning left the event with nothing to change.
std::unique_ptr<Command> SessionPlayer::command(const SessionEvent& event, const Scene& scene) const {
    const nlohmann::json* change = &event.change;
    nlohmann::json pinned;
    if (!pinnedRenderKeys_.empty() && change->contains("render") && (*change)["render"].is_object()) {
        pinned = *change;
        for (const std::string& key : pinnedRenderKeys_) pinned["render"].erase(key);
        if (pinned["render"].empty() && pinned.size() == 1) return nullptr;
        change = &pinned;
    }
    return CommandRegistry::standard().fromJson(*change, scene, source(event));
}

bool SessionPlayer::step() {
    if (next_ >= session_.events.size()) return false;
    const SessionEvent& event = session_.events[next_++];
    // Built on the scene as it is now: keys an event leaves out keep their current values.
    if (std::unique_ptr<Command> next = command(event, document_.scene())) document_.execute(std::move(next));
    return true;
}

size_t SessionPlayer::advanceTo(double time) {
    size_t count = 0;
    while (next_ < session_.events.size() && session_.events[next_].t <= time && step()) ++count;
    return count;
}

}  // namespace dovetail
