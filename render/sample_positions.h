#pragma once
// Where the current GL context puts the samples of a pixel, so that the CPU
// reference traces its rays through the very points the rasteriser covers.
// Contexts differ (llvmpipe's 4x pattern is the mirror image of Direct3D's)
// and may give more samples than asked (llvmpipe gives 4 when 2 are asked).
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

struct SamplePattern {
    int count = 1;  // the samples the context actually gives
    // In [0, 1)^2 from the pixel's top-left corner, y down (an Image's rows).
    std::vector<glm::dvec2> positions{{0.5, 0.5}};
};

// Queries GL_SAMPLE_POSITION on a multisampled framebuffer of `samples`
// samples with the render target's formats (RGBA32F colour, 32-bit float
// depth); 1 or less: one sample at the pixel centre. Needs a current context;
// leaves the framebuffer bindings as they were. Throws std::runtime_error if
// the context cannot give that many samples.
SamplePattern querySamplePattern(int samples);

// GL's sample position (from the bottom-left corner, y up) in the pattern's
// convention (from the top-left corner, y down).
glm::dvec2 fromGlSamplePosition(const glm::dvec2& glPosition);

}  // namespace dovetail
