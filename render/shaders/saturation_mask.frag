#version 450 core
// Early termination's mask (saturation_mask.h): kept, so the stencil marks
// the pixel, only where every sample's accumulated opacity has reached
// `saturation`. SAMPLES comes from saturation_mask.cpp (1: no MSAA).
#if SAMPLES > 1
uniform sampler2DMS accumulated;
#else
uniform sampler2D accumulated;
#endif
uniform float saturation;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    for (int s = 0; s < SAMPLES; ++s)
        if (texelFetch(accumulated, pixel, s).a < saturation) discard;
}
