#pragma once
// What the planning tools add to a scene, saved with the plan
// (docs/scene-format.md, "Landmarks" and "Measurements"): landmark pairs for
// registering a mesh to the patient, and distance and angle markups. Each is
// named by its name (unique in its list), as sessions name them.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/object_id.h"

namespace dovetail {

// One landmark pair: the same anatomical point on the patient and on a mesh.
struct LandmarkPair {
    std::string name;
    ObjectId mesh = kNoObjectId;  // the mesh `moving` belongs to
    glm::dvec3 fixed{0.0};        // world (patient) mm, picked on a volume or typed
    glm::dvec3 moving{0.0};       // the mesh's own (local) mm, picked on it or typed
    bool operator==(const LandmarkPair&) const = default;
};

// A distance (two points) or an angle (three points, at the middle one),
// world mm.
struct Measurement {
    std::string name;
    std::vector<glm::dvec3> points;
    bool isAngle() const { return points.size() == 3; }
    bool operator==(const Measurement&) const = default;
};

struct PlanObjects {
    std::vector<LandmarkPair> landmarks;
    std::vector<Measurement> measurements;
    bool operator==(const PlanObjects&) const = default;
};

}  // namespace dovetail
