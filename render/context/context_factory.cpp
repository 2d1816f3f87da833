// The only file that knows every backend.
#include "render/context/egl_context.h"
#include "render/context/glfw_context.h"
#include "render/context/osmesa_context.h"
#include "render/gl_functions.h"

namespace dovetail {
namespace {

// loadFunctions takes a plain function; this names the context it asks.
const GLContext* loadingContext = nullptr;
void* procAddressOfLoadingContext(const char* name) { return loadingContext->procAddress(name); }

std::unique_ptr<GLContext> createNamed(const std::string& backend) {
    if (backend == "osmesa") return createOSMesaContext();
    if (backend == "egl") return createEGLContext();
    return std::make_unique<GlfwWindowContext>(64, 64, "Dovetail", false);
}

}  // namespace

std::vector<std::string> backendNames() { return {"auto", "osmesa", "egl", "glfw"}; }

std::string GLContext::rendererName() const {
    const GLubyte* name = gl::GetString ? gl::GetString(GL_RENDERER) : nullptr;
    return name ? reinterpret_cast<const char*>(name) : "unknown";
}

void loadFunctionsFor(const GLContext& context) {
    loadingContext = &context;
    const char* missing = gl::loadFunctions(procAddressOfLoadingContext);
    loadingContext = nullptr;
    if (*missing)
        throw BackendError(context.backendName() + ": OpenGL function " + missing + " is missing");
}

std::unique_ptr<GLContext> createContext(const std::string& backend) {
    std::vector<std::string> tries;
    if (backend == "auto") tries = {"osmesa", "egl"};
    else if (backend == "osmesa" || backend == "egl" || backend == "glfw") tries = {backend};
    else throw BackendError("unknown backend '" + backend + "' (valid: auto, osmesa, egl, glfw)");
    std::string failures;
    for (const std::string& name : tries) {
        try {
            std::unique_ptr<GLContext> context = createNamed(name);
            loadFunctionsFor(*context);
            return context;
        } catch (const BackendError& error) {
            failures += std::string(failures.empty() ? "" : "; ") + error.what();
        }
    }
    throw BackendError(failures);
}

}  // namespace dovetail
