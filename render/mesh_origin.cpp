#include "render/mesh_origin.h"

#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace dovetail {

glm::dvec3 meshOrigin(const Mesh& mesh) {
    if (mesh.positions.empty()) return glm::dvec3(0.0);
    glm::dvec3 low(std::numeric_limits<double>::max()), high(-std::numeric_limits<double>::max());
    for (const glm::dvec3& p : mesh.positions) {
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    return 0.5 * (low + high);
}

glm::dmat4 worldFromStored(const Mesh& mesh, const glm::dvec3& origin) {
    return glm::translate(mesh.transform, origin);
}

}  // namespace dovetail
