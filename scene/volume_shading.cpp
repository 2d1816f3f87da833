#include "scene/volume_shading.h"

#include <algorithm>
#include <cmath>

#include "scene/volume.h"

namespace dovetail {

double gradientFloor(const Volume& volume) {
    glm::dvec2 range = volume.scalarRange();
    double span = range.y - range.x;
    return span > 0.0 ? kGradientFloorShare * span : 1.0;
}

glm::dvec3 shadeEmission(const VolumeShading& shading, const glm::dvec3& rgb, double weight,
                         const glm::dvec3& worldNormal, const glm::dvec3& towardEye) {
    double length = glm::length(worldNormal);
    double facing = length > 0.0 ? std::max(glm::dot(worldNormal, towardEye), 0.0) / length : 0.0;
    glm::dvec3 lit = rgb * (shading.ambient + shading.diffuse * facing) + shading.specular * std::pow(facing, shading.shininess);
    return glm::min(rgb + (lit - rgb) * weight, glm::dvec3(1.0));
}

}  // namespace dovetail
