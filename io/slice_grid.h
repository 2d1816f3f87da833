#pragma once
// The grid a series of slices lies on: a least-squares line through the
// slice positions against their indices. Positions written rounded (to 0.1 mm,
// say) jitter the gaps between slices, and the median gap then drifts over a
// long series; the fit does not.
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct SliceGrid {
    glm::dvec3 origin{0.0};  // the centre of slice index 0
    glm::dvec3 step{0.0};    // from one slice index to the next
    double deviation = 0.0;  // the farthest any position lies from origin + index * step, in mm
};

// `indices` are the slices' places on the grid (consecutive, or with the
// indices of missing slices left out); at least two distinct ones.
SliceGrid fitSliceGrid(const std::vector<glm::dvec3>& positions, const std::vector<double>& indices);

}  // namespace dovetail
