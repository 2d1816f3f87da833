#include "render/preintegration_shader.h"

namespace dovetail {

std::string preintegratedMediumCode(int volumeCount, bool forSlices) {
    std::string text = R"glsl(
uniform sampler2D preintegrationTable[VOLUME_COUNT];
uniform vec2 tableFromValue[VOLUME_COUNT];  // table coordinate = texture value * x + y
// The point on p's ray `offset` deeper (eye depth is -z).
vec3 shareEnd(vec3 p, float offset, bool orthographicView) {
    return orthographicView ? vec3(p.xy, p.z - offset) : p * ((-p.z + offset) / -p.z);
}
// Bilinear between the nodes at the texel centres, with float weights (the
// filter's own weights may be coarser), as PreintegrationTable::lookup.
vec4 tableLookup(sampler2D table, vec2 coordinate) {
    int size = textureSize(table, 0).x;
    vec2 node = clamp(coordinate * float(size) - 0.5, vec2(0.0), vec2(float(size - 1)));
    ivec2 base = min(ivec2(node), ivec2(size - 2));
    vec2 f = node - vec2(base);
    vec4 front = mix(texelFetch(table, base, 0), texelFetch(table, base + ivec2(1, 0), 0), f.x);
    vec4 back = mix(texelFetch(table, base + ivec2(0, 1), 0), texelFetch(table, base + ivec2(1, 1), 0), f.x);
    return mix(front, back, f.y);
}
)glsl";
    // Polygons declare it already; slices take the share's ends from it.
    if (forSlices) text += "uniform mat4 textureFromEye[VOLUME_COUNT];\n";
    std::string calls;
    for (int i = 0; i < volumeCount; ++i) {
        std::string v = std::to_string(i);
        text += "void accumulateShare" + v + "(vec3 centre, vec3 front, vec3 back, inout float extinction, inout vec3 emission) {\n"
                "    float inside = float(all(greaterThanEqual(centre, vec3(0.0))) && all(lessThanEqual(centre, vec3(1.0))));\n"
                "    vec2 ends = vec2(textureLod(voxels[" + v + "], front, 0.0).r, textureLod(voxels[" + v + "], back, 0.0).r)\n"
                "                * tableFromValue[" + v + "].x + tableFromValue[" + v + "].y;\n"
                "    float middle = textureLod(voxels[" + v + "], 0.5 * (front + back), 0.0).r * tableFromValue[" + v + "].x\n"
                "                   + tableFromValue[" + v + "].y;\n"
                "    vec4 mean = 0.5 * (tableLookup(preintegrationTable[" + v + "], vec2(ends.x, middle)) +\n"
                "                       tableLookup(preintegrationTable[" + v + "], vec2(middle, ends.y)));\n"
                "    float scale = inside * extinctionScale[" + v + "];\n"
                "    extinction += scale * mean.a;\n"
                "    emission += scale * mean.rgb;\n}\n";
        std::string m = "textureFromEye[" + v + "]";
        if (forSlices)
            calls += " accumulateShare" + v + "(textureCoordinate[" + v + "], (" + m + " * vec4(shareFront_, 1.0)).xyz, (" +
                     m + " * vec4(shareBack_, 1.0)).xyz, extinction, emission);";
        else
            calls += " accumulateShare" + v + "((" + m + " * vec4(centre, 1.0)).xyz, (" + m + " * vec4(near, 1.0)).xyz, (" +
                     m + " * vec4(far, 1.0)).xyz, extinction, emission);";
    }
    if (forSlices) {
        text += "#define ACCUMULATE_VOLUMES vec3 shareFront_ = shareEnd(eyePosition, -0.5 * sliceSpacing, orthographic),"
                " shareBack_ = shareEnd(eyePosition, 0.5 * sliceSpacing, orthographic);" + calls + "\n";
    } else {
        text += "#define PREINTEGRATED 1\n#define HAS_VOLUMES " + std::to_string(volumeCount > 0 ? 1 : 0) + "\n"
                "void mediumBetween(vec3 centre, vec3 near, vec3 far, out float extinction, out vec3 emission) {\n"
                "    extinction = 0.0;\n    emission = vec3(0.0);\n   " + calls + "\n}\n";
    }
    return text;
}

}  // namespace dovetail
