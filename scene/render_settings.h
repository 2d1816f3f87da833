#pragma once
#include <string>

namespace dovetail {

// How translucent triangles inside one slab are ordered before drawing.
// none: storage order (the paper's option 1); bsp: an exact visibility order
// from a BSP tree, triangles split where they straddle (bsp_tree.h).
// adaptive: bsp only in the slabs where the paper's bound says storage order
// could err by more than adaptiveTolerance.
// per-pixel: each slab's fragments stored in per-pixel lists on the GPU and
// sorted by depth (within fragmentBudget nodes per pixel; MSAA off).
enum class IntraSlabOrder { None, Bsp, Adaptive, PerPixel };

// How translucent triangles are assigned to slabs. buckets: the counting sort
// (the method); naive: every triangle in every slab, cut by the clip planes;
// active-list: a sweep over the slabs keeping the triangles whose depth range
// has begun and not ended; cpu-clip: each triangle cut to each slab on the CPU
// (the paper's Fig. 9), the pieces uploaded every frame (the paper's
// alternatives, for the benchmark).
enum class SlabAssignment { Buckets, Naive, ActiveList, CpuClip };
const char* slabAssignmentName(SlabAssignment assignment);
bool parseSlabAssignment(const std::string& name, SlabAssignment& assignment);

const char* intraSlabOrderName(IntraSlabOrder order);
// Returns false for an unknown name.
bool parseIntraSlabOrder(const std::string& name, IntraSlabOrder& order);

// What every source of settings (scene file, command line) is held to.
constexpr int kMaxImageSide = 16384;  // pixels per side
constexpr int kMaxSlices = 16384;
constexpr int kMaxPreintegrationSubsteps = 64;  // ramps per share
// width * height * msaa: the float target takes 24 bytes a sample (RGBA32F
// colour, 32-bit depth and 8-bit stencil in 64 bits), 6 GiB at this many.
constexpr double kMaxSamplesInAll = 16384.0 * 16384.0;

struct RenderSettings;
// Why settings each valid alone cannot be rendered together; empty when they can.
std::string settingsConflict(const RenderSettings& settings);

struct RenderSettings {
    int width = 512;
    int height = 512;
    int slices = 256;
    int msaa = 1;  // samples per pixel; 1 disables multisampling
    IntraSlabOrder intraSlabOrder = IntraSlabOrder::None;
    // Corrects each polygon fragment for the part of its slab's medium on the
    // wrong side of it (removes the paper's Fig. 13 step).
    bool attenuationCorrection = true;
    // Pre-integrated transfer functions (Engel, Kraus and Ertl 2001): each
    // slice's share of the ray, and a fragment's part of it, takes its medium
    // from the scalars at its two ends (render/preintegration_table.h).
    bool preintegration = false;
    // Pre-integration: the ramps a share (or a fragment's part of one) is cut
    // into, each between scalars read along the ray and composited front to
    // back: k + 1 scalars per share instead of one sample.
    int preintegrationSubsteps = 2;
    // Early ray termination: a pixel stops once its remaining transmittance
    // is below 1/1024, which moves no channel by more than 1/1024
    // (render/saturation_mask.h). Off by default: on the sample scenes it
    // skips at most 3% of the fragments and its passes cost more
    // (docs/performance.md).
    bool earlyTermination = false;
    // Empty-space skipping: the slices cover only the visible bricks, merged
    // into disjoint boxes (render/brick_boxes.h), instead of the box around
    // them; the same image. Without MSAA only. Off by default: on llvmpipe
    // it paid on the head CT only, and cost on the MRI and the bench scene
    // (docs/performance.md).
    bool emptySpaceSkipping = false;
    double adaptiveTolerance = 1.0 / 255.0;
    SlabAssignment slabAssignment = SlabAssignment::Buckets;
    int fragmentBudget = 8;  // per-pixel order: list nodes per pixel, for one slab

    bool operator==(const RenderSettings&) const = default;
};

}  // namespace dovetail
