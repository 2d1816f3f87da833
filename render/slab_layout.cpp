#include "render/slab_layout.h"

#include <cmath>
#include <limits>

namespace dovetail {

void SlabLayout::rebuild(double front, double back, int count) {
    sliceDepths.clear();
    sliceCount = 0;
    if (count <= 0 || !(back > front)) return;
    sliceCount = count;
    this->back = back;
    spacing = (back - front) / count;
    sliceDepths.resize(count);
    for (int k = 0; k < count; ++k) sliceDepths[k] = back - (k + 0.5) * spacing;
}

int SlabLayout::bucketOf(double depth) const {
    if (sliceCount == 0) return 0;
    if (depth >= sliceDepths[0]) return 0;
    if (depth < sliceDepths[sliceCount - 1]) return sliceCount;
    // Estimate from the spacing, then settle against the stored depths so the
    // answer agrees exactly with bucketRange.
    int k = static_cast<int>(std::floor((sliceDepths[0] - depth) / spacing)) + 1;
    if (k < 1) k = 1;
    if (k > sliceCount - 1) k = sliceCount - 1;
    while (k > 1 && depth >= sliceDepths[k - 1]) --k;
    while (k < sliceCount - 1 && depth < sliceDepths[k]) ++k;
    return k;
}

void SlabLayout::bucketRange(int bucket, double& low, double& high) const {
    const double infinity = std::numeric_limits<double>::infinity();
    if (sliceCount == 0) {
        low = -infinity;
        high = infinity;
        return;
    }
    low = bucket == sliceCount ? -infinity : sliceDepths[bucket];
    high = bucket == 0 ? infinity : sliceDepths[bucket - 1];
}

}  // namespace dovetail
