#pragma once
#include <memory>

#include "render/gl_context.h"

namespace dovetail {
// Offscreen software rendering (Mesa llvmpipe); needs no display and no GPU.
std::unique_ptr<GLContext> createOSMesaContext();
}  // namespace dovetail
