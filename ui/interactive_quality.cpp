#include "ui/interactive_quality.h"

#include <algorithm>
#include <cmath>

namespace dovetail {

const TimeModel& InteractiveQuality::model() const { return frames_.known() ? frames_.model() : multisampled_; }

Quality InteractiveQuality::choose(bool interacting, int fullSlices, int fullMsaa, double viewPixels) const {
    if (!interacting) return Quality{true, fullSlices, fullMsaa, 1.0};
    Quality quality{false, std::min(fullSlices, minimumSlices), 1, 1.0};
    const TimeModel& time = model();
    if (!(time.b > 0.0) || !(viewPixels > 0.0)) return quality;  // nothing measured yet: start low
    // a + b x slices x pixels = target, at full resolution.
    const int slices = time.slicesFor(targetMs_, viewPixels, fullSlices);
    if (slices >= quality.slices) {
        quality.slices = slices;
        return quality;
    }
    // a + b x slices x pixels x scale^2 = target, at the kept slices.
    const double room = targetMs_ - time.a;
    const double scale = room > 0.0 ? std::sqrt(room / (time.b * quality.slices * viewPixels)) : 0.0;
    quality.resolutionScale = std::clamp(scale, lowestScale, 1.0);
    if (scale < lowestScale) {
        // Still too slow at the lowest resolution: fewer slices again, down to the floor.
        const int slicesAtLowest = time.slicesFor(targetMs_, viewPixels * lowestScale * lowestScale, fullSlices);
        quality.slices = std::min(fullSlices, std::max(fewestSlices, slicesAtLowest));
    }
    return quality;
}

void InteractiveQuality::record(const Quality& quality, double renderedPixels, double frameMs) {
    if (quality.slices <= 0 || !(renderedPixels > 0.0) || !(frameMs > 0.0) || !std::isfinite(frameMs)) return;
    if (quality.msaa <= 1) {
        frames_.add(TimedFrame{double(quality.slices), renderedPixels, frameMs});
        return;
    }
    // Taken as the cost of one sample: llvmpipe shades once a pixel, so more
    // samples cost far less than in proportion (ui/interactive_quality.h);
    // the first drag frame errs towards fewer slices, not a multiple of the target.
    multisampled_ = TimeModel{0.0, frameMs / (double(quality.slices) * renderedPixels)};
}

}  // namespace dovetail
