#pragma once
#include <memory>
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace dovetail {

// A GLFW window with an OpenGL 4.5 core context. Hidden when used for offscreen
// rendering through --backend glfw; shown by the interactive viewer.
class GlfwWindowContext : public GLContext {
public:
    GlfwWindowContext(int width, int height, const std::string& title, bool visible);
    ~GlfwWindowContext() override;
    void makeCurrent() override;
    bool headless() const override { return false; }
    void* procAddress(const char* name) const override;
    std::string backendName() const override { return "glfw"; }
    GLFWwindow* window() const { return window_; }
    void swapBuffers();

private:
    GLFWwindow* window_ = nullptr;
};

}  // namespace dovetail
