#pragma once
// The method of Kreeger and Kaufman (1999), in the paper's order:
//   (a) opaque meshes with the Z-buffer;
//   (b) translucent triangles behind every slice;
//   (c) back to front: volume slice k, then the translucent triangles of the thin
//       slab in front of it, clipped to the slab, depth-tested against the opaque
//       depth without writing it;
//   (d) translucent triangles in front of every slice.
// (b) and (d) are the first and last slab buckets (see slab_layout.h).
//
// The parts of a frame, each a unit of its own: the slices (frame_slices.h),
// the storage-order buckets (triangle_bucketing.h), the intra-slab order
// (intra_slab_order.h: storage_order.h, bsp_order.h, adaptive_order.h), the
// per-pixel lists (fragment_lists.h) and the programs that sample the
// volumes (medium_programs.h, volume_sampling.h). This class holds the GL resources and composites.
#include <memory>
#include <vector>

#include "render/adaptive_order.h"
#include "render/bsp_order.h"
#include "render/fragment_lists.h"
#include "render/frame_slices.h"
#include "render/frame_stats.h"
#include "render/frame_view.h"
#include "render/intra_slab_order.h"
#include "render/medium_programs.h"
#include "render/mesh_buffers.h"
#include "render/render_target.h"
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
    // One frame of the scene given to setScene. Camera, render settings, and the
    // transforms and colours of meshes and volumes are read anew each frame.
    void render(const Scene& scene);
    // The same with other settings than the scene's (a view's size and quality).
    void render(const Scene& scene, const RenderSettings& settings);
    // The last frame, resolved, linear RGB (alpha 1).
    void readImage(Image& image) const;
    const FrameStats& stats() const { return stats_; }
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
};

}  // namespace dovetail
