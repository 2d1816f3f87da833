#pragma once
// How many transfer points the medium shaders hold for each volume. The code
// unrolls one term per point (slice_shader.h); a term whose delta is zero adds
// an exact zero, so a function may gain points up to its volume's capacity
// with new uniforms alone, and Mesa compiles nothing. A volume given more
// points than its capacity has it grown to its count plus the headroom (the
// programs are rebuilt, once); removing points never shrinks it, so a point
// deleted and added again costs nothing either.
#include <vector>

#include "scene/scene.h"

namespace dovetail {

// Spare points by default, and while a transfer function is being edited
// (the viewer: from the first edit while its editor is on screen). They cost
// each frame on llvmpipe (one about a sixth of a frame, four about half):
// docs/performance.md, "A transfer-function edit".
constexpr int kDefaultTransferHeadroom = 0;
constexpr int kEditingTransferHeadroom = 4;

class TransferCapacities {
public:
    // `headroom`: the spare points a volume gets when its capacity is set.
    void setHeadroom(int points) { headroom_ = points < 0 ? 0 : points; }
    int headroom() const { return headroom_; }
    // A new scene: each volume's point count plus the headroom.
    void reset(const Scene& scene);
    // Whether every volume's points fit its capacity (the same volumes).
    bool fit(const Scene& scene) const;
    // The volumes that outgrew their capacity get their count plus the
    // headroom; the others keep theirs. Whether any grew.
    bool grow(const Scene& scene);
    // Per scene volume, in the scene's order.
    const std::vector<int>& perVolume() const { return capacities_; }

private:
    int headroom_ = kDefaultTransferHeadroom;
    std::vector<int> capacities_;
};

}  // namespace dovetail
