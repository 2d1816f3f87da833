#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace dovetail {

// What one frame cost and did. Times are wall-clock milliseconds on the CPU;
// drawing ends with glFinish, so it includes the GPU's work.
struct FrameStats {
    double bucketingMs = 0.0;
    double uploadMs = 0.0;
    double drawingMs = 0.0;
    double frameMs() const { return bucketingMs + uploadMs + drawingMs; }
    int slices = 0;
    size_t translucentTriangles = 0;
    size_t opaqueTriangles = 0;
    size_t trianglesDrawn = 0;  // the sum of the bucket sizes
    double drawnRatio() const {
        return translucentTriangles ? double(trianglesDrawn) / translucentTriangles : 0.0;
    }
    // The bsp order: building trees (a mesh's once, a group's when its
    // members moved relative to each other), walking them from the eye, and
    // the growth from splitting.
    double bspBuildMs = 0.0;
    int bspTreesBuilt = 0;
    int bspGroups = 0;
    double bspTraversalMs = 0.0;
    size_t trianglesAfterSplit = 0;
    // The adaptive order: slabs sorted, and the largest bound left unsorted.
    int slabsSorted = 0;
    double largestUnsortedBound = 0.0;
    // The per-pixel order. What did not fit the lists on the frame's first
    // drawing: fragments beyond the nodes, and pixels of a slab with more
    // layers than the resolve sorts.
    // The renderer then grows the lists and draws the frame again, or, past
    // what it can hold, draws it in the bsp order: the image is complete.
    uint64_t fragmentOverflow = 0;
    int fragmentBudgetAsked = 0;  // nodes a pixel (render.fragment_budget)
    int fragmentBudgetUsed = 0;   // nodes a pixel the frame was drawn with (grown lists stay grown)
    int fragmentLayersUsed = 0;   // layers the resolve sorts per pixel and slab
    bool fragmentListsRedrawn = false;   // this frame was drawn again with grown lists
    bool fragmentFallbackToBsp = false;  // this frame was drawn in the bsp order instead
    // Early termination (render.early_termination, saturation_mask.h): the
    // mask passes of this frame.
    int terminationPasses = 0;
    // Empty-space skipping (render.empty_space_skipping, frame_slices.h): the
    // boxes the slices were cut from (1: the bound alone) and their triangles.
    int proxyBoxes = 0;
    size_t sliceTriangles = 0;
    // Fragments (samples, with MSAA) the slices' and the polygons' programs
    // composited (kept: slices discard where the medium is empty), and those
    // early termination skipped. Counted only when asked
    // (SlabRenderer::setCountFragments), by occlusion queries over a second
    // drawing of the frame after it was timed (fragment_counts.h). Slices:
    // in front of the opaque depth; polygons: also in their slab (the
    // per-pixel order's counted as the polygon program keeps them). Shaded +
    // skipped is what the frame shades without early termination.
    bool fragmentsCounted = false;
    uint64_t sliceFragmentsShaded = 0, sliceFragmentsSkipped = 0;
    uint64_t polygonFragmentsShaded = 0, polygonFragmentsSkipped = 0;
    // The slices' fragments (samples) in front of the opaque depth that the
    // bound's slices cover (what is drawn without skipping) and those that
    // the slices drawn leave out, which never run the slice program: counted
    // without a shader, the empty medium's included.
    uint64_t sliceFragmentsInBound = 0, sliceFragmentsOutsideProxy = 0;
    double emptySpaceSkippedShare() const {
        return sliceFragmentsInBound ? double(sliceFragmentsOutsideProxy) / double(sliceFragmentsInBound) : 0.0;
    }
    double skippedShare() const {
        uint64_t skipped = sliceFragmentsSkipped + polygonFragmentsSkipped;
        uint64_t all = skipped + sliceFragmentsShaded + polygonFragmentsShaded;
        return all ? double(skipped) / double(all) : 0.0;
    }
    // Sets of medium programs (slices, polygons, per-pixel lists) this renderer
    // has built so far: one per set of contributing volumes, kept.
    int mediumProgramsBuilt = 0;
    std::string renderer;
};

// What the per-pixel lists did beyond the budget asked (for stderr and the
// viewer's panel); empty when they kept within it.
std::string fragmentListReport(const FrameStats& stats);

}  // namespace dovetail
