#include "render/sample_positions.h"

#include <stdexcept>
#include <string>

#include "render/gl_functions.h"

namespace dovetail {

glm::dvec2 fromGlSamplePosition(const glm::dvec2& glPosition) {
    // A pixel's GL row grows upwards and an Image's row downwards (the read-back
    // flips the rows), so the offset from the bottom edge becomes 1 minus the
    // offset from the top edge; x is the same in both.
    return {glPosition.x, 1.0 - glPosition.y};
}

SamplePattern querySamplePattern(int samples) {
    SamplePattern pattern;
    if (samples <= 1) return pattern;
    GLint drawBinding = 0, readBinding = 0, renderbufferBinding = 0;
    gl::GetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawBinding);
    gl::GetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readBinding);
    gl::GetIntegerv(GL_RENDERBUFFER_BINDING, &renderbufferBinding);

    GLuint buffers[2] = {0, 0}, framebuffer = 0;
    gl::GenRenderbuffers(2, buffers);
    const GLenum formats[2] = {GL_RGBA32F, GL_DEPTH_COMPONENT32F};
    for (int i = 0; i < 2; ++i) {
        gl::BindRenderbuffer(GL_RENDERBUFFER, buffers[i]);
        gl::RenderbufferStorageMultisample(GL_RENDERBUFFER, samples, formats[i], 1, 1);
    }
    gl::GenFramebuffers(1, &framebuffer);
    gl::BindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, buffers[0]);
    gl::FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, buffers[1]);
    bool complete = gl::CheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    GLint count = 0;
    if (complete) gl::GetIntegerv(GL_SAMPLES, &count);
    std::vector<glm::dvec2> positions;
    for (GLint i = 0; i < count; ++i) {
        GLfloat position[2] = {0.5f, 0.5f};
        gl::GetMultisamplefv(GL_SAMPLE_POSITION, static_cast<GLuint>(i), position);
        positions.push_back(fromGlSamplePosition({position[0], position[1]}));
    }

    gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawBinding));
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readBinding));
    gl::BindRenderbuffer(GL_RENDERBUFFER, static_cast<GLuint>(renderbufferBinding));
    gl::DeleteFramebuffers(1, &framebuffer);
    gl::DeleteRenderbuffers(2, buffers);
    if (!complete || count < 1)
        throw std::runtime_error("this GL context gives no float render target with " + std::to_string(samples) +
                                 " samples");
    pattern.count = count;
    pattern.positions = positions;
    return pattern;
}

}  // namespace dovetail
