#include "render/gl_functions.h"

namespace dovetail::gl {

#define DOVETAIL_DEFINE_GL(type, name) type name = nullptr;
DOVETAIL_GL_FUNCTIONS(DOVETAIL_DEFINE_GL)
#undef DOVETAIL_DEFINE_GL

const char* loadFunctions(ProcAddressFunction getProcAddress) {
#define DOVETAIL_LOAD_GL(type, name)                                     \
    name = reinterpret_cast<type>(getProcAddress("gl" #name));           \
    if (!name) return "gl" #name;
    DOVETAIL_GL_FUNCTIONS(DOVETAIL_LOAD_GL)
#undef DOVETAIL_LOAD_GL
    return "";
}

}  // namespace dovetail::gl
