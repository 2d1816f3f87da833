#pragma once
// The frame composites front to back (the under operator), starting from
// transparent black: the background goes last, under everything, over the
// whole frame (also the pixels early termination stopped, which keeps their
// error below the bound of saturation_mask.h). It leaves alpha 1 everywhere.
#include <glm/glm.hpp>

#include "render/gl_functions.h"
#include "render/shader_program.h"

namespace dovetail {

class BackgroundPass {
public:
    BackgroundPass();
    ~BackgroundPass();
    BackgroundPass(const BackgroundPass&) = delete;
    BackgroundPass& operator=(const BackgroundPass&) = delete;

    // Composites `color` under the bound target's colour. Blending must be
    // the under operator; the depth and stencil tests and the clip distances
    // are off during the pass and as they were after it.
    void composite(const glm::vec3& color);

private:
    ShaderProgram program_;
    GLint color_ = -1;
    GLuint emptyArray_ = 0;
};

}  // namespace dovetail
