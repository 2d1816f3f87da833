#pragma once
// The accumulation target: RGBA 32-bit float colour (never 8-bit: a thousand
// faint slices must not band) with 32-bit float depth and, when asked, 8-bit
// stencil (early termination's mask, saturation_mask.h: with 64-bit
// depth-stencil texels always, the bench frame took 6% more CPU time, one run), multisampled when asked, so volume
// samples composite into polygon edges per sample; resolved at the end. The
// colour is a texture so that a pass can read the accumulated opacity.
#include "render/gl_functions.h"
#include "scene/image.h"

namespace dovetail {

class RenderTarget {
public:
    RenderTarget() = default;
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    // Reallocates only when the size, sample count or stencil changes.
    void resize(int width, int height, int samples, bool stencil);
    void bindForDrawing() const;
    // Averages the samples into the single-sample target.
    void resolve() const;
    void readResolved(Image& image) const;
    GLuint resolvedFramebuffer() const { return resolvedFramebuffer_; }
    int width() const { return width_; }
    int height() const { return height_; }
    int samples() const { return samples_ > 1 ? samples_ : 1; }
    // The colour being accumulated: GL_TEXTURE_2D, or GL_TEXTURE_2D_MULTISAMPLE with MSAA.
    GLuint colorTexture() const { return colorTexture_; }

private:
    void release();
    int width_ = 0, height_ = 0, samples_ = 0;
    bool stencil_ = false;
    GLuint drawFramebuffer_ = 0, colorTexture_ = 0, depthBuffer_ = 0;
    GLuint resolvedFramebuffer_ = 0, resolvedColor_ = 0;
};

}  // namespace dovetail
