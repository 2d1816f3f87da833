#pragma once
// A mesh coloured by bands of a value given at each of its vertices (its
// clearance, in mm): display state that the planning tools derive from the
// scene and hand to the renderers beside it. It is never saved and never an
// edit: moving the mesh changes the values, not the plan.
//
// The value is interpolated linearly across each triangle and banded where it
// is drawn (per pixel sample in GL, per ray hit in the reference), so a band's
// edge is the exact line where the interpolated value crosses the limit, not
// a blend of the corners' colours.
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "scene/object_id.h"
#include "scene/planning_setups.h"

namespace dovetail {

struct BandColors {
    glm::vec3 red{0.85f, 0.12f, 0.10f};
    glm::vec3 amber{0.95f, 0.65f, 0.05f};
    glm::vec3 green{0.15f, 0.70f, 0.25f};
    bool operator==(const BandColors&) const = default;
};

struct VertexBands {
    std::vector<float> values;  // one per Mesh::positions entry; empty: the mesh's own colour
    ClearanceBands bands;
    BandColors colors;
    bool operator==(const VertexBands&) const = default;
};

// By mesh id; a mesh not listed keeps its own colour.
using MeshVertexBands = std::map<ObjectId, VertexBands>;

// The colour of a value, as both renderers choose it: red below redBelow,
// amber below amberBelow, green otherwise (planning/clearance.h bandOf).
inline glm::vec3 bandColor(const VertexBands& bands, double value) {
    if (value < bands.bands.redBelow) return bands.colors.red;
    if (value < bands.bands.amberBelow) return bands.colors.amber;
    return bands.colors.green;
}

}  // namespace dovetail
