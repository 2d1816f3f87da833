#pragma once
// Intra-slab order `bsp`: the translucent meshes' bsp pieces (bsp_forest.h),
// walked back to front from the eye and bucketed in that order, so each slab
// draws its pieces in visibility order. The forest stays built between frames
// and between this order and the adaptive one.
#include <vector>

#include "render/bsp_forest.h"
#include "render/intra_slab_order.h"
#include "render/slab_buckets.h"

namespace dovetail {

class BspOrder : public SlabOrdering {
public:
    bool usesStorageBuckets() const override { return false; }
    void order(const OrderingFrame& frame, SlabDrawList& drawList) override;
    void meshesChanged() override { forest_.clear(); }
    void meshChanged(size_t mesh) override { forest_.meshChanged(mesh); }
    // Rebuilds what the meshes' motion invalidated, uploads the pieces when
    // they changed, and buckets them in visibility order (for the adaptive order too).
    void bucketPieces(const OrderingFrame& frame);
    // The pieces' buckets, as indices after the meshes' own triangles.
    const SlabBuckets& buckets() const { return buckets_; }

private:
    BspForest forest_;
    std::vector<uint32_t> order_;
    std::vector<float> depths_;
    SlabBuckets buckets_;
};

}  // namespace dovetail
