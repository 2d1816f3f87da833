#pragma once
// ImageOrientationPatient compared across a series. Slices of different
// orientations (two scouts at 90 degrees, radial projections) are never one
// volume: a series holding several is split into one choice per orientation.
#include <string>

#include <glm/glm.hpp>

#include "io/volume_file.h"

namespace dovetail {

// Direction cosines agreeing to 1e-3 (IOP is written to 4 decimals or more,
// so rounding alone differs by under 1e-4; a tilt of 0.1 degrees is 1.7e-3).
bool sameOrientation(const glm::dvec3& rowA, const glm::dvec3& columnA, const glm::dvec3& rowB,
                     const glm::dvec3& columnB);

// "axial", "coronal" or "sagittal": the patient axis nearest the slice normal.
std::string orientationLabel(const glm::dvec3& row, const glm::dvec3& column);

// "sagittal, row (0, -1, 0), column (0, 0, -1), 1 file": for lists to choose from.
std::string describeOrientation(const DicomOrientationSummary& orientation);

}  // namespace dovetail
