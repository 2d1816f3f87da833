#include "ui/interactive_quality.h"

#include <algorithm>
#include <cmath>

namespace dovetail {

Quality InteractiveQuality::choose(bool interacting, int fullSlices, int fullMsaa) const {
    if (!interacting) return Quality{true, fullSlices, fullMsaa, 1.0};
    Quality quality{false, std::min(fullSlices, minimumSlices), 1, 1.0};
    if (model_.b <= 0.0) return quality;  // nothing measured yet: start low
    // At full resolution (pixel share 1): a + b x slices = target.
    int slices = model_.slicesFor(targetMs_, 1.0, fullSlices);
    if (slices >= minimumSlices || slices == fullSlices) {
        quality.slices = slices;
        return quality;
    }
    // a + b x slices x scale^2 = target, at the kept slices.
    double room = targetMs_ - model_.a;
    double scale = room > 0.0 ? std::sqrt(room / (model_.b * quality.slices)) : 0.0;
    quality.resolutionScale = std::clamp(scale, lowestScale, 1.0);
    if (scale < lowestScale) {
        // Still too slow at the lowest resolution: fewer slices again, down to the floor.
        int slicesAtLowest = model_.slicesFor(targetMs_, lowestScale * lowestScale, fullSlices);
        quality.slices = std::min(fullSlices, std::max(fewestSlices, slicesAtLowest));
    }
    return quality;
}

void InteractiveQuality::record(const Quality& quality, double frameMs) {
    double share = quality.resolutionScale * quality.resolutionScale * std::max(1, quality.msaa);
    if (quality.slices <= 0 || share <= 0.0 || !(frameMs > 0.0) || !std::isfinite(frameMs)) return;
    recent_.push_back({double(quality.slices), share, frameMs});
    if (recent_.size() > recentFrames) recent_.erase(recent_.begin());
    model_ = fitTimeModel(recent_);
}

}  // namespace dovetail
