#pragma once
// An analytic scene for placing landmarks by picking, where every picked
// point is known in closed form. Seen from above by an orthographic camera
// (0.5 mm a pixel, world x to the image's right, y up):
//   - "patient": a homogeneous box volume over [0, 64]^3, opacity 0.2 a mm,
//     so a ray straight down accumulates total = 1 - 0.8^64 through it and
//     reaches a quarter of that (the picker's surface share) at
//     s = -ln(1 - total / 4) / sigma, sigma = -ln 0.8, under its top face
//     z = 64 (planning/picking.h; tests/planning/picking_test.cpp checks it to 1e-9);
//   - "implant": a 64 mm box mesh, turned 90 degrees about z and placed at
//     (132, 32, 32): its top face is the plane z = 64 too.
// The implant's point (x - 32, y - 32, 32) (its own frame) corresponds to the
// patient's (x, y, 64 - s): registering it puts it at (32, 32, 32 - s)
// unturned.
#include <cmath>
#include <numbers>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "planning/picking.h"

namespace dovetail::test {

inline const char* const kLandmarkScene = R"({
  "volumes": [{"name": "patient", "procedural": {"kind": "box", "dims": [16, 16, 16], "spacing": [4, 4, 4], "value": 1},
               "transfer_function": {"points": [[0, 0.8, 0.75, 0.6, 0.2], [1, 0.8, 0.75, 0.6, 0.2]]}}],
  "meshes": [{"name": "implant", "procedural": {"kind": "box", "size": [64, 64, 64]},
              "transform": {"translate": [132, 32, 32], "rotate_deg": [0, 0, 90]}, "color": [0.3, 0.6, 1.0, 0.6]}],
  "camera": {"eye": [82, 32, 300], "center": [82, 32, 32], "up": [0, 1, 0], "projection": "orthographic",
             "ortho_height": 200},
  "render": {"width": 400, "height": 400, "slices": 32, "msaa": 1}
})";
constexpr int kLandmarkView = 400;  // pixels each way

// How far under the top face a ray is picked on the patient (see above).
inline double pickDepth() {
    const double sigma = -std::log(0.8), total = 1.0 - std::pow(0.8, 64.0);
    return -std::log(1.0 - PickOptions().surfaceFraction * total) / sigma;
}

// The implant's initial pose, and the pose registering it gives.
inline glm::dmat4 implantPose() {
    return glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(132, 32, 32)), std::numbers::pi / 2, glm::dvec3(0, 0, 1));
}
inline glm::dmat4 registeredPose() { return glm::translate(glm::dmat4(1.0), glm::dvec3(32, 32, 32 - pickDepth())); }

// The patient's point above (x, y) and the same point on the implant, world mm.
inline glm::dvec3 patientPoint(double x, double y) { return {x, y, 64.0 - pickDepth()}; }
inline glm::dvec3 implantLocal(double x, double y) { return {x - 32.0, y - 32.0, 32.0}; }
inline glm::dvec3 implantPoint(double x, double y) {
    return glm::dvec3(implantPose() * glm::dvec4(implantLocal(x, y), 1.0));
}

}  // namespace dovetail::test
