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

int runViewer(const std::vector<std::string>& arguments) {
    std::string scenePath, screenshot;
    int frames = 0;
    for (size_t i = 0; i < arguments.size(); ++i) {
        if (arguments[i] == "--screenshot" && i + 1 < arguments.size()) screenshot = arguments[++i];
        else if (arguments[i] == "--frames" && i + 1 < arguments.size()) frames = std::atoi(arguments[++i].c_str());
        else if (scenePath.empty() && arguments[i][0] != '-') scenePath = arguments[i];
        else {
            std::cerr << "dovetail view: unexpected argument '" << arguments[i] << "'\n"
                      << "usage: dovetail view SCENE.json [--screenshot OUT.png --frames N]\n";
            return 2;
        }
    }
    Scene scene;
    try {
        if (scenePath.empty()) throw InputError("", "", "expected a scene file");
        scene = loadSceneFile(scenePath);
    } catch (const InputError& error) {
        std::cerr << "dovetail view: " << error.what() << "\n";
        return 2;
    }
    try {
        // The panel's column, then the image at the scene's size (or the window's rest).
        const int panelWidth = ScenePanel::kPanelWidth;
        GlfwWindowContext context(panelWidth + scene.render.width, std::max(scene.render.height, 480),
                                  "Dovetail - " + scenePath, true);
        loadFunctionsFor(context);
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
        while (!glfwWindowShouldClose(window)) {
            glfwPollEvents();
            int width = 0, height = 0;
            glfwGetFramebufferSize(window, &width, &height);
            if (width <= panelWidth || height <= 0) continue;
            scene.render.width = width - panelWidth;
            scene.render.height = height;

            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            ImGuiIO& io = ImGui::GetIO();
            if (!io.WantCaptureMouse) {
                double x, y;
                glfwGetCursorPos(window, &x, &y);
                bool down = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
                if (down && mouse.dragging) orbitCamera(scene.camera, x - mouse.x, y - mouse.y);
                mouse.dragging = down;
                mouse.x = x;
                mouse.y = y;
                if (mouse.wheel != 0) zoomCamera(scene.camera, mouse.wheel);
            }
            mouse.wheel = 0;
            panel.draw(scene, renderer.stats());

            renderer.render(scene);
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
            if (frames > 0 && frame >= frames) {
                if (!screenshot.empty()) writeImage(grabWindow(width, height), screenshot);
                break;
            }
            context.swapBuffers();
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
