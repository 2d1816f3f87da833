#include "render/saturation_mask.h"

#include <algorithm>
#include <cstring>
#include <string>

#include "shaders/saturation_mask.vert.h"
#include "shaders/saturation_mask.frag.h"

namespace dovetail {

SaturationMask::SaturationMask() {
    GLint count = 0;
    gl::GetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i)
        if (std::strcmp(reinterpret_cast<const char*>(gl::GetStringi(GL_EXTENSIONS, static_cast<GLuint>(i))),
                        "GL_EXT_shader_framebuffer_fetch") == 0)
            framebufferFetch_ = true;
}

int SaturationMask::sliceInterval(int sliceCount) {
    return std::max(kSlicesBetweenPasses, (sliceCount + kMostPasses - 1) / kMostPasses);
}

void SaturationMask::begin(bool enabled) {
    enabled_ = enabled;
    passes_ = 0;
    gl::StencilMask(0);
    gl::StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    if (enabled) {
        gl::Enable(GL_STENCIL_TEST);
        testLiveAfter(0);
    } else {
        gl::Disable(GL_STENCIL_TEST);
    }
}

void SaturationMask::testLiveAfter(int passes) { gl::StencilFunc(GL_LESS, passes, 0xFF); }

void SaturationMask::mark(const RenderTarget& target, const glm::mat4& projection, int first, int count) {
    if (!enabled_ || full() || count == 0) return;
    if (programSamples_ != target.samples()) {
        program_ = ShaderProgram(k_saturation_mask_vert, k_saturation_mask_frag,
                                 "#define SAMPLES " + std::to_string(target.samples()) + "\n" +
                                     (framebufferFetch_ ? "#define FRAMEBUFFER_FETCH\n" : ""));
        programSamples_ = target.samples();
        accumulated_ = program_.location("accumulated");
        saturation_ = program_.location("saturation");
        projection_ = program_.location("projection");
    }
    const GLenum textureTarget = target.samples() > 1 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    GLint unit = 0, previous = 0;
    if (!framebufferFetch_) {
        // The colour drawn so far, readable by the pass (it writes no colour),
        // on the last unit, above the volumes' and tables'; what was bound there is put back.
        gl::TextureBarrier();
        GLint units = 0;
        gl::GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
        unit = units - 1;
        gl::ActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(unit));
        gl::GetIntegerv(target.samples() > 1 ? GL_TEXTURE_BINDING_2D_MULTISAMPLE : GL_TEXTURE_BINDING_2D, &previous);
        gl::BindTexture(textureTarget, target.colorTexture());
    }
    program_.use();
    if (!framebufferFetch_) setUniform(accumulated_, static_cast<int>(unit));
    setUniform(saturation_, static_cast<float>(1.0 - kRemainingTransmittance));
    setUniform(projection_, projection);
    gl::ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    // The depth test stays on: a pixel whose opaque surface is nearer than
    // the next slice is left live (saturation_mask.h).
    gl::Disable(GL_CLIP_DISTANCE0);
    gl::Disable(GL_CLIP_DISTANCE1);
    ++passes_;
    // Only live pixels take the new pass's number.
    gl::StencilFunc(GL_LESS, passes_, 0xFF);
    gl::StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    gl::StencilMask(0xFF);
    gl::DrawArrays(GL_TRIANGLES, first, count);

    gl::StencilMask(0);
    gl::StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    testLiveAfter(passes_);
    gl::Enable(GL_CLIP_DISTANCE0);
    gl::Enable(GL_CLIP_DISTANCE1);
    gl::ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (!framebufferFetch_) {
        gl::BindTexture(textureTarget, static_cast<GLuint>(previous));
        gl::ActiveTexture(GL_TEXTURE0);
    }
}

}  // namespace dovetail
