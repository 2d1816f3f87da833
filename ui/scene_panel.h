#pragma once
// The panel's render section: the frame time and the quality in use, and the
// plan's render settings (slices, multisampling, intra-slab order, the slab
// attenuation correction), each change a SetRenderSettings command.
#include <optional>

#include "render/frame_stats.h"
#include "ui/interactive_quality.h"
#include "ui/viewer_context.h"

namespace dovetail {

// What the panel says of a frame.
struct FrameFigures {
    Quality quality;
    double frameMs = 0.0;  // 0: no such frame yet
    std::optional<double> estimatedRmse;  // view --max-error: its error model at these slices
};

class ScenePanel {
public:
    static constexpr int kPanelWidth = 340;  // pixels left of the image
    // `last`: the frame on screen; `lastDrag`: the last one drawn during a
    // drag; `interactive`: the target and the time model drags are chosen by.
    void draw(ViewerContext& context, const FrameStats& stats, const FrameFigures& last, const FrameFigures& lastDrag,
              const InteractiveQuality& interactive, int imageWidth, int imageHeight);

private:
    double lastBuildMs_ = 0.0;  // the bsp build, shown after the frame that paid it
    int lastTreesBuilt_ = 0;
};

}  // namespace dovetail
