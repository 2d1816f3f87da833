#pragma once
// The scene's clearances kept up to date for a view: each set-up's result is
// computed again only when its mesh or its structure moved, or the set-up
// changed (a drag recomputes the dragged mesh's set-ups, nothing else), and
// the meshes' per-vertex colouring by bands (scene/vertex_bands.h) follows.
// The distance transforms and BVHs are built once (ClearanceCache): moving an
// object keeps them.
#include <string>
#include <vector>

#include "planning/clearance.h"
#include "planning/clearance_report.h"
#include "scene/scene.h"
#include "scene/vertex_bands.h"

namespace dovetail {

struct ShownClearance {
    ClearanceSetup setup;
    ClearanceReport report;  // names, bands and the result
    std::string error;       // non-empty: why there is no result (an object gone, a sheared volume)
    double updateMs = 0.0;   // the last computation of this result
};

// Per position of the mesh (Mesh::positions), the distance of its vertex:
// the bands' values for a result of `samples` (the mesh's, as the cache holds them).
std::vector<float> positionDistances(const MeshSamples& samples, const ClearanceResult& result);

class ClearanceView {
public:
    // Brings every set-up of `scene` up to date; true when any result was
    // computed again (the colouring may have changed).
    bool update(const Scene& scene);
    // The object's triangles or voxels changed: what was built from them goes.
    void forget(ObjectId id);

    const std::vector<ShownClearance>& shown() const { return shown_; }
    // Each measured mesh coloured by its first set-up's bands.
    const MeshVertexBands& vertexBands() const { return vertexBands_; }

private:
    // What a result was computed from: recomputed when any differs.
    struct Inputs {
        ClearanceSetup setup;
        glm::dmat4 meshPose{1.0}, structurePose{1.0};
        size_t meshPositions = 0;
        bool operator==(const Inputs&) const = default;
    };
    Inputs inputsOf(const Scene& scene, const ClearanceSetup& setup) const;

    ClearanceCache cache_;
    std::vector<ShownClearance> shown_;
    std::vector<Inputs> inputs_;
    MeshVertexBands vertexBands_;
};

}  // namespace dovetail
