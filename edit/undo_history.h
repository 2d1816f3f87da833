#pragma once
// The Document's one list of undo steps, with gestures and the saved position.
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "edit/command.h"

namespace dovetail {

class UndoHistory {
public:
    // Takes `command`, just applied, as the newest step, dropping every redo
    // step; or merges it into the newest step when a gesture is open, that
    // step was recorded in this gesture (nothing undone or redone since) and
    // it accepts (Command::mergeWith). Returns true when it merged.
    bool record(std::unique_ptr<Command> command);

    // Reverts the newest step (redo applies it again); returns it, or nullptr
    // when there is nothing to undo (redo).
    Command* undo(Scene& scene);
    Command* redo(Scene& scene);
    const Command* nextUndo() const { return position_ > 0 ? steps_[position_ - 1].get() : nullptr; }
    const Command* nextRedo() const { return position_ < steps_.size() ? steps_[position_].get() : nullptr; }
    size_t undoCount() const { return position_; }
    size_t redoCount() const { return steps_.size() - position_; }

    // Throw std::logic_error when a gesture is already open (not open).
    void beginGesture();
    void endGesture();
    // Closes the open gesture (std::logic_error when none is) and, when it
    // recorded a step, reverts that step and forgets it: returns it, or nullptr.
    std::unique_ptr<Command> cancelGesture(Scene& scene);
    bool gestureOpen() const { return gestureOpen_; }

    // The scene as it is now is the saved one; isClean until a step is
    // recorded, undone or redone away from it.
    void markClean() { cleanPosition_ = position_; }
    bool isClean() const { return cleanPosition_ == position_; }

private:
    std::vector<std::unique_ptr<Command>> steps_;
    size_t position_ = 0;  // steps applied; the newest applied is steps_[position_ - 1]
    // How many steps were applied when the scene was saved; none once no
    // sequence of undo and redo leads back there.
    std::optional<size_t> cleanPosition_ = 0;
    bool gestureOpen_ = false;
    bool newestInGesture_ = false;
};

}  // namespace dovetail
