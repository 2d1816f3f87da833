#include "ui/input_queue.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <utility>

namespace dovetail {
namespace {

constexpr int kCtrlShift = GLFW_MOD_CONTROL | GLFW_MOD_SHIFT;

InputQueue* queueOf(GLFWwindow* window) { return static_cast<InputQueue*>(glfwGetWindowUserPointer(window)); }

}  // namespace

bool FrameInput::pressed(int key, int mods, bool acceptRepeat) const {
    for (const KeyPress& press : keys)
        if (press.key == key && (press.mods & kCtrlShift) == mods && (acceptRepeat || !press.repeat)) return true;
    return false;
}

int FrameInput::presses(int key, int mods) const {
    int count = 0;
    for (const KeyPress& press : keys) count += press.key == key && (press.mods & kCtrlShift) == mods;
    return count;
}

void InputQueue::install(GLFWwindow* window) {
    glfwSetWindowUserPointer(window, this);
    glfwSetKeyCallback(window, &InputQueue::key);
    glfwSetMouseButtonCallback(window, &InputQueue::mouseButton);
}

FrameInput InputQueue::take() { return std::exchange(pending_, FrameInput{}); }

void InputQueue::key(GLFWwindow* window, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT)
        queueOf(window)->pending_.keys.push_back({key, mods, action == GLFW_REPEAT});
}

void InputQueue::mouseButton(GLFWwindow* window, int button, int action, int mods) {
    double x = 0, y = 0;
    glfwGetCursorPos(window, &x, &y);
    queueOf(window)->pending_.buttons.push_back({button, action == GLFW_PRESS, {x, y}, mods, glfwGetTime()});
}

}  // namespace dovetail
