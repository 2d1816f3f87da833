#include "ui/landmark_registration.h"

#include <cmath>

#include "edit/plan_commands.h"
#include "scene/scene_objects.h"
#include "ui/pick_mode.h"

namespace dovetail {
namespace {

// The mesh's pose within rounding of the fit: the matrices' entries differ by
// less than a nanometre per metre of translation or per unit of rotation.
bool samePose(const glm::dmat4& a, const glm::dmat4& b) {
    for (int column = 0; column < 4; ++column)
        for (int row = 0; row < 4; ++row) {
            const double scale = row < 3 && column == 3 ? std::max(1.0, std::abs(a[column][row])) : 1.0;
            if (std::abs(a[column][row] - b[column][row]) > 1e-9 * scale) return false;
        }
    return true;
}

}  // namespace

LandmarkRegistrationView landmarkRegistrationView(const Scene& scene, ObjectId meshId, RegistrationKind kind) {
    LandmarkRegistrationView view;
    const Mesh* mesh = findMesh(scene, meshId);
    if (!mesh) {
        view.refusal = "no mesh selected";
        return view;
    }
    const std::vector<double> now = residualsAtCurrentPose(scene, meshId);
    for (const LandmarkPair& pair : scene.plan.landmarks)
        if (pair.mesh == meshId) view.rows.push_back({pair, now[view.rows.size()], std::nullopt});
    try {
        view.fit = fitMeshLandmarks(scene, meshId, kind);
    } catch (const RegistrationError& error) {
        view.refusal = error.what();
        return view;
    }
    for (size_t i = 0; i < view.rows.size(); ++i) view.rows[i].fitResidual = view.fit->result.residuals[i];
    view.registered = samePose(mesh->transform, view.fit->result.movingToFixed);
    return view;
}

std::unique_ptr<Command> registrationCommand(const Scene& scene, ObjectId meshId, RegistrationKind kind,
                                             std::string& refusal) {
    LandmarkRegistrationView view = landmarkRegistrationView(scene, meshId, kind);
    if (!view.fit) {
        refusal = view.refusal;
        return nullptr;
    }
    refusal.clear();
    return std::make_unique<SetMeshRegistration>(meshId, view.fit->result.movingToFixed);
}

std::unique_ptr<Command> typedLandmarkCommand(const Scene& scene, ObjectId meshId) {
    const Mesh* mesh = findMesh(scene, meshId);
    if (!mesh) return nullptr;
    glm::dvec3 low(0.0), high(0.0);
    if (!mesh->positions.empty()) low = high = mesh->positions.front();
    for (const glm::dvec3& p : mesh->positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    std::vector<std::string> taken;
    for (const LandmarkPair& pair : scene.plan.landmarks) taken.push_back(pair.name);
    LandmarkPair pair;
    pair.name = firstFreeName("L", taken);
    pair.mesh = meshId;
    pair.moving = 0.5 * (low + high);
    pair.fixed = glm::dvec3(mesh->transform * glm::dvec4(pair.moving, 1.0));
    return std::make_unique<EditLandmark>(PlanEdit::Add, pair);
}

}  // namespace dovetail
