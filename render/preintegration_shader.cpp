#include "render/preintegration_shader.h"

namespace dovetail {

std::string preintegratedMediumCode(int volumeCount, bool forSlices) {
    std::string text = R"glsl(
uniform sampler2D preintegrationTable[VOLUME_COUNT];
uniform vec2 tableFromValue[VOLUME_COUNT];  // table coordinate = texture value * x + y
uniform int preintegrationSubsteps;         // ramps per piece of ray (render.preintegration_substeps)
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
float insideVolume(vec3 coordinate) {
    return float(all(greaterThanEqual(coordinate, vec3(0.0))) && all(lessThanEqual(coordinate, vec3(1.0))));
}
// 1 - exp(-x) as slice.frag takes it, keeping the digits of faint media.
float opacityOfDepth(float x) { return x < 1e-3 ? x * (1.0 - 0.5 * x * (1.0 - x / 3.0)) : 1.0 - exp(-x); }
)glsl";
    if (forSlices) text += "uniform mat4 textureFromEye[VOLUME_COUNT];\n";  // polygons declare it already
    // Per volume: the piece's ends in its texture and the scalar at the near
    // end as a table coordinate; per ramp, whether its middle is inside the
    // volume (so a piece across the box's face takes the part inside, to
    // within half a ramp).
    std::string setUp, step;
    for (int i = 0; i < volumeCount; ++i) {
        std::string v = std::to_string(i), m = "textureFromEye[" + v + "]";
        auto scalarAt = [&](const std::string& coordinate) {
            return "(textureLod(voxels[" + v + "], " + coordinate + ", 0.0).r * tableFromValue[" + v + "].x + tableFromValue[" +
                   v + "].y)";
        };
        setUp += "    vec3 near" + v + " = (" + m + " * vec4(near, 1.0)).xyz, far" + v + " = (" + m + " * vec4(far, 1.0)).xyz;\n"
                 "    float previous" + v + " = " + scalarAt("near" + v) + ";\n";
        step += "        float next" + v + " = " + scalarAt("mix(near" + v + ", far" + v + ", f)") + ";\n"
                "        float present" + v + " = insideVolume(mix(near" + v + ", far" + v + ", middle)) * extinctionScale[" + v +
                "];\n"
                "        vec4 mean" + v + " = tableLookup(preintegrationTable[" + v + "], vec2(previous" + v + ", next" + v + "));\n"
                "        extinction += present" + v + " * mean" + v + ".a;\n"
                "        emission += present" + v + " * mean" + v + ".rgb;\n"
                "        previous" + v + " = next" + v + ";\n";
    }
    // The piece from eye point `near` to `far`, of length `pieceLength`, cut
    // into preintegrationSubsteps equal ramps; each ramp's medium is the sum
    // of the volumes' table means, and the ramps are composited front to back.
    // Returned as the homogeneous medium of that length that composites the
    // same (the total optical depth, and the emission giving the same
    // premultiplied colour), so the callers' Beer-Lambert step is unchanged.
    text += "void compositePiece(vec3 near, vec3 far, float pieceLength, inout float mediumExtinction,\n"
            "                    inout vec3 mediumEmission) {\n" +
            setUp +
            "    float stepLength = pieceLength / float(preintegrationSubsteps);\n"
            "    float depth = 0.0, transmittance = 1.0;\n"
            "    vec3 color = vec3(0.0);\n"
            "    for (int j = 1; j <= preintegrationSubsteps; ++j) {\n"
            "        float f = float(j) / float(preintegrationSubsteps), middle = (float(j) - 0.5) / float(preintegrationSubsteps);\n"
            "        float extinction = 0.0;\n"
            "        vec3 emission = vec3(0.0);\n" +
            step +
            "        if (extinction > 0.0) {\n"
            "            float alpha = opacityOfDepth(extinction * stepLength);\n"
            "            color += transmittance * alpha / extinction * emission;\n"
            "            transmittance *= 1.0 - alpha;\n"
            "            depth += extinction * stepLength;\n"
            "        }\n"
            "    }\n"
            "    if (!(depth > 0.0) || !(pieceLength > 0.0)) return;\n"
            "    float extinction = depth / pieceLength;\n"
            "    mediumExtinction += extinction;\n"
            "    mediumEmission += color * (extinction / opacityOfDepth(depth));\n"
            "}\n";
    if (forSlices) {
        // The slice's share: half a slab either side of its plane, along the
        // ray of the length slice.frag composites.
        text += "#define ACCUMULATE_VOLUMES compositePiece(shareEnd(eyePosition, -0.5 * sliceSpacing, orthographic),"
                " shareEnd(eyePosition, 0.5 * sliceSpacing, orthographic), orthographic ? sliceSpacing"
                " : sliceSpacing / dot(normalize(eyePosition), vec3(0.0, 0.0, -1.0)), extinction, emission);\n";
    } else {
        text += "#define PREINTEGRATED 1\n#define HAS_VOLUMES " + std::to_string(volumeCount > 0 ? 1 : 0) + "\n"
                "void mediumBetween(vec3 near, vec3 far, out float extinction, out vec3 emission) {\n"
                "    extinction = 0.0;\n    emission = vec3(0.0);\n" +
                std::string(volumeCount > 0 ? "    compositePiece(near, far, distance(near, far), extinction, emission);\n" : "") +
                "}\n";
    }
    return text;
}

}  // namespace dovetail
