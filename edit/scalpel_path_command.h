#pragma once
// Adding, changing and removing a scalpel path (scene/planning_setups.h): one
// undoable edit of the path that a mesh is the blade of, which places the
// blade on the path as it goes (planning/scalpel_path.h). The depth alone
// moves through SetScalpelDepth (scalpel_depth_command.h). JSON forms (session
// events, without "t"; the path's keys as scalpel_paths[i] holds them, less "mesh"):
//
//   {"scalpel_path": "MESH", "set": {"entry": [x, y, z], "target": [x, y, z], "depth": 0, "margin": 2,
//                                     "volume": "NAME", "threshold": 120, "profile_samples": 64}}
//        adds the path (at the end, or at "at": n) or replaces the one the mesh has
//   {"scalpel_path": "MESH", "remove": true}
//   either with "transform": [16 numbers, row-major]: the mesh's pose as given
//        instead of the path's (what an undo restores: the mesh may have been moved by hand)
#include <optional>

#include "edit/command.h"
#include "edit/command_registry.h"

namespace dovetail {

class EditScalpelPath final : public Command {
public:
    // Sets the path of `path.mesh` (adding it at `at`, default the end, when
    // the mesh has none) and places the mesh on it at its depth.
    static std::unique_ptr<EditScalpelPath> set(const ScalpelPath& path, std::optional<size_t> at = std::nullopt);
    // Removes the path of `mesh`; the mesh stays where it is.
    static std::unique_ptr<EditScalpelPath> remove(ObjectId mesh);

    // `path` std::nullopt: a removal; `transform`: the mesh's pose after, instead of the path's.
    EditScalpelPath(ObjectId mesh, std::optional<ScalpelPath> path, std::optional<glm::dmat4> transform,
                    std::optional<size_t> at);

    const std::optional<ScalpelPath>& path() const { return after_; }

    const char* kind() const override { return "scalpel path"; }
    std::string name(const Scene& scene) const override;
    void check(const Scene& scene) const override;
    bool isNoOp(const Scene& scene) const override;
    void apply(Scene& scene) override;
    void revert(Scene& scene) override;
    std::unique_ptr<Command> inverse() const override;
    bool mergeWith(const Command& later) override;
    void reportChanges(ChangeReport& report) const override;
    nlohmann::json toJson(const Scene& scene) const override;

private:
    glm::dmat4 poseIn(const Scene& scene) const;

    ObjectId mesh_;
    std::optional<ScalpelPath> after_;     // std::nullopt: removed
    std::optional<glm::dmat4> transform_;  // the pose after, when given
    std::optional<size_t> at_;             // where an added path goes
    std::optional<ScalpelPath> before_;    // what apply replaced (std::nullopt: the mesh had none)
    size_t indexBefore_ = 0;               // and where it was
    glm::dmat4 transformBefore_{1.0};
    bool applied_ = false;
};

// Registers EditScalpelPath's reader (CommandRegistry::standard holds it).
void addScalpelPathCommand(CommandRegistry& registry);

}  // namespace dovetail
