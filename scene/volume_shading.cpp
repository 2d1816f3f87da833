#include "scene/volume_shading.h"

#include <algorithm>
#include <cmath>

#include "scene/volume.h"

namespace dovetail {

double gradientFloor(const Volume& volume) {
    const auto& points = volume.transfer.points;
    double span = points.size() < 2 ? 0.0 : points.back().scalar - points.front().scalar;
    return span > 0.0 ? 1e-3 * span : 1.0;
}

glm::dvec3 indexGradient(const Volume& volume, const glm::dvec3& index) {
    const glm::dvec3 low(-0.5), high = glm::dvec3(volume.dims) - 0.5;
    auto at = [&](const glm::dvec3& p) {
        bool inside = false;
        return volume.sampleIndex(glm::clamp(p, low, high), inside);
    };
    glm::dvec3 g;
    for (int a = 0; a < 3; ++a) {
        glm::dvec3 step(0.0);
        step[a] = 1.0;
        g[a] = 0.5 * (at(index + step) - at(index - step));
    }
    return g;
}

glm::dvec3 shadeEmission(const VolumeShading& shading, const glm::dvec3& rgb, double gradientMagnitude,
                         double floor, const glm::dvec3& worldGradient, const glm::dvec3& towardEye) {
    double length = glm::length(worldGradient);
    if (!(gradientMagnitude > 0.0) || !(length > 0.0)) return rgb;
    glm::dvec3 normal = -worldGradient / length;
    double facing = std::max(glm::dot(normal, towardEye), 0.0);
    glm::dvec3 lit = rgb * (shading.ambient + shading.diffuse * facing) + shading.specular * std::pow(facing, shading.shininess);
    double weight = std::min(gradientMagnitude / floor, 1.0);
    return glm::min(rgb + (lit - rgb) * weight, glm::dvec3(1.0));
}

}  // namespace dovetail
