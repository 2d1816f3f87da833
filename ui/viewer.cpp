#include "ui/viewer.h"

#include <algorithm>
#include <iostream>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "io/image_file.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "render/context/glfw_context.h"
#include "render/gl_functions.h"
#include "render/slab_renderer.h"
#include "ui/camera_orbit.h"
#include "ui/scene_panel.h"

namespace dovetail {
namespace {

struct MouseState {
    bool dragging = false;
    double x = 0, y = 0;
    double wheel = 0;
};

void scrolled(GLFWwindow* window, double, double dy) {
    static_cast<MouseState*>(glfwGetWindowUserPointer(window))->wheel += dy;
}

// Reads the window's back buffer (after the panel is drawn) into an image.
Image grabWindow(int width, int height) {
    Image image(width, height);
    gl::BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    gl::ReadBuffer(GL_BACK);
    gl::ReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, image.pixels.data());
    for (int y = 0; y < height / 2; ++y)
        for (int x = 0; x < width; ++x) std::swap(image.at(x, y), image.at(x, height - 1 - y));
    return image;
}

}  // namespace

// Input reaches the panel over a few frames (hover, then click, then the
// popup): the window is drawn this many times after each event.
constexpr int kFramesAfterAnEvent = 3;

int runViewer(const ViewerOptions& options) {
    Scene scene;
    try {
        scene = loadSceneFile(options.scenePath);
    } catch (const InputError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n";
        return 2;
    }
    try {
        // The panel's column, then the image at the scene's size (or the window's rest).
        const int panelWidth = ScenePanel::kPanelWidth;
        GlfwWindowContext context(panelWidth + scene.render.width, std::max(scene.render.height, 480),
                                  "Dovetail - " + options.scenePath, true);
        loadFunctionsFor(context);
        if (options.contextRefuses) {
            std::string refused = options.contextRefuses(scene.render);
            if (!refused.empty()) {
                std::cerr << "dovetail view: " << refused << "\n";
                return 2;
            }
        }
        GLFWwindow* window = context.window();
        MouseState mouse;
        glfwSetWindowUserPointer(window, &mouse);
        glfwSetScrollCallback(window, scrolled);

        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr;
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 450 core");

        SlabRenderer renderer;
        renderer.setScene(scene);
        ScenePanel panel(scene);
        int frame = 0;
        // Draw on change only: the slab image when the camera, the scene, its
        // settings or the window size changed; the window (panel over the last
        // image) for a few frames after any event; else sleep until one comes.
        bool sceneChanged = true;
        int framesToDraw = kFramesAfterAnEvent;
        bool saidWaiting = false;
        while (!glfwWindowShouldClose(window)) {
            if (framesToDraw == 0 && options.frames == 0) {
                if (options.verbose && !saidWaiting) std::cerr << "dovetail view: waiting for input" << std::endl;
                saidWaiting = true;
                glfwWaitEvents();
                framesToDraw = kFramesAfterAnEvent;
            } else {
                glfwPollEvents();
            }
            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            if (width <= panelWidth || height <= 0) {
                framesToDraw = 0;  // minimised or too narrow: wait for a resize
                continue;
            }
            if (scene.render.width != width - panelWidth || scene.render.height != height) {
                scene.render.width = width - panelWidth;
                scene.render.height = height;
                sceneChanged = true;
            }

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            ImGuiIO& io = ImGui::GetIO();
            if (!io.WantCaptureMouse) {
                double x, y;
                glfwGetCursorPos(window, &x, &y);
                bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
                if (down && mouse.dragging && (x != mouse.x || y != mouse.y)) {
                    orbitCamera(scene.camera, x - mouse.x, y - mouse.y);
                    sceneChanged = true;
                }
                mouse.dragging = down;
                mouse.x = x;
                mouse.y = y;
                if (mouse.wheel != 0) {
                    zoomCamera(scene.camera, mouse.wheel);
                    sceneChanged = true;
                }
            }
            mouse.wheel = 0;
            const RenderSettings before = scene.render;
            if (panel.draw(scene, renderer.stats())) sceneChanged = true;
            if (sceneChanged && options.contextRefuses) {
                std::string refused = options.contextRefuses(scene.render);
                if (!refused.empty()) {
                    std::cerr << "dovetail view: " << refused << "; settings kept as they were\n";
                    scene.render = before;
                }
            }

            if (sceneChanged) {
                renderer.render(scene);
                if (options.verbose)
                    std::cerr << "dovetail view: rendered " << scene.render.width << "x" << scene.render.height
                              << std::endl;
                sceneChanged = false;
                saidWaiting = false;
                framesToDraw = std::max(framesToDraw, kFramesAfterAnEvent);
            }
            gl::BindFramebuffer(GL_READ_FRAMEBUFFER, renderer.resolvedFramebuffer());
            gl::BindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
            gl::ClearColor(0.06f, 0.06f, 0.07f, 1.0f);
            gl::Clear(GL_COLOR_BUFFER_BIT);
            gl::BlitFramebuffer(0, 0, scene.render.width, height, panelWidth, 0, width, height, GL_COLOR_BUFFER_BIT,
                                GL_NEAREST);
            gl::BindFramebuffer(GL_FRAMEBUFFER, 0);
            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            ++frame;
            if (options.frames > 0 && frame >= options.frames) {
                if (!options.screenshot.empty()) writeImage(grabWindow(width, height), options.screenshot);
                break;
            }
            context.swapBuffers();
            if (framesToDraw > 0) --framesToDraw;
        }
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    } catch (const InputError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << "dovetail view: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace dovetail
