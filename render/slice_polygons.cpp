#include "render/slice_polygons.h"

#include <algorithm>
#include <cmath>

namespace dovetail {
namespace {
// The 12 edges of a box as pairs of corner indices that differ in one bit.
constexpr int kEdges[12][2] = {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                               {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
}  // namespace

void SlicePolygons::build(const SlabLayout& layout, const BoxCorners& eyeCorners, bool visible) {
    vertices_.clear();
    first_.assign(1, 0);
    glm::dvec3 polygon[12];
    double angle[12];
    int order[12];
    for (int k = 0; k < layout.sliceCount; ++k) {
        double z = -layout.sliceDepth(k);
        int n = 0;
        for (const auto& edge : kEdges) {
            if (!visible) break;
            const glm::dvec3& a = eyeCorners[edge[0]];
            const glm::dvec3& b = eyeCorners[edge[1]];
            if ((a.z - z) * (b.z - z) > 0 || a.z == b.z) continue;
            double t = (z - a.z) / (b.z - a.z);
            polygon[n++] = a + (b - a) * t;
        }
        if (n >= 3) {
            // The cut of a convex box is convex: order its points by angle.
            glm::dvec3 centre(0.0);
            for (int i = 0; i < n; ++i) centre += polygon[i];
            centre /= n;
            for (int i = 0; i < n; ++i) {
                angle[i] = std::atan2(polygon[i].y - centre.y, polygon[i].x - centre.x);
                order[i] = i;
            }
            std::sort(order, order + n, [&](int i, int j) { return angle[i] < angle[j]; });
            for (int i = 1; i + 1 < n; ++i) {
                vertices_.emplace_back(polygon[order[0]].x, polygon[order[0]].y, z);
                vertices_.emplace_back(polygon[order[i]].x, polygon[order[i]].y, z);
                vertices_.emplace_back(polygon[order[i + 1]].x, polygon[order[i + 1]].y, z);
            }
        }
        first_.push_back(static_cast<int>(vertices_.size()));
    }
}

}  // namespace dovetail
