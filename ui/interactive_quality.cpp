#include "ui/interactive_quality.h"

#include <algorithm>
#include <cmath>

namespace dovetail {

Quality InteractiveQuality::choose(bool interacting, int fullSlices, int fullMsaa) const {
    if (!interacting) return Quality{true, fullSlices, fullMsaa, 1.0};
    Quality quality{false, std::min(fullSlices, minimumSlices), 1, 1.0};
    if (msPerSlicePixelShare_ <= 0.0) return quality;  // nothing measured yet: start low
    // slices x scale^2 x cost = target.
    double slices = targetMs_ / msPerSlicePixelShare_;
    if (slices >= minimumSlices) {
        quality.slices = std::min(fullSlices, static_cast<int>(slices));
        return quality;
    }
    quality.slices = std::min(fullSlices, minimumSlices);
    double scale = std::sqrt(targetMs_ / (msPerSlicePixelShare_ * quality.slices));
    quality.resolutionScale = std::clamp(scale, lowestScale, 1.0);
    if (scale < lowestScale) {
        // Still too slow at the lowest resolution: fewer slices again, down to the floor.
        double slicesAtLowest = targetMs_ / (msPerSlicePixelShare_ * lowestScale * lowestScale);
        quality.slices = std::min(fullSlices, std::max(fewestSlices, static_cast<int>(slicesAtLowest)));
    }
    return quality;
}

void InteractiveQuality::record(const Quality& quality, double frameMs) {
    double share = quality.slices * quality.resolutionScale * quality.resolutionScale;
    if (share <= 0.0 || !(frameMs > 0.0) || !std::isfinite(frameMs)) return;
    // Multisampling multiplies the shading; a full frame's measure is scaled to one sample.
    double perShare = frameMs / share / std::max(1, quality.msaa);
    // Halfway towards the newest frame: steady under noise, quick after a change of scene.
    msPerSlicePixelShare_ = msPerSlicePixelShare_ > 0.0 ? 0.5 * (msPerSlicePixelShare_ + perShare) : perShare;
}

}  // namespace dovetail
