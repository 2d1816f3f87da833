#include "ui/planning_state.h"

#include "io/scene_values.h"
#include "planning/measurements.h"
#include "scene/scene_objects.h"

namespace dovetail {

const char* pickToolName(PickTool tool) {
    switch (tool) {
        case PickTool::Landmark: return "landmark";
        case PickTool::Distance: return "distance";
        case PickTool::Angle: return "angle";
        case PickTool::Off: break;
    }
    return "off";
}

nlohmann::json planningStateJson(const Scene& scene, const ScreenView& view, double imageLeft, const PickMode& pick) {
    auto windowPixel = [&](const glm::dvec3& world) {
        const glm::dvec2 p = view.project(world).pixel;
        return nlohmann::json::array({p.x + imageLeft, p.y});
    };
    nlohmann::json state;
    state["pick"] = {{"tool", pickToolName(pick.tool())}, {"prompt", pick.prompt(scene)}, {"pending", nlohmann::json::array()}};
    for (const glm::dvec3& point : pick.pending()) state["pick"]["pending"].push_back(vectorJson(point));
    if (const auto& replacing = pick.replacing())
        state["pick"]["replacing"] = {{"landmark", replacing->name},
                                      {"side", replacing->side == LandmarkSide::Patient ? "patient" : "mesh"}};
    state["landmarks"] = nlohmann::json::array();
    for (const LandmarkPair& pair : scene.plan.landmarks) {
        const Mesh* mesh = findMesh(scene, pair.mesh);
        nlohmann::json entry = {{"name", pair.name}, {"mesh", mesh ? mesh->name : ""}, {"fixed", vectorJson(pair.fixed)},
                                {"moving", vectorJson(pair.moving)}, {"fixed_pixel", windowPixel(pair.fixed)}};
        if (mesh) {
            const glm::dvec3 onMesh(mesh->transform * glm::dvec4(pair.moving, 1.0));
            entry["moving_world"] = vectorJson(onMesh);
            entry["moving_pixel"] = windowPixel(onMesh);
        }
        state["landmarks"].push_back(entry);
    }
    state["measurements"] = nlohmann::json::array();
    for (const Measurement& measurement : scene.plan.measurements) {
        nlohmann::json entry = {{"name", measurement.name}, {"value", measurementValue(measurement)},
                                {"unit", measurementUnit(measurement)}};
        for (const glm::dvec3& point : measurement.points) {
            entry["points"].push_back(vectorJson(point));
            entry["pixels"].push_back(windowPixel(point));
        }
        state["measurements"].push_back(entry);
    }
    return state;
}

}  // namespace dovetail
