#pragma once
// The per-pixel order's storage and resolve: each slab's translucent
// fragments are stored in per-pixel linked lists (polygon.frag built with
// FRAGMENT_LISTS), then fragment_resolve.frag sorts and composites them.
// What does not fit is counted, and the lists grow for the next drawing.
#include <cstddef>
#include <cstdint>

#include "render/gl_functions.h"
#include "render/shader_program.h"
#include "scene/render_settings.h"

namespace dovetail {

class FragmentLists {
public:
    FragmentLists();
    ~FragmentLists();
    FragmentLists(const FragmentLists&) = delete;
    FragmentLists& operator=(const FragmentLists&) = delete;

    // A new scene: the resolve sorts the default number of layers again.
    void resetLayers();
    // Before a drawing: storage for the settings' size and budget (kept
    // while they stay), the heads emptied, the counters zeroed, all bound.
    void prepare(const RenderSettings& settings);
    // Around one slab's polygons: store them (no colour written), then sort
    // and composite them over the frame. Leaves the resolve program in use.
    void beginSlab() const;
    void resolveSlab() const;
    // After the drawing: read what overflowed.
    void readCounters();
    bool overflowed() const { return header_[kDroppedNodes] || header_[kOverflowedPixels]; }
    // Fragments beyond the nodes, plus pixels of a slab with more layers than the resolve sorts.
    uint64_t overflow() const { return uint64_t(header_[kDroppedNodes]) + header_[kOverflowedPixels]; }
    // Room for what the last drawing dropped; false when that is more than
    // the GPU can bind or the resolve can sort.
    bool grow(const RenderSettings& settings);
    int budget() const { return budget_; }
    int layers() const { return layers_; }
    GLuint resolveProgram() const { return resolve_.id(); }

private:
    ShaderProgram resolve_;  // sorts and composites the lists
    GLuint heads_ = 0, nodes_ = 0;
    int width_ = 0, height_ = 0;
    int budget_ = 0, budgetAsked_ = 0;  // nodes a pixel: in use, and as the settings asked
    int layers_ = 0;                    // the resolve's MAX_LAYERS
    size_t capacity_ = 0;
    // The node buffer's counters after the last drawing (polygon.frag).
    enum { kNodeCount, kDroppedNodes, kListCapacity, kOverflowedPixels };
    uint32_t header_[8] = {};
};

}  // namespace dovetail
