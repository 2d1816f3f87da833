#pragma once
// The samples slice polygons cover, counted without the slice program (an
// empty fragment shader: nothing discarded), for the empty-space figures of
// FrameStats: the bound's slices against the slices drawn.
#include <glm/glm.hpp>

#include "render/shader_program.h"

namespace dovetail {

class ProxyCoverage {
public:
    ProxyCoverage();

    // Makes the program current, with the frame's projection; the caller
    // draws the slice vertices (eye coordinates, attribute 0) with colour
    // writes off under an occupancy query.
    void use(const glm::mat4& projection) const;

private:
    ShaderProgram program_;
    GLint projection_ = -1;
};

}  // namespace dovetail
