#pragma once
// The quality the viewer renders at: full (the plan's slices and
// multisampling, the view's size) when idle; while the user drags, fewer
// slices and, if that is not enough, fewer pixels, so a frame takes about the
// target time (GL-free; tests/ui/interactive_quality_test.cpp).
//
// A slab frame costs a fixed part plus a part in proportion to
// slices x pixels (every slice is a polygon over the view, and llvmpipe
// shades per pixel): the time model of render --target-ms, learned from the
// frames the viewer renders (ui/frame_time_model.h). Dragging, the
// controller picks the most slices whose modelled time meets the target at
// full resolution; below `minimumSlices` it keeps those and lowers the
// resolution instead (down to `lowestScale` of each side), presented scaled
// up; at that resolution, slices drop again (down to `fewestSlices`).
//
// Drag frames are drawn with one sample a pixel, so the model learns from
// frames at MSAA 1 only: an idle frame with more samples costs other than in
// proportion to their count (on llvmpipe, which shades once a pixel, a
// 4-sample frame of the head CT at 512 x 512 took 18.4 ms a slice against
// 14.5 at one sample, under load). Before any MSAA 1 frame, the last frame's
// ms over its slices x pixels stands in (proportional, the samples taken as
// free: the first drag frame errs towards fewer slices; divided by the
// samples, as before, it took about 4 times the target).
#include "render/quality_model.h"
#include "ui/frame_time_model.h"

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

    // The quality of the next frame. `interacting`: a drag is under way;
    // `viewPixels`: the view's pixels at full resolution.
    Quality choose(bool interacting, int fullSlices, int fullMsaa, double viewPixels) const;
    // The time the frame rendered at `quality` took (the renderer's stats)
    // on `renderedPixels` (its image's width x height).
    void record(const Quality& quality, double renderedPixels, double frameMs);

    double targetMs() const { return targetMs_; }
    // The time model drags are chosen by (b = 0: nothing measured yet).
    const TimeModel& model() const;
    bool fixedPartLearned() const { return frames_.fixedPartLearned(); }

    static constexpr int minimumSlices = 24;   // kept while the resolution can drop instead
    static constexpr double lowestScale = 0.25;
    static constexpr int fewestSlices = 8;     // below the lowest resolution, slices drop to this

private:
    double targetMs_;
    FrameTimeModel frames_;      // frames at MSAA 1
    TimeModel multisampled_;     // the proportional stand-in from a frame with more samples
};

}  // namespace dovetail
