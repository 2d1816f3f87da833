#include "ui/replay_timeline.h"

#include <algorithm>

#include "edit/command_registry.h"
#include "edit/scene_commands.h"

namespace dovetail {

std::vector<nlohmann::json> stateChanges(const Scene& scene) {
    std::vector<nlohmann::json> changes;
    for (const auto& command : currentStateCommands(scene)) changes.push_back(command->toJson(scene));
    return changes;
}

ReplayTimeline::ReplayTimeline(Document& document, SessionFile session, std::string scenePath)
    : document_(document), session_(std::move(session)), scenePath_(std::move(scenePath)),
      initialState_(stateChanges(document.scene())) {
    player_ = std::make_unique<SessionPlayer>(document_, session_);  // checks every event
    listener_ = document_.addListener([this](const Command&, CommandOrigin) {
        if (applying_) return;
        takenOver_ = true;
        playing_ = false;
    });
    goToEvent(eventsUpTo(0.0));  // the state at time 0: the events of t = 0 are due
}

ReplayTimeline::~ReplayTimeline() { document_.removeListener(listener_); }

double ReplayTimeline::duration() const { return session_.events.empty() ? 0.0 : session_.events.back().t; }

size_t ReplayTimeline::applied() const { return player_->applied(); }

std::vector<SessionEvent> ReplayTimeline::appliedEvents() const {
    return {session_.events.begin(), session_.events.begin() + static_cast<std::ptrdiff_t>(applied())};
}

size_t ReplayTimeline::eventsUpTo(double time) const {
    auto after = std::upper_bound(session_.events.begin(), session_.events.end(), time,
                                  [](double t, const SessionEvent& event) { return t < event.t; });
    return static_cast<size_t>(after - session_.events.begin());
}

void ReplayTimeline::play() {
    if (takenOver_ || time_ >= duration()) seek(time_ >= duration() ? 0.0 : time_);
    playing_ = true;
}

void ReplayTimeline::setSpeed(double speed) { speed_ = std::clamp(speed, kSlowest, kFastest); }

bool ReplayTimeline::advance(double wallSeconds) {
    if (!playing_) return false;
    const size_t before = applied();
    const double previous = time_;
    time_ = std::min(duration(), time_ + std::max(0.0, wallSeconds) * speed_);
    goToEvent(eventsUpTo(time_));
    if (time_ >= duration()) playing_ = false;
    return applied() != before || time_ != previous;
}

void ReplayTimeline::seek(double time) {
    playing_ = false;
    time_ = std::clamp(time, 0.0, duration());
    goToEvent(eventsUpTo(time_));
}

void ReplayTimeline::stepForward() {
    playing_ = false;
    size_t next = std::min(applied() + 1, eventCount());
    goToEvent(next);
    time_ = next == 0 ? 0.0 : session_.events[next - 1].t;
}

void ReplayTimeline::stepBack() {
    playing_ = false;
    size_t previous = applied() > 0 ? applied() - 1 : 0;
    goToEvent(previous);
    time_ = previous == 0 ? 0.0 : session_.events[previous - 1].t;
}

void ReplayTimeline::rewind() {
    // The scene file's values again, every recordable property: the events
    // then apply on the state the session started from.
    for (const nlohmann::json& change : initialState_)
        document_.execute(CommandRegistry::standard().fromJson(change, document_.scene(), "the scene file"));
    player_ = std::make_unique<SessionPlayer>(document_, session_);
    takenOver_ = false;
}

void ReplayTimeline::goToEvent(size_t count) {
    applying_ = true;
    try {
        if (count < applied() || takenOver_) rewind();
        while (applied() < count) player_->step();
    } catch (...) {
        applying_ = false;
        throw;
    }
    applying_ = false;
}

}  // namespace dovetail
