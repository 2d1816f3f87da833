#include "render/background_pass.h"

#include "shaders/background.frag.h"
#include "shaders/fragment_resolve.vert.h"

namespace dovetail {

BackgroundPass::BackgroundPass()
    : program_(k_fragment_resolve_vert, k_background_frag), color_(program_.location("color")) {
    gl::GenVertexArrays(1, &emptyArray_);
}

BackgroundPass::~BackgroundPass() { gl::DeleteVertexArrays(1, &emptyArray_); }

void BackgroundPass::composite(const glm::vec3& color) {
    GLboolean depth = GL_FALSE, stencil = GL_FALSE, clip0 = GL_FALSE, clip1 = GL_FALSE;
    gl::GetBooleanv(GL_DEPTH_TEST, &depth);
    gl::GetBooleanv(GL_STENCIL_TEST, &stencil);
    gl::GetBooleanv(GL_CLIP_DISTANCE0, &clip0);
    gl::GetBooleanv(GL_CLIP_DISTANCE1, &clip1);
    gl::Disable(GL_DEPTH_TEST);
    gl::Disable(GL_STENCIL_TEST);
    gl::Disable(GL_CLIP_DISTANCE0);
    gl::Disable(GL_CLIP_DISTANCE1);
    program_.use();
    gl::Uniform4f(color_, color.r, color.g, color.b, 1.0f);
    gl::BindVertexArray(emptyArray_);
    gl::DrawArrays(GL_TRIANGLES, 0, 3);
    auto restore = [](GLenum capability, GLboolean on) { on ? gl::Enable(capability) : gl::Disable(capability); };
    restore(GL_DEPTH_TEST, depth);
    restore(GL_STENCIL_TEST, stencil);
    restore(GL_CLIP_DISTANCE0, clip0);
    restore(GL_CLIP_DISTANCE1, clip1);
}

}  // namespace dovetail
