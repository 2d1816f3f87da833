#include "render/window_present.h"

#include <utility>

#include "render/gl_functions.h"
#include "render/slab_renderer.h"

namespace dovetail {

void clearWindow(int windowWidth, int windowHeight, const glm::vec3& color) {
    gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl::Viewport(0, 0, windowWidth, windowHeight);
    gl::ClearColor(color.r, color.g, color.b, 1.0f);
    gl::Clear(GL_COLOR_BUFFER_BIT);
}

void presentFrame(const SlabRenderer& renderer, int frameWidth, int frameHeight, const WindowViewport& viewport,
                  int windowHeight) {
    if (frameWidth <= 0 || frameHeight <= 0 || viewport.width <= 0 || viewport.height <= 0) return;
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, renderer.resolvedFramebuffer());
    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    // GL counts rows from the bottom; the frame's row 0 (the top) is GL row frameHeight - 1.
    const int bottom = windowHeight - (viewport.y + viewport.height);
    const bool sameSize = frameWidth == viewport.width && frameHeight == viewport.height;
    gl::BlitFramebuffer(0, 0, frameWidth, frameHeight, viewport.x, bottom, viewport.x + viewport.width,
                        bottom + viewport.height, GL_COLOR_BUFFER_BIT, sameSize ? GL_NEAREST : GL_LINEAR);
    gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
}

void bindWindowForDrawing() { gl::BindFramebuffer(GL_FRAMEBUFFER, 0); }

Image readWindow(int windowWidth, int windowHeight) {
    Image image(windowWidth, windowHeight);
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl::ReadBuffer(GL_BACK);
    gl::PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl::ReadPixels(0, 0, windowWidth, windowHeight, GL_RGBA, GL_FLOAT, image.pixels.data());
    for (int y = 0; y < windowHeight / 2; ++y)
        for (int x = 0; x < windowWidth; ++x) std::swap(image.at(x, y), image.at(x, windowHeight - 1 - y));
    return image;
}

}  // namespace dovetail
