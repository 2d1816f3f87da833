#pragma once
// The one place that puts a rendered frame on the window: the viewer (ui/)
// makes no GL call of its own. Works on the current context's default
// framebuffer (a GLFW window's back buffer).
#include <glm/glm.hpp>

#include "scene/image.h"

namespace dovetail {

class SlabRenderer;

// A rectangle of the window's framebuffer in pixels, top-left origin (as ImGui
// and the image rows count), so the caller never flips y.
struct WindowViewport {
    int x = 0, y = 0, width = 0, height = 0;
};

// Clears the whole back buffer of a `windowWidth` x `windowHeight` window.
void clearWindow(int windowWidth, int windowHeight, const glm::vec3& color);

// Copies the renderer's last frame (resolved, linear RGB) into `viewport` of
// the window, scaled with bilinear filtering when the sizes differ (a frame
// rendered at lower resolution while the user drags); exactly, pixel for
// pixel, when they are equal.
void presentFrame(const SlabRenderer& renderer, int frameWidth, int frameHeight, const WindowViewport& viewport,
                  int windowHeight);

// Leaves the default framebuffer bound for drawing (the ImGui backend draws next).
void bindWindowForDrawing();

// The back buffer as it is now (after the panels are drawn), row 0 at the top.
Image readWindow(int windowWidth, int windowHeight);

}  // namespace dovetail
