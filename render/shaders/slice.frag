#version 450 core
// One slice through every volume. Extinctions add; emission mixes in
// proportion to extinction; the sample's opacity is corrected for the length
// of the ray between two slice planes at this pixel.
// VOLUME_COUNT, POINT_COUNT (the most transfer points of any volume) and the
// per-volume code come from slice_shader.cpp: SAMPLE_VOLUMES, VOLUME_EXTINCTION
// and VOLUME_COLOR (emission over extinction), or, pre-integrated,
// ACCUMULATE_VOLUMES.
centroid in vec3 eyePosition;
uniform float sliceSpacing;
uniform bool orthographic;

out vec4 fragmentColor;

void main() {
#ifdef SAMPLE_VOLUMES
    // Generated for the scene: unrolled per volume, so every uniform index is
    // a constant. (llvmpipe runs the whole shader on every lane even when all
    // have discarded, measured: a discard saves no work, only the blend.)
    SAMPLE_VOLUMES
    float extinction = VOLUME_EXTINCTION;
    if (extinction <= 0.0) discard;
    vec3 color = VOLUME_COLOR;
#else
    float extinction = 0.0;
    vec3 emission = vec3(0.0);
    ACCUMULATE_VOLUMES
    if (extinction <= 0.0) discard;
    vec3 color = emission / extinction;
#endif
    // sliceSpacing / cos(angle to the view axis), as |p| / -p.z: no normalize.
    float rayLength = orthographic ? sliceSpacing : sliceSpacing * (length(eyePosition) / -eyePosition.z);
    float x = extinction * rayLength;
    // 1 - exp(-x) loses digits for faint media; its series does not.
    float alpha = x < 1e-3 ? x * (1.0 - 0.5 * x * (1.0 - x / 3.0)) : 1.0 - exp(-x);
    fragmentColor = vec4(color * alpha, alpha);
}
