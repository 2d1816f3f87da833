#include "render/brick_occupancy.h"

#include <algorithm>
#include <limits>

namespace dovetail {

void BrickOccupancy::build(const Volume& volume) {
    const glm::ivec3 dims = volume.dims;
    bricks_ = (dims + kBrickSize - 1) / kBrickSize;
    ranges_.assign(static_cast<size_t>(bricks_.x) * bricks_.y * bricks_.z,
                   glm::vec2(std::numeric_limits<float>::max(), -std::numeric_limits<float>::max()));
    // Each voxel widens every brick whose apron-extended extent holds it.
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                float v = static_cast<float>(volume.voxel(x, y, z));
                glm::ivec3 p(x, y, z);
                glm::ivec3 low = glm::max((p - 1) / kBrickSize, glm::ivec3(0));
                glm::ivec3 high = glm::min((p + 1) / kBrickSize, bricks_ - 1);
                for (int bz = low.z; bz <= high.z; ++bz)
                    for (int by = low.y; by <= high.y; ++by)
                        for (int bx = low.x; bx <= high.x; ++bx) {
                            glm::vec2& r = ranges_[(static_cast<size_t>(bz) * bricks_.y + by) * bricks_.x + bx];
                            r.x = std::min(r.x, v);
                            r.y = std::max(r.y, v);
                        }
            }
}

void BrickOccupancy::classify(const TransferFunction& function) {
    occupied_.clear();
    for (size_t i = 0; i < ranges_.size(); ++i)
        if (function.maxOpacity(ranges_[i].x, ranges_[i].y) > 0.0) occupied_.push_back(static_cast<uint32_t>(i));
}

void BrickOccupancy::markVisible(BrickGrid& grid) const {
    for (uint32_t cell : occupied_) grid.occupied[cell] = 1;
}

bool BrickOccupancy::visibleBounds(const glm::ivec3& dims, glm::dvec3& low, glm::dvec3& high) const {
    glm::ivec3 first(std::numeric_limits<int>::max()), last(-1);
    for (uint32_t cell : occupied_) {
        glm::ivec3 b(cell % bricks_.x, (cell / bricks_.x) % bricks_.y, cell / (bricks_.x * bricks_.y));
        first = glm::min(first, b);
        last = glm::max(last, b);
    }
    if (occupied_.empty()) return false;
    for (int axis = 0; axis < 3; ++axis) {
        low[axis] = gridCoordinate(first[axis], bricks_[axis], dims[axis]);
        high[axis] = gridCoordinate(last[axis] + 1, bricks_[axis], dims[axis]);
    }
    return true;
}

}  // namespace dovetail
