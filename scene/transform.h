#pragma once
#include <glm/glm.hpp>

namespace dovetail {

// translate * Rz * Ry * Rx * scale: rotations about the fixed x, then y, then z axes.
glm::dmat4 composeTransform(const glm::dvec3& translate, const glm::dvec3& rotateDegrees,
                            const glm::dvec3& scale);

// A row-major 4x4 list of 16 numbers as a glm (column-major) matrix.
glm::dmat4 matrixFromRowMajor(const double values[16]);

}  // namespace dovetail
