#pragma once
// Translucent triangles sorted into the slab buckets of a SlabLayout: each
// triangle goes into every bucket its eye-depth range meets. One counting sort
// over the triangles; the arrays keep their capacity, so a steady-state frame
// allocates nothing.
#include <cstdint>
#include <span>
#include <vector>

#include "render/slab_layout.h"

namespace dovetail {

class SlabBuckets {
public:
    // `vertexDepths` holds three eye depths per triangle. `order`, when not
    // empty, is the sequence in which triangles enter the buckets (a visibility
    // order from a sort); empty means storage order. Each triangle's range is
    // widened by `tolerance` so that rounding on the GPU never loses a fragment.
    void build(const SlabLayout& layout, std::span<const float> vertexDepths,
               std::span<const uint32_t> order, double tolerance);

    int bucketCount() const { return static_cast<int>(offsets_.size()) - 1; }
    uint32_t bucketBegin(int bucket) const { return offsets_[bucket]; }
    uint32_t bucketSize(int bucket) const { return offsets_[bucket + 1] - offsets_[bucket]; }
    // Triangle indices, bucket after bucket.
    const std::vector<uint32_t>& entries() const { return entries_; }
    size_t totalEntries() const { return entries_.size(); }

private:
    std::vector<uint32_t> offsets_;
    std::vector<uint32_t> cursor_;
    std::vector<uint32_t> entries_;
    std::vector<int32_t> firstBucket_;
    std::vector<int32_t> lastBucket_;
};

}  // namespace dovetail
