#pragma once
#include <memory>

#include "render/gl_context.h"

namespace dovetail {
// Offscreen through EGL, for GPU servers without a display: the first EGL
// device, else the default display; surfaceless.
std::unique_ptr<GLContext> createEGLContext();
}  // namespace dovetail
