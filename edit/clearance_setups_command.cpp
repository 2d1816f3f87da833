#include "edit/clearance_setups_command.h"

#include <stdexcept>
#include <string>

#include "io/input_error.h"
#include "io/planning_setups_file.h"
#include "scene/scene_objects.h"

namespace dovetail {

SetClearances::SetClearances(std::vector<ClearanceSetup> setups)
    : Command(true), after_(std::move(setups)), before_(after_) {}

std::string SetClearances::name(const Scene& scene) const {
    // Against what it replaces: the scene's list before it is applied, the one it kept after.
    const std::vector<ClearanceSetup>& replaced = scene.clearances == after_ ? before_ : scene.clearances;
    if (after_.size() > replaced.size()) return "Add clearance";
    if (after_.size() < replaced.size()) return "Remove clearance";
    return "Edit clearance";
}

void SetClearances::check(const Scene& scene) const {
    for (const ClearanceSetup& setup : after_) {
        if (!findMesh(scene, setup.mesh))
            throw std::invalid_argument("clearances: no mesh has the id " + std::to_string(setup.mesh));
        const bool found = setup.structure.isVolume() ? findVolume(scene, setup.structure.object) != nullptr
                                                      : findMesh(scene, setup.structure.object) != nullptr;
        if (!found)
            throw std::invalid_argument("clearances: no " + std::string(setup.structure.isVolume() ? "volume" : "mesh") +
                                        " has the id " + std::to_string(setup.structure.object));
    }
    // By round trip through the plan's own reader, like every command's value.
    try {
        nlohmann::json written = clearancesJson(scene, after_);
        if (readClearances(JsonFields(written, "clearances", "clearances"), scene) != after_)
            throw std::invalid_argument("clearances: the set-ups do not read back as themselves: " + written.dump());
    } catch (const InputError& error) {
        throw std::invalid_argument(error.what());
    }
}

void SetClearances::apply(Scene& scene) {
    before_ = scene.clearances;
    scene.clearances = after_;
}

std::unique_ptr<Command> SetClearances::inverse() const {
    auto inverse = std::make_unique<SetClearances>(before_);
    inverse->before_ = after_;
    return inverse;
}

bool SetClearances::mergeWith(const Command& later) {
    auto* same = dynamic_cast<const SetClearances*>(&later);
    if (!same) return false;
    after_ = same->after_;
    return true;
}

void SetClearances::reportChanges(ChangeReport& report) const {
    for (const auto* setups : {&after_, &before_})
        for (const ClearanceSetup& setup : *setups) report.addObject(setup.mesh, Change::Appearance);
}

nlohmann::json SetClearances::toJson(const Scene& scene) const {
    return {{"clearances", nlohmann::json::parse(clearancesJson(scene, after_).dump())}};
}

void addClearancesCommand(CommandRegistry& registry) {
    CommandRegistry::Type type;
    type.object = "";
    type.keys = {"clearances"};
    type.read = [](const JsonFields& event, const Scene& scene) -> std::unique_ptr<Command> {
        return std::make_unique<SetClearances>(readClearances(event.child("clearances"), scene));
    };
    registry.add(std::move(type));
}

}  // namespace dovetail
