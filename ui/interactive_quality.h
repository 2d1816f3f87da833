#pragma once
// The quality the viewer renders at: full (the plan's slices and
// multisampling, the view's size) when idle; while the user drags, fewer
// slices and, if that is not enough, fewer pixels, so a frame takes about the
// target time (GL-free; tests/ui/interactive_quality_test.cpp).
//
// A slab frame costs about a fixed part plus a part in proportion to
// slices x pixels (every slice is a full-screen polygon, and llvmpipe shades
// per pixel). The controller fits that proportion from the frames it has seen
// (the last frame's time over its slices x pixel share) and picks the most
// slices that meet the target at full resolution; below `minimumSlices` it
// keeps those and lowers the resolution instead (down to `lowestScale` of
// each side), presented scaled up; at that resolution, slices drop again
// (down to `fewestSlices`).
namespace dovetail {

struct Quality {
    bool full = true;
    int slices = 0;
    int msaa = 1;
    double resolutionScale = 1.0;  // of each side of the image
    bool operator==(const Quality&) const = default;
};

class InteractiveQuality {
public:
    explicit InteractiveQuality(double targetMs = 60.0) : targetMs_(targetMs) {}

    // The quality of the next frame. `interacting`: a drag is under way.
    Quality choose(bool interacting, int fullSlices, int fullMsaa) const;
    // The time the frame rendered at `quality` took (the renderer's stats).
    void record(const Quality& quality, double frameMs);

    double targetMs() const { return targetMs_; }
    static constexpr int minimumSlices = 24;   // kept while the resolution can drop instead
    static constexpr double lowestScale = 0.25;
    static constexpr int fewestSlices = 8;     // below the lowest resolution, slices drop to this

private:
    double targetMs_;
    double msPerSlicePixelShare_ = 0.0;  // 0: no frame seen yet
};

}  // namespace dovetail
