#include "geometry/distance_transform.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace dovetail {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// One row's 1D transform along an axis of spacing `step`. sites[q] is the
// nearest foreground voxel found by the earlier passes for row position q
// (kNoVoxel: none), siteCost[q] its squared distance. Writes each position's
// new nearest voxel into `result`. Scratch vectors are the caller's, so a
// pass allocates once.
struct RowTransform {
    std::vector<int> envelope;        // row positions of the parabolas in the lower envelope
    std::vector<double> boundary;     // boundary[k]: where parabola k starts to be the lowest
    double stepSquared = 1.0;

    // Where the parabola of site r falls below that of site q (q < r), in row positions.
    double crossing(int q, double costQ, int r, double costR) const {
        return ((costR + stepSquared * r * r) - (costQ + stepSquared * q * q)) / (2.0 * stepSquared * (r - q));
    }

    void run(const std::vector<uint32_t>& sites, const std::vector<double>& siteCost, std::vector<uint32_t>& result) {
        int n = static_cast<int>(sites.size());
        envelope.resize(n);
        boundary.resize(n + 1);
        int k = -1;
        for (int q = 0; q < n; ++q) {
            if (sites[q] == DistanceTransform::kNoVoxel) continue;
            if (k < 0) {
                envelope[0] = q;
                boundary[0] = -kInfinity;
                boundary[1] = kInfinity;
                k = 0;
                continue;
            }
            double s = crossing(envelope[k], siteCost[envelope[k]], q, siteCost[q]);
            // boundary[0] is -infinity, so this stops at k = 0 at the latest.
            while (s <= boundary[k]) {
                --k;
                s = crossing(envelope[k], siteCost[envelope[k]], q, siteCost[q]);
            }
            ++k;
            envelope[k] = q;
            boundary[k] = s;
            boundary[k + 1] = kInfinity;
        }
        if (k < 0) {
            for (int q = 0; q < n; ++q) result[q] = DistanceTransform::kNoVoxel;
            return;
        }
        int j = 0;
        for (int q = 0; q < n; ++q) {
            while (boundary[j + 1] < q) ++j;
            result[q] = sites[envelope[j]];
        }
    }
};

}  // namespace

DistanceTransform euclideanDistanceTransform(const std::vector<uint8_t>& mask, const glm::ivec3& dims,
                                             const glm::dvec3& spacing) {
    if (dims.x < 1 || dims.y < 1 || dims.z < 1) throw std::invalid_argument("distance transform: empty grid");
    size_t count = static_cast<size_t>(dims.x) * dims.y * dims.z;
    if (count >= DistanceTransform::kNoVoxel)
        throw std::invalid_argument("distance transform: more voxels than 32-bit indices can name");
    if (mask.size() != count) throw std::invalid_argument("distance transform: the mask's size is not the grid's");
    if (!(spacing.x > 0 && spacing.y > 0 && spacing.z > 0) || !std::isfinite(spacing.x + spacing.y + spacing.z))
        throw std::invalid_argument("distance transform: the spacing must be positive and finite");

    DistanceTransform transform;
    transform.dims = dims;
    transform.spacing = spacing;
    transform.nearest.resize(count);
    for (size_t i = 0; i < count; ++i)
        transform.nearest[i] = mask[i] ? static_cast<uint32_t>(i) : DistanceTransform::kNoVoxel;

    // The exact squared distance from a voxel to a foreground voxel, in double
    // from their integer offsets: every pass compares exact site costs, not
    // costs rounded by an earlier pass.
    auto squaredDistance = [&](const glm::ivec3& voxel, uint32_t site) {
        if (site == DistanceTransform::kNoVoxel) return kInfinity;
        glm::dvec3 offset = glm::dvec3(transform.voxelOf(site) - voxel) * spacing;
        return glm::dot(offset, offset);
    };

    RowTransform row;
    std::vector<uint32_t> sites, result;
    std::vector<double> cost;
    const size_t strides[3] = {1, static_cast<size_t>(dims.x), static_cast<size_t>(dims.x) * dims.y};
    for (int axis = 0; axis < 3; ++axis) {
        int n = dims[axis];
        int other1 = (axis + 1) % 3, other2 = (axis + 2) % 3;
        row.stepSquared = spacing[axis] * spacing[axis];
        sites.resize(n);
        result.resize(n);
        cost.resize(n);
        for (int b = 0; b < dims[other2]; ++b)
            for (int a = 0; a < dims[other1]; ++a) {
                glm::ivec3 voxel(0);
                voxel[other1] = a;
                voxel[other2] = b;
                size_t start = transform.linearIndex(voxel);
                for (int q = 0; q < n; ++q) {
                    voxel[axis] = q;
                    sites[q] = transform.nearest[start + q * strides[axis]];
                    cost[q] = squaredDistance(voxel, sites[q]);
                }
                row.run(sites, cost, result);
                for (int q = 0; q < n; ++q) transform.nearest[start + q * strides[axis]] = result[q];
            }
    }

    transform.squaredDistance.resize(count);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x) {
                size_t i = transform.linearIndex({x, y, z});
                transform.squaredDistance[i] = static_cast<float>(squaredDistance({x, y, z}, transform.nearest[i]));
            }
    return transform;
}

}  // namespace dovetail
