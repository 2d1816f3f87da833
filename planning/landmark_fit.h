#pragma once
// Registering a mesh of a scene by its landmark pairs (scene/plan_objects.h):
// the pairs of that mesh, in list order, fitted by planning/registration.h.
#include <string>
#include <vector>

#include "planning/registration.h"
#include "scene/scene.h"

namespace dovetail {

struct LandmarkFit {
    RegistrationResult result;          // movingToFixed: the mesh's new transform
    std::vector<std::string> names;     // the pairs' names, as result.residuals
    glm::dvec3 meshCentre{0.0};         // the centre of the mesh's own bounding box (local mm)
    double treAtMeshCentre = 0.0;       // expected TRE there, mm
};

// Throws RegistrationError naming the mesh: no such mesh, fewer than 3 pairs,
// nearly collinear points.
LandmarkFit fitMeshLandmarks(const Scene& scene, ObjectId mesh, RegistrationKind kind);

// The residuals of the mesh's pairs at its current pose: what the saved plan
// holds, whether or not a registration was applied.
std::vector<double> residualsAtCurrentPose(const Scene& scene, ObjectId mesh);

}  // namespace dovetail
