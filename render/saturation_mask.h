#pragma once
// Early ray termination (Krueger and Westermann 2003) for the front-to-back
// compositing of slab_renderer.cpp: every few slices, a pass marks in the
// stencil the pixels whose every sample has accumulated an opacity of at
// least 1 - kRemainingTransmittance, and every later draw (slices, polygons,
// the opaque colour) tests the stencil first. llvmpipe then skips the shader
// and the blending of every 4x4 block whose samples all fail (measured:
// docs/performance.md), where a depth test alone would still shade them.
//
// The error it allows: a pixel is marked only between a bucket and the next
// slice, where what is left to composite, S (the later slices, polygons,
// opaque surfaces and the background), is a whole physical composite: every
// polygon fragment's slab correction refers to the share of a slice on its own
// side of the cut. The exact pixel is C + T S, with T the transmittance
// accumulated so far and S within [0, 1]; the terminated one is C + T bg (the
// background is still composited). So no channel moves by more than
// T <= kRemainingTransmittance = 1/1024, a quarter of an 8-bit step.
// Opaque surfaces are the exception: drawn at the end of the frame, their
// colour is corrected for the slice in front of them (polygon.frag), by up to
// 1 / (transmittance of that slice's share behind the surface), so S is not
// within [0, 1] if that slice was drawn before the cut. The mask is therefore
// drawn at the plane of the next slice, depth-tested against the opaque
// depth: a pixel whose opaque surface lies nearer (in a bucket already drawn)
// is never marked, and loses nothing by it (every later draw there fails the
// depth test anyway). Tested: tests/render/early_termination_placement_test.cpp.
//
// Stencil values: kLive (the clear value) for a pixel still composited;
// mask pass j (from 1) writes j. A draw after j passes is tested with
// GL_LESS against ref j: it passes where j < stencil, the pixels still live
// then. So the frame's stencil says when each pixel stopped, and
// fragment_counts.h can count afterwards what each draw shaded and skipped.
#include "render/gl_functions.h"
#include "render/render_target.h"
#include "render/shader_program.h"

namespace dovetail {

class SaturationMask {
public:
    static constexpr double kRemainingTransmittance = 1.0 / 1024.0;
    static constexpr int kLive = 255;
    static constexpr int kMostPasses = kLive - 1;
    // Slices drawn between two mask passes (measured: docs/performance.md).
    static constexpr int kSlicesBetweenPasses = 4;

    SaturationMask();

    // Slices between passes for a frame of `sliceCount` slices: kSlicesBetweenPasses,
    // or more so that the passes fit the stencil's values.
    static int sliceInterval(int sliceCount);
    // Before a frame's composite (the stencil cleared to kLive): the stencil
    // test on when `enabled`, every pixel live.
    void begin(bool enabled);
    // Marks the saturated pixels of `target` (being drawn into) where the
    // next slice lies in front of the opaque depth: `count` vertices from
    // `first` of the bound vertex array (that slice's polygon, eye
    // coordinates), depth-tested without writing depth. Leaves colour writes
    // and clip distances on, as the frame draws, and its own program in use.
    void mark(const RenderTarget& target, const glm::mat4& projection, int first, int count);
    bool enabled() const { return enabled_; }
    int passes() const { return passes_; }
    bool full() const { return passes_ >= kMostPasses; }
    // The stencil test of a draw made after `passes` mask passes.
    static void testLiveAfter(int passes);

private:
    ShaderProgram program_;
    int programSamples_ = 0;
    GLint accumulated_ = -1, saturation_ = -1, projection_ = -1;
    bool framebufferFetch_ = false;  // GL_EXT_shader_framebuffer_fetch: no texture barrier
    bool enabled_ = false;
    int passes_ = 0;
};

}  // namespace dovetail
