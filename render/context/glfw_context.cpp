#include "render/context/glfw_context.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

namespace dovetail {

GlfwWindowContext::GlfwWindowContext(int width, int height, const std::string& title, bool visible) {
    if (!glfwInit()) throw BackendError("glfw: cannot initialise (is there a display?)");
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
    window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
    if (!window_) {
        glfwTerminate();
        throw BackendError("glfw: cannot create a window with an OpenGL 4.5 core context");
    }
    makeCurrent();
}

GlfwWindowContext::~GlfwWindowContext() {
    glfwDestroyWindow(window_);
    glfwTerminate();
}

void GlfwWindowContext::makeCurrent() { glfwMakeContextCurrent(window_); }

void* GlfwWindowContext::procAddress(const char* name) const {
    return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

void GlfwWindowContext::swapBuffers() { glfwSwapBuffers(window_); }

}  // namespace dovetail
