#version 450 core
// The background, composited under the frame (background_pass.h).
uniform vec4 color;
out vec4 fragmentColor;

void main() { fragmentColor = color; }
