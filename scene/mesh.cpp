#include "scene/mesh.h"

#include <map>
#include <tuple>

namespace dovetail {

void computeSmoothNormals(Mesh& mesh) {
    using Key = std::tuple<double, double, double>;
    std::map<Key, glm::dvec3> accumulated;
    auto key = [](const glm::dvec3& p) { return Key(p.x, p.y, p.z); };
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        const glm::dvec3* p = &mesh.positions[3 * t];
        // The cross product's length is twice the area: larger faces weigh more.
        glm::dvec3 faceNormal = glm::cross(p[1] - p[0], p[2] - p[0]);
        for (int corner = 0; corner < 3; ++corner) accumulated[key(p[corner])] += faceNormal;
    }
    mesh.normals.resize(mesh.positions.size());
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
        glm::dvec3 n = accumulated[key(mesh.positions[i])];
        double length = glm::length(n);
        mesh.normals[i] = length > 0 ? glm::vec3(n / length) : glm::vec3(0, 0, 1);
    }
}

}  // namespace dovetail
