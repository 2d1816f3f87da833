#pragma once
// Intra-slab order `adaptive`: per slab, the paper's bound on the error of
// storage order (order_bound.h); slabs over render.adaptive_tolerance draw the
// bsp order's pieces, the others their storage-order triangles.
#include <vector>

#include <glm/glm.hpp>

#include "render/bsp_order.h"
#include "render/order_bound.h"

namespace dovetail {

class AdaptiveOrder : public SlabOrdering {
public:
    // Shares the bsp order's forest, so switching between the two rebuilds nothing.
    explicit AdaptiveOrder(BspOrder& bsp) : bsp_(bsp) {}
    void order(const OrderingFrame& frame, SlabDrawList& drawList) override;

private:
    void measureOrderBounds(const OrderingFrame& frame);

    BspOrder& bsp_;
    std::vector<double> slabBounds_;
    std::vector<glm::vec4> screenBoxes_;  // NDC x min, y min, x max, y max
    std::vector<uint32_t> triangleMesh_, sweep_;
    std::vector<glm::dvec2> scalarRanges_;
    std::vector<ColorRange> meshColors_;  // per mesh, this frame: the colours composited
};

}  // namespace dovetail
