#pragma once
// Every key press and mouse button event, as GLFW delivers it, kept for the
// next frame. Dear ImGui 1.86 reads only the state at each frame, so a press
// and release that arrive together (a quick tap, or any input during a frame
// that takes seconds at full quality) would be lost: shortcuts, handle and
// camera presses read this queue instead.
#include <vector>

#include <glm/glm.hpp>

struct GLFWwindow;

namespace dovetail {

struct KeyPress {
    int key;   // GLFW_KEY_*
    int mods;  // GLFW_MOD_*
    bool repeat;
};

struct MouseButtonEvent {
    int button;  // GLFW_MOUSE_BUTTON_*
    bool pressed;
    glm::dvec2 position;  // window coordinates (ImGui's units)
    int mods;
    double seconds;       // glfwGetTime when GLFW delivered it
};

struct FrameInput {
    std::vector<KeyPress> keys;
    std::vector<MouseButtonEvent> buttons;
    // A press of `key` with exactly the Ctrl and Shift of `mods` (others ignored).
    bool pressed(int key, int mods = 0, bool acceptRepeat = false) const;
    // How many times (auto-repeat included), for keys that step.
    int presses(int key, int mods = 0) const;
};

class InputQueue {
public:
    // Before ImGui_ImplGlfw_InitForOpenGL, which calls these callbacks from its own.
    void install(GLFWwindow* window);
    FrameInput take();

private:
    static void key(GLFWwindow* window, int key, int scancode, int action, int mods);
    static void mouseButton(GLFWwindow* window, int button, int action, int mods);
    FrameInput pending_;
};

}  // namespace dovetail
