#pragma once
// The edit model: a Document owns the Scene and its one undo history, and
// every change to the scene is a Command executed through it. No GL, no
// ImGui, no files (io/plan_file.h saves the scene; io/ parses the JSON values).
//
//   Document document(loadSceneFile(path));         // ids given to objects without one
//   document.beginGesture();                         // a drag starts
//   document.execute(std::make_unique<SetMeshPose>(meshId, transform));  // each mouse move
//   document.endGesture();                           // the drag is one undo step
//   document.undo(); document.redo();
//   savePlanFile(document.scene(), path); document.markSaved();
//
// - Commands (command.h) set absolute values: the concrete ones are in
//   scene_commands.h (mesh pose, appearance, visibility; volume transfer
//   function, visibility, opacity scale; render settings; camera), each with
//   a JSON form (Command::toJson) that CommandRegistry::standard().fromJson
//   reads back: the session event form. New command types: a Property
//   description (property_command.h) or a Command subclass, added to the
//   registry (addSceneCommands).
// - Objects are named by id in code (Mesh::id, Volume::id: stable, saved in
//   the plan) and by name in JSON (nameClashes() in scene/scene_objects.h says
//   which names are not unique).
// - History: execute records undo steps (Command::isUndoStep; the camera's
//   are not by default) and drops the redo steps; inside an open gesture,
//   consecutive commands of one kind on one object merge into one step;
//   never across gestures. isModified() compares with the last markSaved().
// - Observers: a listener hears every command that changed the scene, as
//   applied: executed, redone, or, for an undo, the command's inverse (so a
//   recorder writes each as one event and replaying them reproduces the
//   scene). changes() collects a ChangeReport (change_report.h) per object id
//   for the renderer, which reads and clears it each frame; undo and redo
//   report what the command reports.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "edit/change_report.h"
#include "edit/command.h"
#include "edit/undo_history.h"
#include "scene/scene.h"

namespace dovetail {

// How a command reached the scene, for listeners.
enum class CommandOrigin { Executed, Undone, Redone };

class Document {
public:
    // Takes the scene; objects without an id get one (assignObjectIds: throws
    // std::invalid_argument when two share an id).
    explicit Document(Scene scene);
    Document(const Document&) = delete;
    Document& operator=(const Document&) = delete;

    const Scene& scene() const { return scene_; }

    // Checks the command (Command::check: throws std::invalid_argument, and
    // nothing happens), applies it, reports its changes, tells the listeners
    // and, if it is an undo step, records it (merging inside a gesture).
    // Returns false, doing nothing, when it would change nothing.
    bool execute(std::unique_ptr<Command> command);

    // A gesture (a drag, a slider held) groups what is executed while it is
    // open. Throw std::logic_error when already open (not open).
    void beginGesture() { history_.beginGesture(); }
    void endGesture() { history_.endGesture(); }
    bool gestureOpen() const { return history_.gestureOpen(); }
    // Esc during a drag: closes the gesture, undoes what it did and leaves no
    // redo step for it (listeners hear the inverse, as for an undo). False
    // when the gesture changed nothing. Throws std::logic_error when none is open.
    bool cancelGesture();

    bool canUndo() const { return history_.undoCount() > 0; }
    bool canRedo() const { return history_.redoCount() > 0; }
    // Return false when there is nothing to undo (redo).
    bool undo();
    bool redo();
    // The menu's words for the step undo (redo) would take; empty when none.
    std::string undoName() const;
    std::string redoName() const;
    size_t undoCount() const { return history_.undoCount(); }
    size_t redoCount() const { return history_.redoCount(); }

    // Whether the scene differs from the one last saved (or the one given):
    // undoing back to the saved step makes it unmodified again.
    bool isModified() const { return !history_.isClean(); }
    void markSaved() { history_.markClean(); }

    // Everything changed since the last clearChanges.
    const ChangeReport& changes() const { return changes_; }
    void clearChanges() { changes_.clear(); }

    // `command` is as applied: for CommandOrigin::Undone, the inverse of the
    // step undone. Valid only during the call.
    using Listener = std::function<void(const Command& command, CommandOrigin origin)>;
    using ListenerId = uint64_t;
    ListenerId addListener(Listener listener);
    void removeListener(ListenerId id);

private:
    void notify(const Command& command, CommandOrigin origin);

    Scene scene_;
    UndoHistory history_;
    ChangeReport changes_;
    std::vector<std::pair<ListenerId, Listener>> listeners_;
    ListenerId nextListener_ = 1;
};

}  // namespace dovetail
