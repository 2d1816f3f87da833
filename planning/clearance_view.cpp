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

// Picks up the fields built on their threads; true when any arrived.
bool ClearanceView::collectFields() {
    bool any = false;
    for (auto it = pending_.begin(); it != pending_.end();) {
        if (it->field.wait_for(std::chrono::seconds(0)) != std::future_status::ready) {
            ++it;
            continue;
        }
        try {
            cache_.adoptField(it->volume, it->threshold, it->field.get());
        } catch (const std::exception& error) {
            fieldErrors_.push_back({{it->volume, it->threshold}, error.what()});
        }
        lastFieldMs_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - it->started).count();
        it = pending_.erase(it);
        any = true;
    }
    return any;
}

bool ClearanceView::fieldReady(const Scene& scene, const ClearanceSetup& setup) {
    if (!background_ || !setup.structure.isVolume()) return true;
    const ObjectId id = setup.structure.object;
    const double threshold = *setup.structure.threshold;
    if (cache_.hasField(id, threshold)) return true;
    for (const auto& [key, message] : fieldErrors_)
        if (key == std::pair{id, threshold}) return true;  // the synchronous build says why again
    const Volume* volume = findVolume(scene, id);
    if (!volume) return true;  // the report names the missing volume
    for (const PendingField& pending : pending_)
        if (pending.volume == id && pending.threshold == threshold) return false;
    // A copy: the scene may change (or go) while the thread reads it.
    auto copy = std::make_shared<const Volume>(*volume);
    pending_.push_back({id, threshold,
                        std::async(std::launch::async,
                                   [copy, threshold] { return std::make_unique<VolumeDistanceField>(*copy, threshold); }),
                        std::chrono::steady_clock::now()});
    return false;
}

bool ClearanceView::update(const Scene& scene) {
    bool any = scene.clearances.size() != shown_.size();
    if (collectFields()) {
        any = true;
        for (Inputs& inputs : inputs_) inputs = Inputs{};  // the pending set-ups: computed now
    }
    shown_.resize(scene.clearances.size());
    inputs_.resize(scene.clearances.size());
    for (size_t i = 0; i < scene.clearances.size(); ++i) {
        const ClearanceSetup& setup = scene.clearances[i];
        Inputs inputs = inputsOf(scene, setup);
        ShownClearance& shown = shown_[i];
        if (inputs == inputs_[i] && shown.setup == setup &&
            (!shown.report.mesh.empty() || !shown.error.empty() || shown.pending))
            continue;
        any = true;
        shown = ShownClearance{};
        shown.setup = setup;
        inputs_[i] = inputs;
        if (!fieldReady(scene, setup)) {
            shown.pending = true;
            continue;
        }
        const auto start = std::chrono::steady_clock::now();
        const bool built = !setup.structure.isVolume() || cache_.hasField(setup.structure.object, *setup.structure.threshold);
        try {
            shown.report = clearanceReport(scene, setup, cache_);
        } catch (const std::invalid_argument& error) {
            shown.error = error.what();
        }
        shown.updateMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (!built && shown.error.empty()) lastFieldMs_ = shown.updateMs;  // built by this update
    }
    if (!any) return false;
    // The first set-up of each mesh colours it.
    MeshVertexBands before = std::move(vertexBands_);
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
    return vertexBands_ != before;
}

void ClearanceView::forget(ObjectId id) {
    cache_.forget(id);
    for (size_t i = 0; i < shown_.size(); ++i)
        if (shown_[i].setup.mesh == id || shown_[i].setup.structure.object == id) inputs_[i] = Inputs{};
}

}  // namespace dovetail
