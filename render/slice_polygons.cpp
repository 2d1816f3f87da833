#include "render/slice_polygons.h"

#include <algorithm>
#include <cmath>

namespace dovetail {
namespace {
// The 12 edges of a cell as pairs of corner indices (bit 0, 1, 2: +x, +y, +z),
// the lower corner first, so neighbours compute a shared edge the same way.
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
}  // namespace

void SlicePolygons::build(const SlabLayout& layout, const ProxyGrid& grid) {
    vertices_.clear();
    first_.assign(1, 0);
    const int nx = grid.cells.x + 1, ny = grid.cells.y + 1;
    auto corner = [&](uint32_t cell, int c) -> const glm::dvec3& {
        int x = cell % grid.cells.x, y = (cell / grid.cells.x) % grid.cells.y,
            z = cell / (grid.cells.x * grid.cells.y);
        x += c & 1;
        y += (c >> 1) & 1;
        z += (c >> 2) & 1;
        return grid.eyeVertices[(static_cast<size_t>(z) * ny + y) * nx + x];
    };
    cellDepths_.resize(grid.occupied.size());
    for (size_t i = 0; i < grid.occupied.size(); ++i) {
        double low = 1e300, high = -1e300;
        for (int c = 0; c < 8; ++c) {
            double depth = -corner(grid.occupied[i], c).z;
            low = std::min(low, depth);
            high = std::max(high, depth);
        }
        cellDepths_[i] = {low, high};
    }
    glm::dvec3 polygon[12];
    double angle[12];
    int order[12];
    for (int k = 0; k < layout.sliceCount; ++k) {
        double depth = layout.sliceDepth(k), z = -depth;
        for (size_t i = 0; i < grid.occupied.size(); ++i) {
            if (depth < cellDepths_[i].x || depth > cellDepths_[i].y) continue;
            int n = 0;
            for (const auto& edge : kEdges) {
                const glm::dvec3& a = corner(grid.occupied[i], edge[0]);
                const glm::dvec3& b = corner(grid.occupied[i], edge[1]);
                if ((a.z - z) * (b.z - z) > 0 || a.z == b.z) continue;
                double t = (z - a.z) / (b.z - a.z);
                polygon[n++] = a + (b - a) * t;
            }
            if (n < 3) continue;
            // The cut of a convex cell is convex: order its points by angle.
            glm::dvec3 centre(0.0);
            for (int j = 0; j < n; ++j) centre += polygon[j];
            centre /= n;
            for (int j = 0; j < n; ++j) {
                angle[j] = std::atan2(polygon[j].y - centre.y, polygon[j].x - centre.x);
                order[j] = j;
            }
            std::sort(order, order + n, [&](int a, int b) { return angle[a] < angle[b]; });
            for (int j = 1; j + 1 < n; ++j) {
                vertices_.emplace_back(polygon[order[0]].x, polygon[order[0]].y, z);
                vertices_.emplace_back(polygon[order[j]].x, polygon[order[j]].y, z);
                vertices_.emplace_back(polygon[order[j + 1]].x, polygon[order[j + 1]].y, z);
            }
        }
        first_.push_back(static_cast<int>(vertices_.size()));
    }
}

}  // namespace dovetail
