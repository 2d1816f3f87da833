#include "planning/clearance_view.h"

#include <chrono>
#include <stdexcept>

#include "scene/scene_objects.h"

namespace dovetail {

std::vector<float> positionDistances(const MeshSamples& samples, const ClearanceResult& result) {
    std::vector<float> values;
    if (result.vertexDistances.size() != samples.vertices.size()) return values;
    values.reserve(samples.positionVertex.size());
    for (uint32_t vertex : samples.positionVertex) values.push_back(float(result.vertexDistances[vertex]));
    return values;
}

ClearanceView::Inputs ClearanceView::inputsOf(const Scene& scene, const ClearanceSetup& setup) const {
    Inputs inputs;
    inputs.setup = setup;
    if (const Mesh* mesh = findMesh(scene, setup.mesh)) {
        inputs.meshPose = mesh->transform;
        inputs.meshPositions = mesh->positions.size();
    }
    if (setup.structure.isVolume()) {
        if (const Volume* volume = findVolume(scene, setup.structure.object)) inputs.structurePose = volume->transform;
    } else if (const Mesh* structure = findMesh(scene, setup.structure.object)) {
        inputs.structurePose = structure->transform;
    }
    return inputs;
}

bool ClearanceView::update(const Scene& scene) {
    bool any = scene.clearances.size() != shown_.size();
    shown_.resize(scene.clearances.size());
    inputs_.resize(scene.clearances.size());
    for (size_t i = 0; i < scene.clearances.size(); ++i) {
        const ClearanceSetup& setup = scene.clearances[i];
        Inputs inputs = inputsOf(scene, setup);
        ShownClearance& shown = shown_[i];
        if (inputs == inputs_[i] && shown.setup == setup && (!shown.report.mesh.empty() || !shown.error.empty()))
            continue;
        any = true;
        inputs_[i] = inputs;
        shown = ShownClearance{};
        shown.setup = setup;
        const auto start = std::chrono::steady_clock::now();
        try {
            shown.report = clearanceReport(scene, setup, cache_);
        } catch (const std::invalid_argument& error) {
            shown.error = error.what();
        }
        shown.updateMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    if (!any) return false;
    // The first set-up of each mesh colours it.
    vertexBands_.clear();
    for (const ShownClearance& shown : shown_) {
        if (!shown.error.empty() || !shown.report.result.found || vertexBands_.count(shown.setup.mesh)) continue;
        const Mesh* mesh = findMesh(scene, shown.setup.mesh);
        if (!mesh) continue;
        VertexBands bands;
        bands.bands = shown.setup.bands;
        bands.values = positionDistances(cache_.samples(*mesh), shown.report.result);
        vertexBands_[shown.setup.mesh] = std::move(bands);
    }
    return true;
}

void ClearanceView::forget(ObjectId id) {
    cache_.forget(id);
    for (size_t i = 0; i < shown_.size(); ++i)
        if (shown_[i].setup.mesh == id || shown_[i].setup.structure.object == id) inputs_[i] = Inputs{};
}

}  // namespace dovetail
