#pragma once
// Changing the blade of a scalpel path: the path of one mesh becomes the path
// of another (which has none), in the same place of the list and with all
// its values, and the new blade goes onto it at its depth; the old blade
// stays where it is. One undo step, never merged. Its JSON form (a session
// event, without "t"):
//
//   {"scalpel_path": "OLD MESH", "blade": "NEW MESH"}
//   either with "blade_transform": [16 numbers, row-major]: the new blade's pose as given
//   instead of the path's, and "old_blade_transform": the old blade's pose as given instead
//   of where it is (what an undo restores: the meshes may have been moved by hand)
#include <optional>

#include "edit/command.h"
#include "edit/command_registry.h"

namespace dovetail {

class ChangeScalpelBlade final : public Command {
public:
    ChangeScalpelBlade(ObjectId oldBlade, ObjectId newBlade, std::optional<glm::dmat4> newBladePose = std::nullopt,
                       std::optional<glm::dmat4> oldBladePose = std::nullopt);

    ObjectId oldBlade() const { return old_; }
    ObjectId newBlade() const { return new_; }

    const char* kind() const override { return "scalpel blade"; }
    std::string name(const Scene& scene) const override;
    // The old blade has a path; the new one is another mesh, has none, and is
    // not the path's structure.
    void check(const Scene& scene) const override;
    bool isNoOp(const Scene&) const override { return false; }  // check refuses the same mesh
    void apply(Scene& scene) override;
    void revert(Scene& scene) override;
    std::unique_ptr<Command> inverse() const override;
    bool mergeWith(const Command&) override { return false; }
    void reportChanges(ChangeReport& report) const override;
    nlohmann::json toJson(const Scene& scene) const override;

private:
    ObjectId old_, new_;
    std::optional<glm::dmat4> newPose_, oldPose_;  // given poses after
    glm::dmat4 newBefore_{1.0}, oldBefore_{1.0};   // the two poses apply replaced
};

// Registers ChangeScalpelBlade's reader (CommandRegistry::standard holds it).
void addScalpelBladeCommand(CommandRegistry& registry);

}  // namespace dovetail
