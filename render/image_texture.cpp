#include "render/image_texture.h"

#include "render/gl_functions.h"

namespace dovetail {

ImageTexture::~ImageTexture() {
    if (name_) gl::DeleteTextures(1, &name_);
}

void ImageTexture::upload(const Image& image) {
    if (!name_) gl::GenTextures(1, &name_);
    gl::BindTexture(GL_TEXTURE_2D, name_);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl::TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gl::PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl::TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA, GL_FLOAT, image.pixels.data());
    gl::BindTexture(GL_TEXTURE_2D, 0);
    width_ = image.width;
    height_ = image.height;
}

}  // namespace dovetail
