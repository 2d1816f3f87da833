#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

// Linear RGBA, 32-bit float per channel, row 0 at the top.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<glm::vec4> pixels;

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(static_cast<size_t>(w) * h, glm::vec4(0)) {}
    glm::vec4& at(int x, int y) { return pixels[static_cast<size_t>(y) * width + x]; }
    const glm::vec4& at(int x, int y) const { return pixels[static_cast<size_t>(y) * width + x]; }
};

}  // namespace dovetail
