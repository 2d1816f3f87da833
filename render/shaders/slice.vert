#version 450 core
// VOLUME_COUNT is defined when the program is built for a scene.
layout(location = 0) in vec3 position;  // eye coordinates
uniform mat4 projection;
uniform mat4 textureFromEye[VOLUME_COUNT];
centroid out vec3 eyePosition;
// Affine in position, so interpolating them across the slice is exact.
centroid out vec3 textureCoordinate[VOLUME_COUNT];
void main() {
    eyePosition = position;
    for (int i = 0; i < VOLUME_COUNT; ++i)
        textureCoordinate[i] = (textureFromEye[i] * vec4(position, 1.0)).xyz;
    gl_Position = projection * vec4(position, 1.0);
}
