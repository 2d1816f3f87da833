#include "render/brick_boxes.h"

#include <algorithm>

namespace dovetail {

std::vector<BrickBox> mergeIntoBoxes(const BrickGrid& grid) {
    std::vector<BrickBox> boxes;
    std::vector<unsigned char> free = grid.occupied;  // occupied and not yet in a box
    const glm::ivec3 n = grid.counts;
    auto isFree = [&](int x, int y, int z) { return free[grid.index({x, y, z})] != 0; };
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                if (!isFree(x, y, z)) continue;
                glm::ivec3 high(x + 1, y + 1, z + 1);
                while (high.x < n.x && isFree(high.x, y, z)) ++high.x;
                auto rowFree = [&](int yy, int zz) {
                    for (int xx = x; xx < high.x; ++xx)
                        if (!isFree(xx, yy, zz)) return false;
                    return true;
                };
                while (high.y < n.y && rowFree(high.y, z)) ++high.y;
                auto layerFree = [&](int zz) {
                    for (int yy = y; yy < high.y; ++yy)
                        if (!rowFree(yy, zz)) return false;
                    return true;
                };
                while (high.z < n.z && layerFree(high.z)) ++high.z;
                for (int zz = z; zz < high.z; ++zz)
                    for (int yy = y; yy < high.y; ++yy)
                        for (int xx = x; xx < high.x; ++xx) free[grid.index({xx, yy, zz})] = 0;
                boxes.push_back({glm::ivec3(x, y, z), high});
            }
    return boxes;
}

void dilate(BrickGrid& grid, int radius) {
    if (radius <= 0) return;
    const glm::ivec3 n = grid.counts;
    // Separable: a box neighbourhood is the product of three runs.
    for (int axis = 0; axis < 3; ++axis) {
        std::vector<unsigned char> source = grid.occupied;
        for (int z = 0; z < n.z; ++z)
            for (int y = 0; y < n.y; ++y)
                for (int x = 0; x < n.x; ++x) {
                    glm::ivec3 b(x, y, z);
                    if (!source[grid.index(b)]) continue;
                    glm::ivec3 c = b;
                    int last = std::min(b[axis] + radius, n[axis] - 1);
                    for (c[axis] = std::max(b[axis] - radius, 0); c[axis] <= last; ++c[axis]) grid.occupied[grid.index(c)] = 1;
                }
    }
}

}  // namespace dovetail
