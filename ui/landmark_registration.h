#pragma once
// What the landmark panel shows and does for one mesh, without ImGui: its
// pairs with their residuals, the fit (planning/landmark_fit.h) with its FRE
// and the expected TRE at the mesh's centre, or the fit's refusal; and
// Register, the fit applied to the mesh's pose as one undoable command.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "edit/command.h"
#include "planning/landmark_fit.h"

namespace dovetail {

struct LandmarkRow {
    LandmarkPair pair;
    double distanceNow = 0.0;            // |pose * moving - fixed| at the mesh's current pose, mm
    std::optional<double> fitResidual;   // the same after Register (with a fit), mm
};

struct LandmarkRegistrationView {
    std::vector<LandmarkRow> rows;  // the mesh's pairs, in plan order
    std::optional<LandmarkFit> fit;
    std::string refusal;            // why there is no fit: fewer than 3 pairs, nearly collinear
    // The mesh already sits where the fit puts it (Register would change nothing).
    bool registered = false;
};

LandmarkRegistrationView landmarkRegistrationView(const Scene& scene, ObjectId mesh, RegistrationKind kind);

// Register: SetMeshRegistration to the fit, or nullptr with `refusal` set.
std::unique_ptr<Command> registrationCommand(const Scene& scene, ObjectId mesh, RegistrationKind kind,
                                             std::string& refusal);

// A pair to type: at the centre of the mesh's bounding box (its own mm) and
// where the mesh now puts it (world mm), named "L<n>"; the panel's fields
// then take the real points. nullptr when there is no such mesh.
std::unique_ptr<Command> typedLandmarkCommand(const Scene& scene, ObjectId mesh);

}  // namespace dovetail
