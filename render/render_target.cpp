#include "render/render_target.h"

#include <stdexcept>

namespace dovetail {

RenderTarget::~RenderTarget() { release(); }

void RenderTarget::release() {
    if (drawFramebuffer_) gl::DeleteFramebuffers(1, &drawFramebuffer_);
    if (resolvedFramebuffer_) gl::DeleteFramebuffers(1, &resolvedFramebuffer_);
    GLuint buffers[] = {depthBuffer_, resolvedColor_};
    for (GLuint b : buffers)
        if (b) gl::DeleteRenderbuffers(1, &b);
    if (colorTexture_) gl::DeleteTextures(1, &colorTexture_);
    drawFramebuffer_ = resolvedFramebuffer_ = colorTexture_ = depthBuffer_ = resolvedColor_ = 0;
}

void RenderTarget::resize(int width, int height, int samples, bool stencil) {
    int sampleCount = samples > 1 ? samples : 0;
    if (width == width_ && height == height_ && sampleCount == samples_ && stencil == stencil_ && drawFramebuffer_)
        return;
    release();
    stencil_ = stencil;
    width_ = width;
    height_ = height;
    samples_ = sampleCount;
    auto storage = [&](GLuint& buffer, GLenum format, int count) {
        gl::GenRenderbuffers(1, &buffer);
        gl::BindRenderbuffer(GL_RENDERBUFFER, buffer);
        gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, count, format, width, height);
    };
    gl::GenTextures(1, &colorTexture_);
    const GLenum colorTarget = sampleCount ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    gl::BindTexture(colorTarget, colorTexture_);
    if (sampleCount) {
        gl::TexImage2DMultisample(colorTarget, sampleCount, GL_RGBA32F, width, height, GL_TRUE);
    } else {
        gl::TexImage2D(colorTarget, 0, GL_RGBA32F, width, height, 0, GL_RGBA, GL_FLOAT, nullptr);
        // One level: complete without mipmaps, so texelFetch reads it.
        gl::TexParameteri(colorTarget, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        gl::TexParameteri(colorTarget, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    }
    gl::BindTexture(colorTarget, 0);
    storage(depthBuffer_, stencil ? GL_DEPTH32F_STENCIL8 : GL_DEPTH_COMPONENT32F, sampleCount);
    gl::GenFramebuffers(1, &drawFramebuffer_);
    gl::BindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
    gl::FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, colorTarget, colorTexture_, 0);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                                GL_RENDERBUFFER, depthBuffer_);
    if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("the float render target is not supported with " +
                                 std::to_string(samples) + " samples");
    storage(resolvedColor_, GL_RGBA32F, 0);
    gl::GenFramebuffers(1, &resolvedFramebuffer_);
    gl::BindFramebuffer(GL_FRAMEBUFFER, resolvedFramebuffer_);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolvedColor_);
    if (gl::CheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("the resolve target is not supported");
}

void RenderTarget::bindForDrawing() const {
    gl::BindFramebuffer(GL_FRAMEBUFFER, drawFramebuffer_);
    gl::Viewport(0, 0, width_, height_);
}

void RenderTarget::resolve() const {
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, drawFramebuffer_);
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolvedFramebuffer_);
    gl::BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void RenderTarget::readResolved(Image& image) const {
    if (image.width != width_ || image.height != height_) image = Image(width_, height_);
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, resolvedFramebuffer_);
    gl::ReadBuffer(GL_COLOR_ATTACHMENT0);
    gl::PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl::ReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, image.pixels.data());
    // GL's row 0 is the bottom; an Image's is the top.
    for (int y = 0; y < height_ / 2; ++y)
        for (int x = 0; x < width_; ++x) std::swap(image.at(x, y), image.at(x, height_ - 1 - y));
}

}  // namespace dovetail
