#version 450 core
layout(location = 0) in vec3 position;  // eye coordinates
uniform mat4 projection;
out vec3 eyePosition;
void main() {
    eyePosition = position;
    gl_Position = projection * vec4(position, 1.0);
}
