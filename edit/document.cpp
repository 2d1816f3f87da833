#include "edit/document.h"

#include <algorithm>

#include "scene/scene_objects.h"

namespace dovetail {

Document::Document(Scene scene) : scene_(std::move(scene)) { assignObjectIds(scene_); }

bool Document::execute(std::unique_ptr<Command> command) {
    command->check(scene_);
    if (command->isNoOp(scene_)) return false;
    command->apply(scene_);
    command->reportChanges(changes_);
    notify(*command, CommandOrigin::Executed);
    if (command->isUndoStep()) history_.record(std::move(command));
    return true;
}

bool Document::undo() {
    Command* step = history_.undo(scene_);
    if (!step) return false;
    step->reportChanges(changes_);
    if (!listeners_.empty()) notify(*step->inverse(), CommandOrigin::Undone);
    return true;
}

bool Document::redo() {
    Command* step = history_.redo(scene_);
    if (!step) return false;
    step->reportChanges(changes_);
    notify(*step, CommandOrigin::Redone);
    return true;
}

bool Document::cancelGesture() {
    std::unique_ptr<Command> step = history_.cancelGesture(scene_);
    if (!step) return false;
    step->reportChanges(changes_);
    if (!listeners_.empty()) notify(*step->inverse(), CommandOrigin::Undone);
    return true;
}

std::string Document::undoName() const {
    const Command* step = history_.nextUndo();
    return step ? step->name(scene_) : std::string();
}

std::string Document::redoName() const {
    const Command* step = history_.nextRedo();
    return step ? step->name(scene_) : std::string();
}

Document::ListenerId Document::addListener(Listener listener) {
    listeners_.emplace_back(nextListener_, std::move(listener));
    return nextListener_++;
}

void Document::removeListener(ListenerId id) {
    std::erase_if(listeners_, [id](const auto& entry) { return entry.first == id; });
}

void Document::notify(const Command& command, CommandOrigin origin) {
    auto listeners = listeners_;  // a listener may remove itself (or add one) while it is called
    for (const auto& [id, listener] : listeners) listener(command, origin);
}

}  // namespace dovetail
