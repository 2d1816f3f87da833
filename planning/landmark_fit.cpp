#include "planning/landmark_fit.h"

#include <algorithm>

#include "scene/scene_objects.h"

namespace dovetail {

LandmarkFit fitMeshLandmarks(const Scene& scene, ObjectId meshId, RegistrationKind kind) {
    const Mesh* mesh = findMesh(scene, meshId);
    if (!mesh) throw RegistrationError("no mesh has the id " + std::to_string(meshId));
    LandmarkFit fit;
    std::vector<glm::dvec3> fixed, moving;
    for (const LandmarkPair& pair : scene.plan.landmarks) {
        if (pair.mesh != meshId) continue;
        fixed.push_back(pair.fixed);
        moving.push_back(pair.moving);
        fit.names.push_back(pair.name);
    }
    try {
        fit.result = registerLandmarks(fixed, moving, kind);
    } catch (const RegistrationError& error) {
        throw RegistrationError("mesh '" + mesh->name + "': " + error.what());
    }
    if (!mesh->positions.empty()) {
        glm::dvec3 low = mesh->positions.front(), high = low;
        for (const glm::dvec3& p : mesh->positions) {
            low = glm::min(low, p);
            high = glm::max(high, p);
        }
        fit.meshCentre = 0.5 * (low + high);
    }
    fit.treAtMeshCentre = expectedTargetError(fit.result, fit.meshCentre);
    return fit;
}

std::vector<double> residualsAtCurrentPose(const Scene& scene, ObjectId meshId) {
    std::vector<double> residuals;
    const Mesh* mesh = findMesh(scene, meshId);
    if (!mesh) return residuals;
    for (const LandmarkPair& pair : scene.plan.landmarks)
        if (pair.mesh == meshId)
            residuals.push_back(glm::length(glm::dvec3(mesh->transform * glm::dvec4(pair.moving, 1.0)) - pair.fixed));
    return residuals;
}

}  // namespace dovetail
