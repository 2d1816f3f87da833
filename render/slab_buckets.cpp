#include "render/slab_buckets.h"

#include <algorithm>

namespace dovetail {

void SlabBuckets::build(const SlabLayout& layout, std::span<const float> vertexDepths,
                        std::span<const uint32_t> order, double tolerance) {
    const size_t triangles = vertexDepths.size() / 3;
    const int buckets = layout.bucketCount();
    offsets_.assign(buckets + 1, 0);
    firstBucket_.resize(triangles);
    lastBucket_.resize(triangles);

    // Count: bucket index falls as depth grows, so the far end gives the first bucket.
    for (size_t t = 0; t < triangles; ++t) {
        const float* d = &vertexDepths[3 * t];
        double nearest = std::min({d[0], d[1], d[2]}) - tolerance;
        double farthest = std::max({d[0], d[1], d[2]}) + tolerance;
        int first = layout.bucketOf(farthest);
        int last = layout.bucketOf(nearest);
        firstBucket_[t] = first;
        lastBucket_[t] = last;
        for (int b = first; b <= last; ++b) ++offsets_[b + 1];
    }
    for (int b = 0; b < buckets; ++b) offsets_[b + 1] += offsets_[b];

    // Place, in the given order, so each bucket keeps that order.
    cursor_.assign(offsets_.begin(), offsets_.end() - 1);
    entries_.resize(offsets_[buckets]);
    auto place = [&](uint32_t t) {
        for (int b = firstBucket_[t]; b <= lastBucket_[t]; ++b) entries_[cursor_[b]++] = t;
    };
    if (order.empty()) {
        for (size_t t = 0; t < triangles; ++t) place(static_cast<uint32_t>(t));
    } else {
        for (uint32_t t : order) place(t);
    }
}

}  // namespace dovetail
