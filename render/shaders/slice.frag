#version 450 core
// One slice through every volume. Extinctions add; emission mixes in
// proportion to extinction; the sample's opacity is corrected for the length
// of the ray between two slice planes at this pixel.
// VOLUME_COUNT, POINT_COUNT (the most transfer points of any volume), the
// functions accumulate<i> and ACCUMULATE_VOLUMES come from slice_shader.cpp.
centroid in vec3 eyePosition;
uniform float sliceSpacing;
uniform bool orthographic;

out vec4 fragmentColor;

void main() {
    float extinction = 0.0;
    vec3 emission = vec3(0.0);
    // Generated for the scene (slice_shader.cpp): one accumulate<i> per volume,
    // unrolled, so every uniform index is a constant.
    ACCUMULATE_VOLUMES
    if (extinction <= 0.0) discard;
    float rayLength = orthographic ? sliceSpacing
                                   : sliceSpacing / dot(normalize(eyePosition), vec3(0.0, 0.0, -1.0));
    float x = extinction * rayLength;
    // 1 - exp(-x) loses digits for faint media; its series does not.
    float alpha = x < 1e-3 ? x * (1.0 - 0.5 * x * (1.0 - x / 3.0)) : 1.0 - exp(-x);
    fragmentColor = vec4(emission / extinction * alpha, alpha);
}
