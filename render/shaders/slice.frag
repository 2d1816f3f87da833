#version 450 core
// One slice through every volume. Extinctions add; emission mixes in
// proportion to extinction; the sample's opacity is corrected for the length
// of the ray between two slice planes at this pixel.
// VOLUME_COUNT is defined when the program is built for a scene.
in vec3 eyePosition;

uniform sampler3D voxels[VOLUME_COUNT];
uniform sampler1D transfer[VOLUME_COUNT];
uniform mat4 textureFromEye[VOLUME_COUNT];
uniform vec2 transferMapping[VOLUME_COUNT];  // scalar * x + y = texture coordinate
uniform float sliceSpacing;
uniform bool orthographic;

out vec4 fragmentColor;

void main() {
    float extinction = 0.0;
    vec3 emission = vec3(0.0);
    for (int i = 0; i < VOLUME_COUNT; ++i) {
        vec3 coordinate = (textureFromEye[i] * vec4(eyePosition, 1.0)).xyz;
        if (any(lessThan(coordinate, vec3(0.0))) || any(greaterThan(coordinate, vec3(1.0)))) continue;
        float scalar = texture(voxels[i], coordinate).r;
        vec4 entry = texture(transfer[i], scalar * transferMapping[i].x + transferMapping[i].y);
        extinction += entry.a;
        emission += entry.a * entry.rgb;
    }
    if (extinction <= 0.0) discard;
    float rayLength = orthographic ? sliceSpacing
                                   : sliceSpacing / dot(normalize(eyePosition), vec3(0.0, 0.0, -1.0));
    float x = extinction * rayLength;
    // 1 - exp(-x) loses digits for faint media; its series does not.
    float alpha = x < 1e-3 ? x * (1.0 - 0.5 * x * (1.0 - x / 3.0)) : 1.0 - exp(-x);
    fragmentColor = vec4(emission / extinction * alpha, alpha);
}
