#pragma once
// The scene's clearances kept up to date for a view: each set-up's result is
// computed again only when its mesh or its structure moved, or the set-up
// changed (a drag recomputes the dragged mesh's set-ups, nothing else), and
// the meshes' per-vertex colouring by bands (scene/vertex_bands.h) follows.
// The distance transforms and BVHs are built once (ClearanceCache): moving an
// object keeps them. With background(true) a distance transform is built on
// a thread of its own (from a copy of the volume) while the set-up shows
// `pending`; a later update picks it up.
#include <chrono>
#include <future>
#include <memory>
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
    bool pending = false;    // its distance transform is being built (background)
    double updateMs = 0.0;   // the last computation of this result
};

// Per position of the mesh (Mesh::positions), the distance of its vertex:
// the bands' values for a result of `samples` (the mesh's, as the cache holds them).
std::vector<float> positionDistances(const MeshSamples& samples, const ClearanceResult& result);

class ClearanceView {
public:
    // Brings every set-up of `scene` up to date (computing again only what
    // moved or changed); true when the colouring changed.
    bool update(const Scene& scene);
    // The object's triangles or voxels changed: what was built from them goes.
    void forget(ObjectId id);
    void background(bool on) { background_ = on; }
    // A distance transform is being built, or built and not yet picked up by an update.
    bool pending() const { return !pending_.empty(); }
    // How long the last distance transform built took (ms), 0 before any.
    double lastFieldMs() const { return lastFieldMs_; }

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
    // False while the set-up's field is being built (started if it was not).
    bool fieldReady(const Scene& scene, const ClearanceSetup& setup);
    bool collectFields();

    struct PendingField {
        ObjectId volume = kNoObjectId;
        double threshold = 0.0;
        std::future<std::unique_ptr<VolumeDistanceField>> field;
        std::chrono::steady_clock::time_point started;
    };
    std::vector<PendingField> pending_;
    std::vector<std::pair<std::pair<ObjectId, double>, std::string>> fieldErrors_;
    bool background_ = false;
    double lastFieldMs_ = 0.0;

    ClearanceCache cache_;
    std::vector<ShownClearance> shown_;
    std::vector<Inputs> inputs_;
    MeshVertexBands vertexBands_;
};

}  // namespace dovetail
