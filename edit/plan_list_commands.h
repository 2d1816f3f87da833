#pragma once
// A plan list set whole: the landmark pairs, the measurements or the scalpel
// paths. A recording's starting state and a replay's rewind set each list to
// what the document holds (scene_commands.h, currentStateCommands), whatever
// the scene file had; the panels edit items one by one (plan_commands.h,
// scalpel_path_command.h). One undo step. JSON forms (session events, less
// "t") are the plan's own lists (docs/scene-format.md):
//
//   SetLandmarks     {"landmarks": [{"name": "L1", "mesh": "MESH", "fixed": [x, y, z], "moving": [x, y, z]}, ...]}
//   SetMeasurements  {"measurements": [{"name": "gap", "points": [[x, y, z], ...]}, ...]}
//   SetScalpelPaths  {"scalpel_paths": [{"mesh": "MESH", "entry": [x, y, z], "target": [x, y, z], ...}, ...]}
//
// Setting the paths moves no blade: a recorded state gives each mesh's pose
// in its own event.
#include <vector>

#include "edit/command.h"
#include "edit/command_registry.h"

namespace dovetail {

// What SetPlanList needs of a list: its key, where the scene holds it, its
// JSON both ways (the plan file's reader and writer).
struct LandmarkList {
    using Item = LandmarkPair;
    static constexpr const char* kKey = "landmarks";
    static std::vector<Item>& of(Scene& scene) { return scene.plan.landmarks; }
    static const std::vector<Item>& of(const Scene& scene) { return scene.plan.landmarks; }
    static std::vector<Item> read(const JsonFields& list, const Scene& scene);
    static nlohmann::json write(const Scene& scene, const std::vector<Item>& items);
};
struct MeasurementList {
    using Item = Measurement;
    static constexpr const char* kKey = "measurements";
    static std::vector<Item>& of(Scene& scene) { return scene.plan.measurements; }
    static const std::vector<Item>& of(const Scene& scene) { return scene.plan.measurements; }
    static std::vector<Item> read(const JsonFields& list, const Scene& scene);
    static nlohmann::json write(const Scene& scene, const std::vector<Item>& items);
};
struct ScalpelPathList {
    using Item = ScalpelPath;
    static constexpr const char* kKey = "scalpel_paths";
    static std::vector<Item>& of(Scene& scene) { return scene.scalpelPaths; }
    static const std::vector<Item>& of(const Scene& scene) { return scene.scalpelPaths; }
    static std::vector<Item> read(const JsonFields& list, const Scene& scene);
    static nlohmann::json write(const Scene& scene, const std::vector<Item>& items);
};

template <typename List>
class SetPlanList final : public Command {
public:
    using Item = typename List::Item;
    explicit SetPlanList(std::vector<Item> items) : Command(true), after_(std::move(items)), before_(after_) {}

    const std::vector<Item>& items() const { return after_; }

    const char* kind() const override { return List::kKey; }
    std::string name(const Scene& scene) const override;
    // Every object named exists, and the list reads back as itself.
    void check(const Scene& scene) const override;
    bool isNoOp(const Scene& scene) const override { return List::of(scene) == after_; }
    void apply(Scene& scene) override;
    void revert(Scene& scene) override { List::of(scene) = before_; }
    std::unique_ptr<Command> inverse() const override;
    bool mergeWith(const Command& later) override;
    void reportChanges(ChangeReport&) const override {}  // drawn by the window's overlay, not the renderer
    nlohmann::json toJson(const Scene& scene) const override { return {{List::kKey, List::write(scene, after_)}}; }

private:
    std::vector<Item> after_, before_;
};

using SetLandmarks = SetPlanList<LandmarkList>;
using SetMeasurements = SetPlanList<MeasurementList>;
using SetScalpelPaths = SetPlanList<ScalpelPathList>;
extern template class SetPlanList<LandmarkList>;
extern template class SetPlanList<MeasurementList>;
extern template class SetPlanList<ScalpelPathList>;

// Registers the three readers (CommandRegistry::standard holds them).
void addPlanListCommands(CommandRegistry& registry);

}  // namespace dovetail
