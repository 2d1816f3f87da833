#pragma once
// Advancing the scalpel along its path: one undoable edit that sets the
// path's depth and the scalpel mesh's pose with it (planning/scalpel_path.h
// places it). Its JSON form (a session event, without "t"):
//
//   {"scalpel": "MESH NAME", "depth": 12.5}       the path whose mesh it is; the pose the path's
//   {"scalpel": "MESH NAME", "depth": 12.5, "transform": [16 numbers, row-major]}
//                                                 the pose as given (what an undo restores: the
//                                                 mesh may have been moved by hand)
#include <optional>

#include "edit/command.h"
#include "edit/command_registry.h"

namespace dovetail {

class SetScalpelDepth final : public Command {
public:
    // The path whose mesh is `mesh`; without `transform` the pose is the path's at `depth`.
    SetScalpelDepth(ObjectId mesh, double depth, std::optional<glm::dmat4> transform = std::nullopt);

    double depth() const { return depth_; }

    const char* kind() const override { return "scalpel depth"; }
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
    double depth_;
    std::optional<glm::dmat4> transform_;
    double depthBefore_ = 0.0;
    glm::dmat4 transformBefore_{1.0};
};

// Registers SetScalpelDepth's reader (CommandRegistry::standard holds it).
void addScalpelDepthCommand(CommandRegistry& registry);

}  // namespace dovetail
