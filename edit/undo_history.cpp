#include "edit/undo_history.h"

#include <stdexcept>

namespace dovetail {

bool UndoHistory::record(std::unique_ptr<Command> command) {
    if (gestureOpen_ && newestInGesture_ && steps_[position_ - 1]->mergeWith(*command)) {
        // The saved state was the one before this merge: no step leads there now.
        if (cleanPosition_ == position_) cleanPosition_.reset();
        return true;
    }
    if (cleanPosition_ && *cleanPosition_ > position_) cleanPosition_.reset();  // it was a redo step
    steps_.resize(position_);
    steps_.push_back(std::move(command));
    ++position_;
    newestInGesture_ = gestureOpen_;
    return false;
}

Command* UndoHistory::undo(Scene& scene) {
    if (position_ == 0) return nullptr;
    newestInGesture_ = false;
    Command* step = steps_[--position_].get();
    step->revert(scene);
    return step;
}

Command* UndoHistory::redo(Scene& scene) {
    if (position_ == steps_.size()) return nullptr;
    newestInGesture_ = false;
    Command* step = steps_[position_++].get();
    step->apply(scene);
    return step;
}

void UndoHistory::beginGesture() {
    if (gestureOpen_) throw std::logic_error("beginGesture: a gesture is already open");
    gestureOpen_ = true;
    newestInGesture_ = false;
}

void UndoHistory::endGesture() {
    if (!gestureOpen_) throw std::logic_error("endGesture: no gesture is open");
    gestureOpen_ = false;
}

std::unique_ptr<Command> UndoHistory::cancelGesture(Scene& scene) {
    endGesture();
    if (!newestInGesture_) return nullptr;
    newestInGesture_ = false;
    std::unique_ptr<Command> step = std::move(steps_[--position_]);
    steps_.resize(position_);
    step->revert(scene);
    return step;
}

}  // namespace dovetail
