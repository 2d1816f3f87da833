#include "ui/volume_histogram.h"

#include <algorithm>

namespace dovetail {

uint64_t VolumeHistogram::largest() const {
    return counts.empty() ? 0 : *std::max_element(counts.begin(), counts.end());
}

VolumeHistogram computeHistogram(const Volume& volume, int bins) {
    VolumeHistogram histogram;
    const size_t count = volume.voxels.count();
    if (count == 0 || bins <= 0) return histogram;
    glm::dvec2 range = volume.scalarRange();
    histogram.low = range.x;
    histogram.high = range.y;
    histogram.counts.assign(static_cast<size_t>(bins), 0);
    const double span = range.y - range.x;
    const double scale = span > 0.0 ? bins / span : 0.0;
    for (size_t i = 0; i < count; ++i) {
        // The largest value lands at index `bins`: it belongs to the last, closed bin.
        size_t bin = static_cast<size_t>((volume.voxels.at(i) - range.x) * scale);
        histogram.counts[std::min(bin, histogram.counts.size() - 1)]++;
    }
    return histogram;
}

}  // namespace dovetail
