#pragma once
// The scalpel path (scene/planning_setups.h, ScalpelPath): the scalpel mesh
// placed on the line from the entry to the target, and the clearance profile
// along it.
//
// The blade's axis is the mesh's x axis, its tip at the mesh's origin and
// the handle along +x (scene/sample_meshes.h, scalpel()): placed, the mesh's
// -x points from the entry to the target, its tip `depth` mm along the line,
// and its y axis toward the world's +z (or +y for a line within about 25
// degrees of z), so a path's pose is a function of the path alone.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "planning/clearance.h"
#include "scene/scene.h"

namespace dovetail {

// Throws std::invalid_argument when the entry is the target.
glm::dmat4 scalpelPose(const ScalpelPath& path, double depth);
inline glm::dmat4 scalpelPose(const ScalpelPath& path) { return scalpelPose(path, path.depth); }
double pathLength(const ScalpelPath& path);

struct ProfileSample {
    double depth = 0.0;      // mm from the entry
    double distance = 0.0;   // the blade's minimum distance to the structure, mm
    glm::dvec3 bladePoint{0.0}, structurePoint{0.0};
};

struct PathProfile {
    std::vector<ProfileSample> samples;  // profileSamples depths, 0 to the path's length
    // The first depth where the distance falls under the margin: the first
    // sample under it, refined by bisection between it and the one before.
    std::optional<double> firstDepthUnderMargin;
    double samplingBound = 0.0;   // as ClearanceResult: each distance is at least its true one less this
    double structureBound = 0.0;  // and at most the true one plus this (a volume's half voxel diagonal)
};

// The profile of `path` for `blade` (the path's mesh) to its structure in
// `scene`. The blade is sampled finely enough that its sampling bound is at
// most 0.25 mm. Throws
// std::invalid_argument naming a missing object.
PathProfile clearanceProfile(const Scene& scene, const ScalpelPath& path, ClearanceCache& cache);

}  // namespace dovetail
