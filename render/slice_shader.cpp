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
    // Per volume: sample<i> the scalar, the transfer points' weights and the
    // extinction sigma<i>; color<i> the colour from the same weights. Apart,
    // so that the slice shader of one volume takes its colour as it is rather
    // than as emission over extinction (sigma rgb / sigma: one division and
    // three products less per fragment, the same value within float rounding).
    std::string calls, sampleCalls, extinctionSum, colorSum;
    for (size_t i = 0; i < pointCounts.size(); ++i) {
        std::string v = std::to_string(i);
        const bool shadedSlot = i < shaded.size() && shaded[i];
        if (shadedSlot) text += shadingFunction(static_cast<int>(i));
        int base = static_cast<int>(i) * points;
        std::string weights, opacity = "transferDelta[" + std::to_string(base) + "].a",
                             color = "transferDelta[" + std::to_string(base) + "].rgb";
        for (int j = 1; j < pointCounts[i]; ++j) {
            std::string k = std::to_string(base + j), w = "weight" + v + "_" + std::to_string(j);
            text += "float " + w + ";\n";
            weights += "    " + w + " = clamp((scalar - transferSegment[" + k + "].x) * transferSegment[" + k +
                       "].y, 0.0, 1.0);\n";
            opacity += " + transferDelta[" + k + "].a * " + w;
            color += " + transferDelta[" + k + "].rgb * " + w;
        }
        text += "float sigma" + v + ";\n"
                "void sample" + v + "(vec3 coordinate) {\n"
                "    float inside = float(all(greaterThanEqual(coordinate, vec3(0.0))) &&\n"
                "                         all(lessThanEqual(coordinate, vec3(1.0))));\n"
                "    // An explicit level of detail spares llvmpipe derivatives (no mipmaps).\n"
                "    float scalar = textureLod(voxels[" + v + "], coordinate, 0.0).r * valueToScalar[" + v +
                "].x + valueToScalar[" + v + "].y;\n" + weights +
                "    sigma" + v + " = inside * opticalDepth(" + opacity + ") / unitDistance[" + v + "] * extinctionScale[" + v + "];\n"
                "}\n"
                "vec3 color" + v + "(vec3 coordinate" + std::string(shadedSlot ? ", vec3 eyePoint" : "") + ") {\n"
                "    vec3 rgb = " + color + ";\n" +
                std::string(shadedSlot ? "    if (sigma" + v + " > 0.0) rgb = shade" + v + "(coordinate, rgb, eyePoint);\n" : "") +
                "    return rgb;\n}\n"
                "void accumulate" + v + "(vec3 coordinate, " + std::string(shadedSlot ? "vec3 eyePoint, " : "") +
                "inout float extinction, inout vec3 emission) {\n"
                "    sample" + v + "(coordinate);\n"
                "    extinction += sigma" + v + ";\n"
                "    emission += sigma" + v + " * color" + v + "(coordinate" + std::string(shadedSlot ? ", eyePoint" : "") + ");\n}\n";
        // The shading's eye point: the slice's interpolated position, or the polygon fragment's.
        std::string coordinate = "textureCoordinate[" + v + "]", sliceEye = shadedSlot ? ", eyePosition" : "";
        sampleCalls += " sample" + v + "(" + coordinate + ");";
        extinctionSum += (i ? " + sigma" : "sigma") + v;
        colorSum += (i ? " + sigma" : "sigma") + v + " * color" + v + "(" + coordinate + sliceEye + ")";
        calls += " accumulate" + v + "((textureFromEye[" + v + "] * vec4(point, 1.0)).xyz, " +
                 std::string(shadedSlot ? "point, " : "") + "extinction, emission);";
    }
    if (forSlices) {
        // One volume: its emission over its extinction is its colour.
        if (pointCounts.empty()) sampleCalls = "", extinctionSum = "0.0", colorSum = "vec3(0.0)";
        else if (pointCounts.size() == 1)
            colorSum = std::string("color0(textureCoordinate[0]") + (!shaded.empty() && shaded[0] ? ", eyePosition)" : ")");
        else colorSum = "(" + colorSum + ") / extinction";
        text += "#define SAMPLE_VOLUMES" + sampleCalls + "\n#define VOLUME_EXTINCTION (" + extinctionSum +
                ")\n#define VOLUME_COLOR (" + colorSum + ")\n";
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
