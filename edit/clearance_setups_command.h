#pragma once
// The scene's clearance set-ups replaced as a whole (one added, one removed,
// a band limit edited in the clearance panel): one undoable edit. Its JSON
// form (a session event, without "t") is the plan's own list
// (docs/scene-format.md, "clearances"):
//
//   {"clearances": [{"mesh": "plate", "volume": "head", "threshold": 300,
//                    "bands": {"red_below": 2, "amber_below": 5}}, ...]}
#include <vector>

#include "edit/command.h"
#include "edit/command_registry.h"

namespace dovetail {

class SetClearances final : public Command {
public:
    explicit SetClearances(std::vector<ClearanceSetup> setups);

    const std::vector<ClearanceSetup>& setups() const { return after_; }

    const char* kind() const override { return "clearances"; }
    std::string name(const Scene& scene) const override;
    void check(const Scene& scene) const override;
    bool isNoOp(const Scene& scene) const override { return scene.clearances == after_; }
    void apply(Scene& scene) override;
    void revert(Scene& scene) override { scene.clearances = before_; }
    std::unique_ptr<Command> inverse() const override;
    bool mergeWith(const Command& later) override;
    // The measured meshes' appearance: the view colours them by their bands.
    void reportChanges(ChangeReport& report) const override;
    nlohmann::json toJson(const Scene& scene) const override;

private:
    std::vector<ClearanceSetup> after_, before_;
};

// Registers SetClearances' reader (CommandRegistry::standard holds it).
void addClearancesCommand(CommandRegistry& registry);

}  // namespace dovetail
