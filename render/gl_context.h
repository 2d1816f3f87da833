#pragma once
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dovetail {

// One OpenGL 4.5 core context. Dovetail renders into its own framebuffers, so a
// context needs no default framebuffer of any size; a window shows the result.
class GLContext {
public:
    virtual ~GLContext() = default;
    virtual void makeCurrent() = 0;
    virtual bool headless() const = 0;
    // The backend's name as --backend spells it.
    virtual std::string backendName() const = 0;
    std::string rendererName() const;  // GL_RENDERER of the current context
    // The address of a GL function for this context's backend.
    virtual void* procAddress(const char* name) const = 0;
};

class BackendError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// "auto", "osmesa", "egl" or "glfw"; "auto" tries osmesa, then egl.
std::vector<std::string> backendNames();
// Makes the context current and loads the GL functions. Throws BackendError,
// listing the valid names for an unknown one.
std::unique_ptr<GLContext> createContext(const std::string& backend);

}  // namespace dovetail

namespace dovetail {
class GLContext;
// Loads the GL functions through the backend of `context`, which must be current.
void loadFunctionsFor(const GLContext& context);
}  // namespace dovetail
