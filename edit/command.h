#pragma once
// One edit of the scene (document.h describes the edit model).
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "edit/change_report.h"
#include "scene/scene.h"

namespace dovetail {

class Command {
public:
    virtual ~Command() = default;

    // The kind of edit ("mesh pose"): only commands of one kind on one object merge.
    virtual const char* kind() const = 0;
    // Words for the undo menu: "Move 'cranial plate'".
    virtual std::string name(const Scene& scene) const = 0;

    // Throws std::invalid_argument, naming the problem, unless the command can
    // apply to `scene`: its object exists and its value is one a scene file
    // can hold (so the plan can always be saved and read back).
    virtual void check(const Scene& scene) const = 0;
    // True when applying it would leave `scene` as it is.
    virtual bool isNoOp(const Scene& scene) const = 0;
    // Sets its value, keeping what it replaced; revert puts that back. Calls
    // alternate, apply first, each on the scene as the other left it.
    virtual void apply(Scene& scene) = 0;
    virtual void revert(Scene& scene) = 0;
    // After apply: a command that sets what revert sets (what an undo did, for
    // listeners: a recorder writes it like any other edit).
    virtual std::unique_ptr<Command> inverse() const = 0;
    // Takes in `later`, applied just after this one: this then reverts to the
    // scene before itself and re-applies to the scene after `later`. Returns
    // false, changing nothing, unless `later` is of the same kind on the same object.
    virtual bool mergeWith(const Command& later) = 0;
    // What apply and revert change.
    virtual void reportChanges(ChangeReport& report) const = 0;
    // The session event form, without "t": `{"mesh": "NAME", "transform": [...]}`;
    // objects by name. CommandRegistry::fromJson reads it back.
    virtual nlohmann::json toJson(const Scene& scene) const = 0;

    // Executing an undo step adds it to the history; other commands (the
    // camera's, by default) are applied, reported and heard, not undone.
    bool isUndoStep() const { return undoStep_; }
    void setUndoStep(bool undoStep) { undoStep_ = undoStep; }

protected:
    explicit Command(bool undoStep) : undoStep_(undoStep) {}

private:
    bool undoStep_;
};

}  // namespace dovetail
