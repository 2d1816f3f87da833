#include "scene/transform.h"

#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

glm::dmat4 composeTransform(const glm::dvec3& translate, const glm::dvec3& rotateDegrees,
                            const glm::dvec3& scale) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), translate);
    m = glm::rotate(m, glm::radians(rotateDegrees.z), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(rotateDegrees.y), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(rotateDegrees.x), glm::dvec3(1, 0, 0));
    return glm::scale(m, scale);
}

glm::dmat4 matrixFromRowMajor(const double values[16]) {
    glm::dmat4 m;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column) m[column][row] = values[row * 4 + column];
    return m;
}

}  // namespace dovetail
