#pragma once
// Proxy geometry: the polygon where each slice plane cuts the proxy box.
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "render/slab_layout.h"

namespace dovetail {

// Corner i of a box has bit 0, 1, 2 choosing the high end along its x, y, z.
using BoxCorners = std::array<glm::dvec3, 8>;

class SlicePolygons {
public:
    // `eyeCorners`: the proxy box in eye coordinates (camera looking down -z).
    // Fills triangles (eye coordinates) for every slice of `layout`; none when
    // `visible` is false (every brick transparent).
    void build(const SlabLayout& layout, const BoxCorners& eyeCorners, bool visible);

    const std::vector<glm::vec3>& vertices() const { return vertices_; }
    int first(int slice) const { return first_[slice]; }
    int count(int slice) const { return first_[slice + 1] - first_[slice]; }

private:
    std::vector<glm::vec3> vertices_;
    std::vector<int> first_;
};

}  // namespace dovetail
