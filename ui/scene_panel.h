#pragma once
// The panel's render section: the frame time and the quality in use, and the
// plan's render settings (slices, multisampling, intra-slab order, the slab
// attenuation correction), each change a SetRenderSettings command.
#include "render/frame_stats.h"
#include "ui/interactive_quality.h"
#include "ui/viewer_context.h"

namespace dovetail {

class ScenePanel {
public:
    static constexpr int kPanelWidth = 340;  // pixels left of the image
    void draw(ViewerContext& context, const FrameStats& stats, const Quality& quality, double targetMs,
              int imageWidth, int imageHeight);

private:
    double lastBuildMs_ = 0.0;  // the bsp build, shown after the frame that paid it
    int lastTreesBuilt_ = 0;
};

}  // namespace dovetail
