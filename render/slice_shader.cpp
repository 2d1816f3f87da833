#include "render/slice_shader.h"

#include <algorithm>

#include "render/preintegration_shader.h"
#include "render/volume_shading.h"

namespace dovetail {

namespace {

std::string mediumPrelude(const std::vector<int>& pointCounts, bool forSlices, bool preintegrated,
                          const std::vector<bool>& shaded) {
    int volumes = std::max<int>(1, static_cast<int>(pointCounts.size()));
    int points = 1;
    for (int count : pointCounts) points = std::max(points, count);
    std::string text = "#define VOLUME_COUNT " + std::to_string(volumes) + "\n#define POINT_COUNT " +
                       std::to_string(points) + "\n";
    text += forSlices ? "centroid in vec3 textureCoordinate[VOLUME_COUNT];\n" : "uniform mat4 textureFromEye[VOLUME_COUNT];\n";
    text += R"glsl(
uniform sampler3D voxels[VOLUME_COUNT];
uniform vec2 valueToScalar[VOLUME_COUNT];       // scalar = value * x + y
// Transfer functions as telescoping sums (volume_textures.h).
uniform vec2 transferSegment[VOLUME_COUNT * POINT_COUNT];
uniform vec4 transferDelta[VOLUME_COUNT * POINT_COUNT];
uniform float unitDistance[VOLUME_COUNT];
// Each volume's opacity scale, 0 when hidden (shown_objects.h): exact at 1.
uniform float extinctionScale[VOLUME_COUNT];

const float kMaxOpacity = 1.0 - 1e-7;

// -ln(1 - a) without losing the digits of small a.
float opticalDepth(float a) {
    a = clamp(a, 0.0, kMaxOpacity);
    float series = a * (1.0 + a * (0.5 + a * (1.0 / 3.0 + a * 0.25)));
    return a < 0.01 ? series : -log(1.0 - a);
}
)glsl";
    if (preintegrated) return text + preintegratedMediumCode(static_cast<int>(pointCounts.size()), forSlices);
    text += shadingDeclarations(shaded);
    std::string calls;
    for (size_t i = 0; i < pointCounts.size(); ++i) {
        std::string v = std::to_string(i);
        const bool shadedSlot = i < shaded.size() && shaded[i];
        if (shadedSlot) text += shadingFunction(static_cast<int>(i));
        int base = static_cast<int>(i) * points;
        text += "void accumulate" + v + "(vec3 coordinate, " + std::string(shadedSlot ? "vec3 eyePoint, " : "") + "inout float extinction, inout vec3 emission) {\n"
                "    float inside = float(all(greaterThanEqual(coordinate, vec3(0.0))) &&\n"
                "                         all(lessThanEqual(coordinate, vec3(1.0))));\n"
                "    // An explicit level of detail spares llvmpipe derivatives (no mipmaps).\n"
                "    float scalar = textureLod(voxels[" + v + "], coordinate, 0.0).r * valueToScalar[" + v +
                "].x + valueToScalar[" + v + "].y;\n"
                "    vec4 rgba = transferDelta[" + std::to_string(base) + "];\n";
        for (int j = 1; j < pointCounts[i]; ++j) {
            std::string k = std::to_string(base + j);
            text += "    rgba += transferDelta[" + k + "] * clamp((scalar - transferSegment[" + k +
                    "].x) * transferSegment[" + k + "].y, 0.0, 1.0);\n";
        }
        text += "    float sigma = inside * opticalDepth(rgba.a) / unitDistance[" + v + "] * extinctionScale[" + v + "];\n"
                + std::string(shadedSlot ? "    if (sigma > 0.0) rgba.rgb = shade" + v + "(coordinate, rgba.rgb, eyePoint);\n" : "") +
                "    extinction += sigma;\n"
                "    emission += sigma * rgba.rgb;\n}\n";
        const std::string eyeArgument = shadedSlot ? (forSlices ? "eyePosition, " : "point, ") : "";
        calls += forSlices ? " accumulate" + v + "(textureCoordinate[" + v + "], " + eyeArgument + "extinction, emission);"
                           : " accumulate" + v + "((textureFromEye[" + v + "] * vec4(point, 1.0)).xyz, " + eyeArgument + "extinction, emission);";
    }
    if (forSlices) {
        text += "#define ACCUMULATE_VOLUMES" + calls + "\n";
    } else {
        text += "#define HAS_VOLUMES " + std::to_string(pointCounts.empty() ? 0 : 1) + "\n"
                "void mediumAt(vec3 point, out float extinction, out vec3 emission) {\n"
                "    extinction = 0.0;\n    emission = vec3(0.0);\n   " + calls + "\n}\n";
    }
    return text;
}

}  // namespace

std::string sliceShaderPrelude(const std::vector<int>& pointCounts, bool preintegrated, const std::vector<bool>& shaded) {
    return mediumPrelude(pointCounts, true, preintegrated, shaded);
}
std::string polygonShaderPrelude(const std::vector<int>& pointCounts, bool preintegrated,
                                 const std::vector<bool>& shaded) {
    return mediumPrelude(pointCounts, false, preintegrated, shaded);
}

}  // namespace dovetail
