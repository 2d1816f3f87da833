#pragma once
// The method of Kreeger and Kaufman (1999), in the paper's order:
//   (a) opaque meshes with the Z-buffer;
//   (b) translucent triangles behind every slice;
//   (c) back to front: volume slice k, then the translucent triangles of the thin
//       slab in front of it, clipped to the slab, depth-tested against the opaque
//       depth without writing it;
//   (d) translucent triangles in front of every slice.
// (b) and (d) are the first and last slab buckets (see slab_layout.h).
#include <memory>
#include <vector>

#include "render/brick_occupancy.h"
#include "render/bsp_forest.h"
#include "render/frame_stats.h"
#include "render/frame_view.h"
#include "render/mesh_buffers.h"
#include "render/order_bound.h"
#include "render/render_target.h"
#include "render/shader_program.h"
#include "render/slab_buckets.h"
#include "render/slice_polygons.h"
#include "render/volume_textures.h"
#include "edit/change_report.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace dovetail {

// The uniforms through which a program samples the scene's volumes.
struct MediumUniforms {
    GLint transferSegment = -1, transferDelta = -1;
    std::vector<GLint> textureFromEye, valueToScalar, unitDistance, extinctionScale;
    void locate(const ShaderProgram& program, int count);
};

class SlabRenderer {
public:
    // Needs a current GL context (see gl_context.h).
    SlabRenderer();
    ~SlabRenderer();

    // Uploads the volumes, transfer functions and mesh triangles.
    void setScene(const Scene& scene);
    // After a transfer function changed.
    void updateTransferFunctions(const Scene& scene);
    // After edits to the scene given to setScene (same objects, same order),
    // redoing only what they need: a transfer function's uniforms (its
    // shaders when its point count changed; never a volume upload), a mesh's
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
    const SlabLayout& layout() const { return layout_; }
    const SlabBuckets& buckets() const { return buckets_; }  // storage order
    GLuint resolvedFramebuffer() const { return target_.resolvedFramebuffer(); }

private:
    void buildMediumPrograms(const Scene& scene);
    void prepareSlices(const Scene& scene);
    void classifyBricks(const Scene& scene, int volume);
    void bucketTranslucentTriangles(const Scene& scene);
    void updateBspTree(const Scene& scene);
    void measureOrderBounds(const Scene& scene);
    void assignWithoutBuckets(SlabAssignment assignment, double tolerance);
    void clipOnCpu();
    void renderOnce(const Scene& scene);
    void prepareFragmentLists(const RenderSettings& settings);
    bool growFragmentLists(const RenderSettings& settings);
    void draw(const Scene& scene);
    void drawBucket(int bucket);
    void drawSlice(int slice);

    ShaderProgram polygonProgram_;
    ShaderProgram sliceProgram_;
    ShaderProgram listProgram_;     // polygon.frag storing per-pixel lists
    ShaderProgram resolveProgram_;  // sorts and composites them
    RenderSettings settings_;  // this frame's: the scene's, or those render was given
    IntraSlabOrder order_ = IntraSlabOrder::None;  // this drawing's (per-pixel may fall back to bsp)
    bool perPixel_ = false;
    GLuint listHeads_ = 0, listNodes_ = 0;
    int listWidth_ = 0, listHeight_ = 0;
    int listBudget_ = 0, listBudgetAsked_ = 0;  // nodes a pixel: in use, and as the settings asked
    int listLayers_ = 0;                        // the resolve's MAX_LAYERS
    size_t listCapacity_ = 0;
    // The node buffer's counters after the last drawing (polygon.frag).
    enum { kNodeCount, kDroppedNodes, kListCapacity, kOverflowedPixels };
    uint32_t listHeader_[8] = {};
    VolumeTextures volumes_;
    MeshBuffers meshes_;
    RenderTarget target_;
    GLuint sliceArray_ = 0, sliceBuffer_ = 0, emptyArray_ = 0;
    size_t sliceBufferCapacity_ = 0;

    FrameView view_;
    SlabLayout layout_;
    SlabBuckets buckets_;
    SlicePolygons slicePolygons_;
    BrickOccupancy bricks_;
    int bricksVolume_ = -1;  // the volume bricks_ holds: the one volume that contributes, when one does
    BspForest bsp_;
    bool bspPiecesUploaded_ = false;  // the extra triangles on the GPU are the forest's pieces
    std::vector<uint32_t> bspOrder_;
    std::vector<glm::dvec4> depthRows_;
    SlabBuckets bspBuckets_;
    std::vector<float> bspDepths_;
    std::vector<uint32_t> drawOffsets_;  // into uploadEntries_, per bucket
    std::vector<double> slabBounds_;
    std::vector<glm::vec4> screenBoxes_;  // NDC x min, y min, x max, y max
    std::vector<uint32_t> triangleMesh_, sweep_, active_;
    std::vector<int> firstBuckets_, lastBuckets_;
    std::vector<glm::vec3> clipPositions_, clipNormals_;
    std::vector<uint32_t> clipMesh_;
    std::vector<MeshRecord> records_;
    std::vector<glm::dmat4> eyeFromMesh_;  // per mesh, this frame, from its stored positions
    MediumBounds medium_;                  // for the adaptive bound
    std::vector<ColorRange> meshColors_;   // per mesh, this frame: the colours composited
    std::vector<float> vertexDepths_;
    std::vector<uint32_t> translucentToGlobal_;
    std::vector<uint32_t> uploadEntries_;
    FrameStats stats_;
    GLuint currentProgram_ = 0;
    int pointCapacity_ = 1;
    std::vector<size_t> contributingVolumes_;  // per frame, kept for their capacity
    std::vector<glm::dvec2> scalarRanges_;
    std::vector<int> pointCounts_;  // each volume's transfer points, as the medium programs were built

    struct PolygonUniforms {
        GLint projection, useEntries, clipToSlab, slabRange, opaquePass, clipMargin, viewportSize, inverseProjection;
        GLint correctAttenuation, sliceSpacing, orthographic, sliceExtent, piecesClippedOnCpu, unclippedSlabs;
    } polygonUniforms_{}, listUniforms_{};
    struct SliceUniforms {
        GLint projection = -1, sliceSpacing = -1, orthographic = -1;
    } sliceUniforms_{};
    MediumUniforms sliceMedium_, polygonMedium_, listMedium_;
    std::vector<glm::mat4> textureFromEye_;
};

}  // namespace dovetail
