#version 450 core
// Early termination's mask (saturation_mask.h): kept, so the stencil marks
// the sample, only where the accumulated opacity has reached `saturation`.
// With GL_EXT_shader_framebuffer_fetch (llvmpipe) the pass reads the colour
// being drawn in place, per sample, in the rasteriser's own order; without it
// it reads the colour texture after a texture barrier (which flushes
// llvmpipe's rasteriser, measured: docs/performance.md) and keeps a pixel
// only when every sample has. SAMPLES comes from saturation_mask.cpp.
#ifdef FRAMEBUFFER_FETCH
#extension GL_EXT_shader_framebuffer_fetch : require
#endif
uniform float saturation;
#ifdef FRAMEBUFFER_FETCH
inout vec4 accumulatedColor;

void main() {
    if (accumulatedColor.a < saturation) discard;
}
#else
#if SAMPLES > 1
uniform sampler2DMS accumulated;
#else
uniform sampler2D accumulated;
#endif

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    for (int s = 0; s < SAMPLES; ++s)
        if (texelFetch(accumulated, pixel, s).a < saturation) discard;
}
#endif
