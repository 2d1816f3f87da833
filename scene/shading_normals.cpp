#include "scene/shading_normals.h"

#include <algorithm>
#include <cmath>

#include "scene/volume.h"
#include "scene/volume_shading.h"

namespace dovetail {

ShadingNormals shadingNormals(const Volume& volume) {
    ShadingNormals normals;
    const glm::ivec3 n = volume.dims;
    normals.dims = n;
    normals.rgba.resize(size_t(4) * n.x * n.y * n.z);
    // d scalar / d local = (d index / d local)^T d scalar / d index.
    const glm::dmat3 localFromIndexGradient = glm::transpose(glm::inverse(glm::dmat3(volume.indexToLocal)));
    const double floor = gradientFloor(volume);
    const double saturation = floor / kGradientFloorShare * kNormalSaturationShare;
    auto at = [&](int x, int y, int z) {
        return volume.voxel(std::clamp(x, 0, n.x - 1), std::clamp(y, 0, n.y - 1), std::clamp(z, 0, n.z - 1));
    };
    auto byte = [](double value) { return static_cast<uint8_t>(std::lround(std::clamp(value, 0.0, 255.0))); };
    size_t k = 0;
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                glm::dvec3 g(0.5 * (at(x + 1, y, z) - at(x - 1, y, z)), 0.5 * (at(x, y + 1, z) - at(x, y - 1, z)),
                             0.5 * (at(x, y, z + 1) - at(x, y, z - 1)));
                glm::dvec3 local = localFromIndexGradient * g;
                double strength = glm::length(g), localLength = glm::length(local);
                glm::dvec3 v = localLength > 0.0 ? -local / localLength * std::min(strength / saturation, 1.0)
                                                 : glm::dvec3(0.0);
                for (int c = 0; c < 3; ++c) normals.rgba[k++] = byte(128.0 + 127.0 * v[c]);
                normals.rgba[k++] = byte(255.0 * std::min(strength / floor, 1.0));
            }
    return normals;
}

glm::dvec4 sampleShadingNormal(const ShadingNormals& normals, const glm::dvec3& index) {
    const glm::ivec3 n = normals.dims;
    glm::dvec3 clamped = glm::clamp(index, glm::dvec3(0.0), glm::dvec3(n - 1));
    glm::ivec3 base = glm::min(glm::ivec3(glm::floor(clamped)), glm::max(n - 2, 0));
    glm::dvec3 t = clamped - glm::dvec3(base);
    glm::ivec3 next = glm::min(base + 1, n - 1);
    auto texel = [&](int x, int y, int z) {
        const uint8_t* p = &normals.rgba[4 * ((size_t(z) * n.y + y) * n.x + x)];
        return glm::dvec4(p[0], p[1], p[2], p[3]);
    };
    glm::dvec4 c00 = glm::mix(texel(base.x, base.y, base.z), texel(next.x, base.y, base.z), t.x);
    glm::dvec4 c10 = glm::mix(texel(base.x, next.y, base.z), texel(next.x, next.y, base.z), t.x);
    glm::dvec4 c01 = glm::mix(texel(base.x, base.y, next.z), texel(next.x, base.y, next.z), t.x);
    glm::dvec4 c11 = glm::mix(texel(base.x, next.y, next.z), texel(next.x, next.y, next.z), t.x);
    glm::dvec4 bytes = glm::mix(glm::mix(c00, c10, t.y), glm::mix(c01, c11, t.y), t.z);
    return glm::dvec4(decodeNormalComponent(bytes.x), decodeNormalComponent(bytes.y), decodeNormalComponent(bytes.z),
                      bytes.w / 255.0);
}

}  // namespace dovetail
