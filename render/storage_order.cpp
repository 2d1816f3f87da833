#include "render/storage_order.h"

#include "render/triangle_bucketing.h"

namespace dovetail {

void StorageOrder::order(const OrderingFrame& frame, SlabDrawList& drawList) {
    const SlabBuckets& buckets = frame.storage.buckets();
    const std::vector<uint32_t>& toGlobal = frame.storage.translucentToGlobal();
    drawList.begin(frame.layout.bucketCount());
    for (int b = 0; b < frame.layout.bucketCount(); ++b) {
        const uint32_t* entries = buckets.entries().data() + buckets.bucketBegin(b);
        for (uint32_t i = 0; i < buckets.bucketSize(b); ++i) drawList.entries.push_back(toGlobal[entries[i]]);
        drawList.endBucket(b);
    }
}

}  // namespace dovetail
