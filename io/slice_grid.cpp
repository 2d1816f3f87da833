#include "io/slice_grid.h"

#include <algorithm>

namespace dovetail {

SliceGrid fitSliceGrid(const std::vector<glm::dvec3>& positions, const std::vector<double>& indices) {
    const double count = static_cast<double>(positions.size());
    double meanIndex = 0.0;
    glm::dvec3 meanPosition(0.0);
    for (size_t i = 0; i < positions.size(); ++i) {
        meanIndex += indices[i] / count;
        meanPosition += positions[i] / count;
    }
    // Each coordinate on its own: slope = sum (k - mean k)(p - mean p) / sum (k - mean k)^2.
    double spread = 0.0;
    glm::dvec3 covariance(0.0);
    for (size_t i = 0; i < positions.size(); ++i) {
        double k = indices[i] - meanIndex;
        spread += k * k;
        covariance += k * (positions[i] - meanPosition);
    }
    SliceGrid grid;
    grid.step = covariance / spread;
    grid.origin = meanPosition - meanIndex * grid.step;
    for (size_t i = 0; i < positions.size(); ++i)
        grid.deviation = std::max(grid.deviation, glm::length(positions[i] - (grid.origin + indices[i] * grid.step)));
    return grid;
}

}  // namespace dovetail
