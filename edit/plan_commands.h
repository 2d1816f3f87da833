#pragma once
// The planning tools' edits: landmark pairs and measurements added, moved and
// removed, and a registration applied to a mesh. JSON forms (session events,
// less their "t"; values as the plan file writes them, io/plan_objects_json.h):
//
//   AddLandmark            {"landmark": "NAME", "add": {"mesh": "MESH", "fixed": [x, y, z],
//                                                     "moving": [x, y, z], "at": 0}}  ("at" optional: list position)
//   MoveLandmark           {"landmark": "NAME", "fixed": [x, y, z], "moving": [x, y, z]}  (either key alone too)
//   RemoveLandmark         {"landmark": "NAME", "remove": true}
//   AddMeasurement         {"measurement": "NAME", "add": {"points": [[x, y, z], ...], "at": 0}}
//   MoveMeasurement        {"measurement": "NAME", "points": [[x, y, z], ...]}
//   RemoveMeasurement      {"measurement": "NAME", "remove": true}
//   SetMeshRegistration    {"mesh": "MESH", "registration": [16 numbers, row-major]}
//   RenameLandmark         {"landmark": "NAME", "rename": "NEW NAME"}
//   RenameMeasurement      {"measurement": "NAME", "rename": "NEW NAME"}
//
// A registration is one undo step that sets the mesh's pose to the fit
// (planning/registration.h computes it); unlike a drag's poses it never
// merges with the moves around it.
#include <optional>
#include <string>

#include "edit/command.h"
#include "edit/property_command.h"
#include "scene/plan_objects.h"

namespace dovetail {

struct MeshRegistrationProperty {
    using Object = Mesh;
    using Value = glm::dmat4;
    static constexpr const char* kKind = "mesh registration";
    static constexpr Change kChange = Change::Placement;
    static constexpr bool kUndoStep = true;
    static std::vector<std::string> keys() { return {"registration"}; }
    static Value get(const Mesh& mesh) { return mesh.transform; }
    static void set(Mesh& mesh, const Value& value) { mesh.transform = value; }
    static std::string name(const std::string& object, const Value&);
    static nlohmann::json toJson(const Value& value);
    static Value fromJson(const JsonFields& event, const Value& current);
};
using SetMeshRegistration = SetProperty<MeshRegistrationProperty>;
extern template class SetProperty<MeshRegistrationProperty>;

enum class PlanEdit { Add, Move, Remove };

// Adds, moves (replaces) or removes one named item of a plan list: Item is
// LandmarkPair or Measurement. Adding needs a new name, moving and removing
// an existing one; a move keeps the name and the list position.
template <typename Item>
class EditPlanItem final : public Command {
public:
    // Add: `item` at `at` (std::nullopt: the end). Move: `item` replaces the
    // one of its name. Remove: `item.name` is removed.
    EditPlanItem(PlanEdit edit, Item item, std::optional<size_t> at = std::nullopt);

    PlanEdit edit() const { return edit_; }
    const Item& item() const { return after_; }

    const char* kind() const override;
    std::string name(const Scene& scene) const override;
    void check(const Scene& scene) const override;
    bool isNoOp(const Scene& scene) const override;
    void apply(Scene& scene) override;
    void revert(Scene& scene) override;
    std::unique_ptr<Command> inverse() const override;
    bool mergeWith(const Command& later) override;
    void reportChanges(ChangeReport&) const override {}  // nothing the renderer draws
    nlohmann::json toJson(const Scene& scene) const override;

private:
    PlanEdit edit_;
    Item after_;                // what is added or moved to; for a removal, its name
    Item before_;               // what a move or a removal replaced
    std::optional<size_t> at_;  // where an add puts it; where a removal took it from
};

using EditLandmark = EditPlanItem<LandmarkPair>;
using EditMeasurement = EditPlanItem<Measurement>;
extern template class EditPlanItem<LandmarkPair>;
extern template class EditPlanItem<Measurement>;

// Renames one item of a plan list (LandmarkPair or Measurement), in place:
// one undo step, the item keeping its points and list position. The new name
// must be free and not empty.
template <typename Item>
class RenamePlanItem final : public Command {
public:
    RenamePlanItem(std::string from, std::string to);

    const char* kind() const override;
    std::string name(const Scene& scene) const override;
    void check(const Scene& scene) const override;
    bool isNoOp(const Scene&) const override { return from_ == to_; }
    void apply(Scene& scene) override;
    void revert(Scene& scene) override;
    std::unique_ptr<Command> inverse() const override;
    bool mergeWith(const Command&) override { return false; }
    void reportChanges(ChangeReport&) const override {}  // nothing the renderer draws
    nlohmann::json toJson(const Scene& scene) const override;

private:
    std::string from_, to_;
};

using RenameLandmark = RenamePlanItem<LandmarkPair>;
using RenameMeasurement = RenamePlanItem<Measurement>;
extern template class RenamePlanItem<LandmarkPair>;
extern template class RenamePlanItem<Measurement>;

// Registers every command above with `registry` (CommandRegistry::standard holds them).
void addPlanCommands(CommandRegistry& registry);

}  // namespace dovetail
