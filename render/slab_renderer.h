#pragma once
// The method of Kreeger and Kaufman (1999), in the paper's order reversed
// (front to back, the under operator, so that early termination can stop a
// pixel, saturation_mask.h; the same composite, as over is associative):
//   (a) opaque meshes' depth with the Z-buffer;
//   (b) translucent triangles in front of every slice;
//   (c) front to back: the translucent triangles of the thin slab behind the
//       last slice drawn, clipped to the slab, depth-tested against the opaque
//       depth without writing it, then the volume slice behind them;
//   (d) translucent triangles behind every slice;
//   (e) the opaque meshes' colour where their depth is, then the background.
// (b) and (d) are the last and first slab buckets (see slab_layout.h).
//
// The parts of a frame, each a unit of its own: the slices (frame_slices.h),
// the storage-order buckets (triangle_bucketing.h), the intra-slab order
// (intra_slab_order.h: storage_order.h, bsp_order.h, adaptive_order.h), the
// per-pixel lists (fragment_lists.h) and the programs that sample the
// volumes (medium_programs.h, volume_sampling.h). This class holds the GL resources and composites.
#include <memory>
#include <vector>

#include "render/adaptive_order.h"
#include "render/background_pass.h"
#include "render/bsp_order.h"
#include "render/fragment_counts.h"
#include "render/fragment_lists.h"
#include "render/frame_slices.h"
#include "render/frame_stats.h"
#include "render/frame_view.h"
#include "render/intra_slab_order.h"
#include "render/medium_programs.h"
#include "render/mesh_buffers.h"
#include "render/proxy_coverage.h"
#include "render/render_target.h"
#include "render/saturation_mask.h"
#include "render/storage_order.h"
#include "render/triangle_bucketing.h"
#include "render/volume_textures.h"
#include "edit/change_report.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace dovetail {

class SlabRenderer {
public:
    // Needs a current GL context (see gl_context.h).
    SlabRenderer();
    ~SlabRenderer();

    // Uploads the volumes, transfer functions and mesh triangles.
    void setScene(const Scene& scene);
    // After a transfer function changed.
    void updateTransferFunctions(const Scene& scene);
    // The transfer points the medium shaders hold beyond each function's own
    // (default kDefaultTransferHeadroom; spare points cost a frame time): a
    // function may gain that many without a shader being built. Another
    // number rebuilds the shaders at the next frame, once.
    void setTransferHeadroom(int points);
    // After edits to the scene given to setScene (same objects, same order),
    // redoing only what they need: a transfer function's uniforms (its
    // shaders when it outgrew the points they hold; never a volume upload), a mesh's
    // triangles after a Geometry change, the volumes after theirs. Placement,
    // appearance, visibility, camera and render settings need nothing here:
    // render() reads them each frame. The caller clears the report after.
    void update(const Scene& scene, const ChangeReport& changes);
    // The meshes coloured by bands of per-vertex values (display state beside
    // the scene, scene/vertex_bands.h), from the next frame on; sends only
    // values that changed. A mesh whose triangles are uploaded again loses
    // its bands until they are set again.
    void setVertexBands(const Scene& scene, const MeshVertexBands& bands) { meshes_.setVertexBands(scene.meshes, bands); }
    // One frame of the scene given to setScene. Camera, render settings, and the
    // transforms and colours of meshes and volumes are read anew each frame.
    void render(const Scene& scene);
    // The same with other settings than the scene's (a view's size and quality).
    void render(const Scene& scene, const RenderSettings& settings);
    // The last frame, resolved, linear RGB (alpha 1).
    void readImage(Image& image) const;
    const FrameStats& stats() const { return stats_; }
    // Count the fragments each frame shades and skips (FrameStats), by
    // drawing it a second time after its timing: for --stats, not for speed.
    void setCountFragments(bool count) { countFragments_ = count; }
    const MeshBuffers& meshBuffers() const { return meshes_; }
    const SlabLayout& layout() const { return slices_.layout(); }
    const SlabBuckets& buckets() const { return bucketing_.buckets(); }  // storage order
    GLuint resolvedFramebuffer() const { return target_.resolvedFramebuffer(); }

private:
    void meshesUploaded();
    SlabOrdering& ordering(const RenderSettings& settings);
    void renderOnce(const Scene& scene);
    void uploadSlices();
    void draw(const Scene& scene);
    void drawBucket(int bucket);
    void drawSlice(int slice);
    void drawOpaqueMeshes(const Scene& scene);
    void countFragments();
    void countEmptySpace();

    MediumProgramCache programCache_;
    MediumPrograms* programs_ = nullptr;  // this frame's: for its contributing volumes
    RenderSettings settings_;  // this frame's: the scene's, or those render was given
    IntraSlabOrder order_ = IntraSlabOrder::None;  // this drawing's (per-pixel may fall back to bsp)
    bool perPixel_ = false;
    FragmentLists lists_;
    VolumeTextures volumes_;
    MeshBuffers meshes_;
    RenderTarget target_;
    GLuint sliceArray_ = 0, sliceBuffer_ = 0, emptyArray_ = 0;
    size_t sliceBufferCapacity_ = 0;
    int boundOffset_ = 0;  // the bound's slice vertices in sliceBuffer_ (after the boxes' when skipping)
    std::unique_ptr<ProxyCoverage> coverage_;  // for --stats, made at its first count

    FrameView view_;
    FrameSlices slices_;
    TriangleBucketing bucketing_;
    StorageOrder storageOrder_;
    BspOrder bspOrder_;
    AdaptiveOrder adaptiveOrder_{bspOrder_};
    std::unique_ptr<SlabOrdering> paperAssignment_;  // render.slab_assignment, when not buckets
    SlabAssignment paperAssignmentKind_ = SlabAssignment::Buckets;
    const SlabOrdering* frameOrdering_ = nullptr;  // this drawing's
    ExtraTriangles extraTriangles_;
    SlabDrawList drawList_;
    FrameStats stats_;
    GLuint currentProgram_ = 0;
    SaturationMask saturation_;
    BackgroundPass background_;
    FragmentQueries queries_;
    bool countFragments_ = false;
    std::vector<int> passesBefore_;  // per bucket: the mask passes made before it and the slice before it were drawn
};

}  // namespace dovetail
