#include "scene/volume.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

glm::dmat4 indexToLocalFromSpacing(const glm::dvec3& spacing) {
    return glm::scale(glm::translate(glm::dmat4(1.0), 0.5 * spacing), spacing);
}

double Volume::sampleIndex(const glm::dvec3& index, bool& inside) const {
    glm::dvec3 upper = glm::dvec3(dims) - 0.5;
    inside = index.x >= -0.5 && index.y >= -0.5 && index.z >= -0.5 && index.x <= upper.x &&
             index.y <= upper.y && index.z <= upper.z;
    if (!inside) return 0.0;
    glm::dvec3 clamped = glm::clamp(index, glm::dvec3(0.0), glm::dvec3(dims - 1));
    glm::ivec3 base = glm::min(glm::ivec3(glm::floor(clamped)), glm::max(dims - 2, 0));
    glm::dvec3 t = clamped - glm::dvec3(base);
    glm::ivec3 next = glm::min(base + 1, dims - 1);
    double c00 = voxel(base.x, base.y, base.z) * (1 - t.x) + voxel(next.x, base.y, base.z) * t.x;
    double c10 = voxel(base.x, next.y, base.z) * (1 - t.x) + voxel(next.x, next.y, base.z) * t.x;
    double c01 = voxel(base.x, base.y, next.z) * (1 - t.x) + voxel(next.x, base.y, next.z) * t.x;
    double c11 = voxel(base.x, next.y, next.z) * (1 - t.x) + voxel(next.x, next.y, next.z) * t.x;
    double c0 = c00 * (1 - t.y) + c10 * t.y;
    double c1 = c01 * (1 - t.y) + c11 * t.y;
    return c0 * (1 - t.z) + c1 * t.z;
}

std::array<glm::dvec3, 8> Volume::worldCorners() const {
    std::array<glm::dvec3, 8> corners;
    glm::dmat4 toWorld = indexToWorld();
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 index((i & 1) ? dims.x - 0.5 : -0.5, (i & 2) ? dims.y - 0.5 : -0.5,
                         (i & 4) ? dims.z - 0.5 : -0.5);
        corners[i] = glm::dvec3(toWorld * glm::dvec4(index, 1.0));
    }
    return corners;
}

glm::dvec2 Volume::scalarRange() const {
    if (voxels.empty()) return glm::dvec2(0.0);
    double low = voxels.at(0), high = low;
    for (size_t i = 1; i < voxels.count(); ++i) {
        double v = voxels.at(i);
        low = std::min(low, v);
        high = std::max(high, v);
    }
    return glm::dvec2(low, high);
}

}  // namespace dovetail
