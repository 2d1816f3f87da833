#include "io/dicom_orientation.h"

#include <cmath>
#include <cstdio>

namespace dovetail {

bool sameOrientation(const glm::dvec3& rowA, const glm::dvec3& columnA, const glm::dvec3& rowB,
                     const glm::dvec3& columnB) {
    constexpr double kTolerance = 1e-3;
    for (int a = 0; a < 3; ++a)
        if (std::abs(rowA[a] - rowB[a]) > kTolerance || std::abs(columnA[a] - columnB[a]) > kTolerance) return false;
    return true;
}

std::string orientationLabel(const glm::dvec3& row, const glm::dvec3& column) {
    glm::dvec3 normal = glm::abs(glm::cross(row, column));
    if (normal.z >= normal.x && normal.z >= normal.y) return "axial";
    return normal.y >= normal.x ? "coronal" : "sagittal";
}

std::string describeOrientation(const DicomOrientationSummary& orientation) {
    auto vector = [](const glm::dvec3& v) {
        char text[96];
        std::snprintf(text, sizeof(text), "(%.4g, %.4g, %.4g)", v.x + 0.0, v.y + 0.0, v.z + 0.0);  // + 0.0: no "-0"
        return std::string(text);
    };
    std::string text = orientation.label;
    if (orientation.label != "unknown") text += ", row " + vector(orientation.row) + ", column " + vector(orientation.column);
    return text + ", " + std::to_string(orientation.files) + (orientation.files == 1 ? " file" : " files");
}

}  // namespace dovetail
