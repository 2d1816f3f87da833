#pragma once
// The planning tools' set-ups saved with the plan (docs/scene-format.md,
// "clearances" and "scalpel_paths"): which objects they measure, not their
// results, which are computed again from the scene.
#include <optional>

#include <glm/glm.hpp>

#include "scene/object_id.h"

namespace dovetail {

// Distances below `redBelow` are red, below `amberBelow` amber, the rest green (mm).
struct ClearanceBands {
    double redBelow = 2.0;
    double amberBelow = 5.0;
    bool operator==(const ClearanceBands&) const = default;
};

// What a clearance is measured to: a volume's voxels at or above `threshold`
// (threshold given), or another mesh's surface (no threshold).
struct ClearanceStructure {
    ObjectId object = kNoObjectId;
    std::optional<double> threshold;
    bool isVolume() const { return threshold.has_value(); }
    bool operator==(const ClearanceStructure&) const = default;
};

// The clearance from a mesh's surface to a structure.
struct ClearanceSetup {
    ObjectId mesh = kNoObjectId;
    ClearanceStructure structure;
    ClearanceBands bands;
    bool operator==(const ClearanceSetup&) const = default;
};

// A scalpel advanced along the line from `entry` to `target` (world mm): its
// tip `depth` mm from the entry (scalpel_path.h places the mesh). The
// clearance profile measures the blade to `structure` at `profileSamples`
// depths from 0 to the target, and reports the first under `margin` mm.
struct ScalpelPath {
    ObjectId mesh = kNoObjectId;
    glm::dvec3 entry{0.0}, target{0.0, 0.0, 1.0};
    double depth = 0.0;
    double margin = 2.0;
    ClearanceStructure structure;  // object kNoObjectId: no profile
    int profileSamples = 64;
    bool operator==(const ScalpelPath&) const = default;
};

}  // namespace dovetail
