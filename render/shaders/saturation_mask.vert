#version 450 core
// The slice just drawn (eye coordinates), covering the pixels the next slices
// most need marked; pixels outside it are only marked later, never wrongly.
layout(location = 0) in vec3 position;
uniform mat4 projection;
void main() { gl_Position = projection * vec4(position, 1.0); }
