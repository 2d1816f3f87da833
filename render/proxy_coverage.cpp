#include "render/proxy_coverage.h"

namespace dovetail {
namespace {

constexpr const char* kVertex = R"glsl(#version 450 core
layout(location = 0) in vec3 position;  // eye coordinates
uniform mat4 projection;
void main() { gl_Position = projection * vec4(position, 1.0); }
)glsl";

constexpr const char* kFragment = R"glsl(#version 450 core
void main() {}
)glsl";

}  // namespace

ProxyCoverage::ProxyCoverage() : program_(kVertex, kFragment), projection_(program_.location("projection")) {}

void ProxyCoverage::use(const glm::mat4& projection) const {
    program_.use();
    setUniform(projection_, projection);
}

}  // namespace dovetail
