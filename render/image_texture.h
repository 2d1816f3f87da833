#pragma once
// An image (CPU-made: a slice view) in a GL texture the panels draw
// (ImGui's OpenGL backend takes the texture's name as its ImTextureID), so
// the viewer (ui/) shows it without a GL call of its own.
#include <cstdint>

#include "scene/image.h"

namespace dovetail {

class ImageTexture {
public:
    ImageTexture() = default;
    ImageTexture(const ImageTexture&) = delete;
    ImageTexture& operator=(const ImageTexture&) = delete;
    // Needs the context the texture was made in to be current.
    ~ImageTexture();

    // Replaces the texture's contents with `image` (row 0 at the top, as
    // ImGui's texture coordinates count), drawn with nearest filtering so
    // each resampled pixel stays one window pixel.
    void upload(const Image& image);
    // For ImGui::Image and ImDrawList::AddImage; 0 before the first upload.
    uintptr_t id() const { return name_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    unsigned name_ = 0;
    int width_ = 0, height_ = 0;
};

}  // namespace dovetail
