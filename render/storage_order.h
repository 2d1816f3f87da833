#pragma once
// Intra-slab order `none` (and the per-pixel lists' input): each slab draws
// its bucket in storage order, as the paper does.
#include "render/intra_slab_order.h"

namespace dovetail {

class StorageOrder : public SlabOrdering {
public:
    void order(const OrderingFrame& frame, SlabDrawList& drawList) override;
};

}  // namespace dovetail
