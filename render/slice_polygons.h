#pragma once
// Proxy geometry: the polygons where each slice plane cuts the occupied cells
// of a box grid (the volume's bricks, or one cell for the whole box).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/slab_layout.h"

namespace dovetail {

// A grid of cells over a box; vertex (i, j, k) at index (k * (ny+1) + j) * (nx+1) + i.
struct ProxyGrid {
    glm::ivec3 cells{1};
    std::vector<glm::dvec3> eyeVertices;  // eye coordinates, camera down -z
    std::vector<uint32_t> occupied;       // cell indices, x fastest
};

class SlicePolygons {
public:
    // Fills triangles (eye coordinates) for every slice of `layout`. Cells that
    // share a face cut it with bitwise identical points, so their polygons
    // meet without gaps or double coverage.
    void build(const SlabLayout& layout, const ProxyGrid& grid);

    const std::vector<glm::vec3>& vertices() const { return vertices_; }
    int first(int slice) const { return first_[slice]; }
    int count(int slice) const { return first_[slice + 1] - first_[slice]; }

private:
    std::vector<glm::vec3> vertices_;
    std::vector<int> first_;
    std::vector<glm::dvec2> cellDepths_;
};

}  // namespace dovetail
