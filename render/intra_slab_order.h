#pragma once
// How the triangles of each slab are ordered: the one interface behind which
// the intra-slab orders (storage order, bsp, adaptive) and the paper's
// alternatives to bucketing (bench/paper_assignments.h) hand the drawing its
// triangles, slab after slab.
#include <cstdint>
#include <memory>
#include <vector>

#include "render/frame_stats.h"
#include "render/frame_view.h"
#include "render/mesh_buffers.h"
#include "render/slab_layout.h"
#include "render/volume_textures.h"
#include "scene/scene.h"

namespace dovetail {

class TriangleBucketing;

// The triangles each bucket draws, in drawing order, as indices of the GPU's
// triangles (MeshBuffers: the meshes' own, then the extra ones). Arrays keep
// their capacity.
struct SlabDrawList {
    std::vector<uint32_t> entries;
    std::vector<uint32_t> offsets;  // bucket b draws entries [offsets[b], offsets[b + 1])
    void begin(int bucketCount) {
        entries.clear();
        offsets.assign(bucketCount + 1, 0);
    }
    void endBucket(int bucket) { offsets[bucket + 1] = static_cast<uint32_t>(entries.size()); }
    uint32_t bucketSize(int bucket) const { return offsets[bucket + 1] - offsets[bucket]; }
};

// Who put the extra triangles on the GPU (MeshBuffers::setExtraTriangles):
// an ordering uploads its own again when another replaced them.
struct ExtraTriangles {
    const void* owner = nullptr;
};

// What an ordering sees of the frame.
struct OrderingFrame {
    const Scene& scene;
    const RenderSettings& settings;  // the frame's (SlabRenderer::render may be given others than the scene's)
    const FrameView& view;
    const SlabLayout& layout;
    const TriangleBucketing& storage;  // the storage-order triangles and their buckets
    MeshBuffers& meshes;
    const VolumeTextures& volumes;
    ExtraTriangles& extra;
    FrameStats& stats;
};

class SlabOrdering {
public:
    virtual ~SlabOrdering() = default;
    // Whether TriangleBucketing should bucket the storage-order triangles.
    virtual bool usesStorageBuckets() const { return true; }
    // Called once per frame after the storage-order buckets (if used) are built.
    virtual void order(const OrderingFrame& frame, SlabDrawList& drawList) = 0;
    // After the meshes' triangles were uploaded again.
    virtual void meshesChanged() {}
    // After mesh `mesh`'s triangles alone were uploaded again (the others'
    // state may be kept).
    virtual void meshChanged(size_t /*mesh*/) { meshesChanged(); }
    // How the polygon shader treats the drawn triangles: those at most this
    // many slabs deep are drawn whole (polygon.vert says why), and pieces
    // already cut to their slab skip the per-sample slab test (polygon.frag).
    virtual float unclippedSlabs() const { return 8.0f; }
    virtual bool piecesClippedOnCpu() const { return false; }
};

// The paper's alternatives to bucketing (render.slab_assignment) live in the
// benchmark code; a program that offers them provides them here once, before
// rendering (bench/paper_assignments.h). A renderer asked for one that was not
// provided throws.
using SlabOrderingFactory = std::unique_ptr<SlabOrdering> (*)(SlabAssignment assignment);
void provideSlabAssignments(SlabOrderingFactory factory);
std::unique_ptr<SlabOrdering> makeSlabAssignment(SlabAssignment assignment);

}  // namespace dovetail
