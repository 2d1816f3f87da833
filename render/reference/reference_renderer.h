#pragma once
// An independent CPU reference (it shares the scene model, the camera model
// and the transfer functions, none of the GL path's slab code). Per sample ray
// it finds every triangle hit through a BVH (watertight, coincident triangles
// each counted, as GL draws them), orders the hits by exact distance
// (at one depth the later mesh, then the later triangle, in front), integrates
// the volumes and composites exactly, front to back, in double precision.
// Multi-threaded over rows.
//
//   exact: volumes integrated with a fine step (from the voxel size and the
//          transfer function's steepness, not the slices), polygons at their
//          true depth: the converged image.
//   slab:  volumes sampled at the GL renderer's slice planes with its opacity
//          correction, polygons at their true depth: isolates the error of
//          the intra-slab order from the error of slicing. It follows the
//          scene's attenuation_correction: on, each slice's sample stands for
//          its share of the ray (half a slab either side, homogeneous), split
//          at every hit inside it; off, each slice is composited whole at its
//          plane (the paper's renderer).
#include <string>
#include <vector>

#include "scene/image.h"
#include "scene/scene.h"
#include "scene/vertex_bands.h"

namespace dovetail {

enum class ReferenceMode { Exact, Slab };
bool parseReferenceMode(const std::string& name, ReferenceMode& mode);

struct ReferenceOptions {
    ReferenceMode mode = ReferenceMode::Exact;
    // exact: samples this fraction of the smallest voxel apart, closer where
    // the transfer function is steep over the data (a tolerance proportional
    // to it), independent of the slices; halving it halves every step.
    double stepFraction = 0.125;
    int threads = 0;                  // 0: one per core
    // Rays stop once less than this much light can still arrive from behind.
    double transmittanceCutoff = 1e-7;
    // Moves every sample by this many pixels (tests use it to find the pixels
    // whose coverage depends on rasterisation precision).
    glm::dvec2 sampleOffset{0.0};
    // The samples of a pixel, from its top-left corner (render/sample_positions.h:
    // the GL context's own, to compare with its image). Empty: one sample at
    // the pixel centre, which only a scene without MSAA may ask for.
    std::vector<glm::dvec2> samplePositions;
    // Meshes coloured by bands (scene/vertex_bands.h), as SlabRenderer::setVertexBands.
    MeshVertexBands vertexBands;
};

// Throws std::invalid_argument for a scene with MSAA and no sample positions,
// or with more than kMaxVolumes volumes.

Image renderReference(const Scene& scene, const ReferenceOptions& options);

}  // namespace dovetail
