#include "ui/viewer_window.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <nlohmann/json.hpp>

#include "edit/document.h"
#include "edit/session_recorder.h"
#include "io/image_file.h"
#include "io/input_error.h"
#include "io/scene_values.h"
#include "io/session_file.h"
#include "io/session_scene.h"
#include "io/whole_file.h"
#include "render/context/glfw_context.h"
#include "render/context_limits.h"
#include "render/renderer_update.h"
#include "render/slab_renderer.h"
#include "render/window_present.h"
#include "scene/scene_objects.h"
#include "ui/camera_controls.h"
#include "ui/clearance_panel.h"
#include "ui/file_actions.h"
#include "ui/handles_overlay.h"
#include "ui/input_queue.h"
#include "ui/interactive_quality.h"
#include "ui/mesh_panel.h"
#include "ui/plan_saving.h"
#include "ui/planning_tools.h"
#include "ui/scalpel_path_panel.h"
#include "ui/scene_loading.h"
#include "ui/scene_panel.h"
#include "ui/session_panel.h"
#include "ui/slice_views.h"
#include "ui/volume_panel.h"

namespace dovetail {
namespace {

using Clock = std::chrono::steady_clock;

// After the last change the view stays at interactive quality this long, so a
// held key or a turning wheel does not pay a full frame per step.
constexpr double kSettleSeconds = 0.25;
constexpr int kDefaultImageSize = 512;
constexpr int kSmallestWindowHeight = 240;
const glm::vec3 kWindowBackground(0.06f, 0.06f, 0.07f);

// The readers' warnings (a slice missing, a spacing assumed), kept in
// Scene::warnings by the scene reader where it has them; none otherwise.
template <typename LoadedScene>
std::vector<std::string> readerWarnings(const LoadedScene& scene) {
    if constexpr (requires { scene.warnings; }) return scene.warnings;
    else return {};
}

// The command line asks more than the window's context gives (exit 2).
struct RefusedOption : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Everything that belongs to one loaded scene.
struct Workspace {
    Document document;
    ViewerContext context;
    SessionPanel sessions;  // last: stops listening before the document goes
    Workspace(Scene scene, const std::string& path, ViewerMessages& messages)
        : document(std::move(scene)), context(document, messages), sessions(document, path) {
        if (!document.scene().meshes.empty()) context.selectedMesh = document.scene().meshes.front().id;
    }
};

class ViewerWindow {
public:
    explicit ViewerWindow(const ViewerOptions& options);
    ~ViewerWindow();
    int run();

private:
    void startLoading(const std::string& path, std::function<Scene()> read = {});
    void finishLoading(LoadedScene loaded);
    void frame();
    void keys(const FrameInput& input);
    void imageInput(const ImageArea& area, const FrameInput& input);
    void panel(const FrameInput& input);
    void overlays(const ImageArea& area);
    void renderScene();
    void syncRenderer();
    void renderAt(const Quality& quality);
    void writeState();
    bool interacting() const;
    bool settling() const;
    ScreenView screenView() const;

    ViewerOptions options_;
    GlfwWindowContext window_;
    InputQueue input_;
    std::unique_ptr<SlabRenderer> renderer_;
    ContextLimits limits_;
    RendererUpdate rendererUpdate_;
    bool editingTransfer_ = false;  // a transfer function edited since its editor came on screen
    ViewerMessages messages_;
    SceneLoading loading_;
    std::unique_ptr<Workspace> workspace_;
    FileActions files_;
    ScenePanel renderPanel_;
    VolumePanel volumePanel_;
    CameraControls camera_;
    HandlesOverlay handles_;
    InteractiveQuality quality_;
    SliceViews slices_;
    PlanningTools planning_;  // picking, landmarks and measurements
    ScalpelPathPanel pathPanel_;
    ClearancePanel clearances_;
    bool bandsChanged_ = false;  // the clearance colouring changed since the last render

    int windowWidth_ = 0, windowHeight_ = 0;   // framebuffer pixels
    double pixelsPerUnit_ = 1.0;               // framebuffer pixels per ImGui unit
    int viewWidth_ = 0, viewHeight_ = 0;       // the image area, framebuffer pixels
    int panelPixels_ = 0;
    bool haveFrame_ = false;                   // the renderer holds a frame of this scene
    int renderedWidth_ = 0, renderedHeight_ = 0, renderedViewWidth_ = 0, renderedViewHeight_ = 0;
    FrameFigures lastFrame_;
    FrameFigures lastInteractive_{{false, 0, 1, 1.0}, 0.0, std::nullopt};  // the last frame drawn while the user dragged
    bool pendingFull_ = false;
    Clock::time_point lastChange_ = Clock::now();
    HandlePart hovered_;
    ImVec4 markerBox_{0, 0, 0, 0};
    ImVec4 cursorBox_{0, 0, 0, 0};  // the slice cursor in the 3D view
    int slicePixels_ = 0;           // the slice views' column right of the image
    bool showSlices_ = false;       // View: Slice views (F6)
    int sliceColumn(int height) const { return showSlices_ ? int(SliceViews::columnWidth(float(height))) : 0; }
    void toggleSlices();
    bool stateRequested_ = false;
    int statesWritten_ = 0;
    int framesOfScene_ = 0;
    bool done_ = false;
    // A popup (a dialog, a combo's list) opened in a frame is measured, hidden, in the next and drawn in the
    // one after: these frames are drawn without waiting for input (a failed load's dialog stayed unseen).
    bool popupWasOpen_ = false;
    int popupFramesLeft_ = 0;
    void countPopupFrames();
    bool recordingStarted_ = false;
    bool replayStarted_ = false;
    int exitCode_ = 0;
    std::string shownTitle_;  // the title last given to the window
};

ViewerWindow::ViewerWindow(const ViewerOptions& options)
    : options_(options),
      window_(ScenePanel::kPanelWidth + kDefaultImageSize, kDefaultImageSize, windowTitle(options.scenePath, false),
              false),
      files_(options.scenePath),
      quality_(options.targetMs) {
    loadFunctionsFor(window_);
    // The command line against the context, before the window shows (as dovetail render does).
    limits_ = queryContextLimits();
    RenderSettings asked;
    asked.msaa = std::max(1, options.msaa);
    asked.width = std::max(1, options.width);
    asked.height = std::max(1, options.height);
    if (std::string refused = contextRefuses(asked, limits_); !refused.empty()) throw RefusedOption(refused);
    glfwShowWindow(window_.window());
    input_.install(window_.window());
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(window_.window(), true);
    ImGui_ImplOpenGL3_Init("#version 450 core");
    renderer_ = std::make_unique<SlabRenderer>();
}

ViewerWindow::~ViewerWindow() {
    renderer_.reset();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ViewerWindow::startLoading(const std::string& path, std::function<Scene()> read) {
    workspace_.reset();
    haveFrame_ = false;
    files_.setPath(path);
    loading_.start(path, std::move(read));
}

void ViewerWindow::finishLoading(LoadedScene loaded) {
    if (!loaded.error.empty()) {
        messages_.error("Could not open the scene: " + loaded.error);
        return;
    }
    messages_.warnings = readerWarnings(loaded.scene);
    for (const std::string& clash : nameClashes(loaded.scene))
        messages_.warnings.push_back(clash + " (sessions and plans name objects: rename one)");
    RenderSettings& asked = loaded.scene.render;
    if (options_.msaa > 0) asked.msaa = options_.msaa;
    if (options_.width > 0) asked.width = options_.width;
    if (options_.height > 0) asked.height = options_.height;
    for (const std::string& lowered : clampToContext(asked, limits_)) messages_.warnings.push_back(lowered);
    try {
        if (options_.idleSlices > 0) loaded.scene.render.slices = options_.idleSlices;  // view --max-error
        auto workspace = std::make_unique<Workspace>(std::move(loaded.scene), loaded.path, messages_);
        rendererUpdate_.restart();  // a new scene: uploaded whole
        rendererUpdate_.apply(*renderer_, workspace->document.scene(), workspace->document.changes());
        workspace->document.clearChanges();
        workspace_ = std::move(workspace);
    } catch (const std::exception& error) {
        messages_.error("Could not show " + loaded.path + ": " + error.what());
        return;
    }
    if (!options_.recordPath.empty() && !recordingStarted_) {
        recordingStarted_ = true;  // a session names one scene: another opened later is not recorded
        workspace_->sessions.recordFromStart(options_.recordPath, messages_);
    }
    if (!options_.replayPath.empty() && !replayStarted_) {
        replayStarted_ = true;  // the session's scene, opened first
        workspace_->sessions.startReplay(options_.replayPath, messages_);
    }
    const Scene& scene = workspace_->document.scene();
    // The image area takes the plan's size, so the view is what `dovetail render` gives.
    int width = 0, height = 0;
    glfwGetWindowSize(window_.window(), &width, &height);
    const int windowHeight = std::max(scene.render.height, kSmallestWindowHeight);
    glfwSetWindowSize(window_.window(), ScenePanel::kPanelWidth + scene.render.width + sliceColumn(windowHeight),
                      windowHeight);
    slices_.reset();
    planning_ = PlanningTools();
    pathPanel_.reset();
    haveFrame_ = false;
    framesOfScene_ = 0;
}

bool ViewerWindow::interacting() const {
    return handles_.dragging() || camera_.dragging() || volumePanel_.dragging() || ImGui::IsAnyItemActive();
}

bool ViewerWindow::settling() const {
    return std::chrono::duration<double>(Clock::now() - lastChange_).count() < kSettleSeconds;
}

ScreenView ViewerWindow::screenView() const {
    return ScreenView{workspace_->document.scene().camera, std::max(1, viewWidth_), std::max(1, viewHeight_)};
}

int ViewerWindow::run() {
    if (options_.replayPath.empty()) {
        startLoading(options_.scenePath);
    } else {
        // A session replays from the scene it started from: its header's copy
        // when it has one (the file may have been saved over since), else the
        // file, already checked against its hash (app/view_command.cpp).
        startLoading(options_.scenePath, [session = options_.replayPath] {
            std::vector<std::string> checked;
            return sessionStartScene(readSessionFile(session), true, checked);
        });
    }
    while (!done_) {
        // Redraw only on change: sleep until input unless something is under way.
        const bool busy = loading_.running() || clearances_.pending() || interacting() || pendingFull_ ||
                          stateRequested_ || options_.frames > 0 || popupFramesLeft_ > 0 ||
                          (workspace_ && (workspace_->sessions.playing() || pathPanel_.computing()));
        if (busy) {
            glfwPollEvents();
        } else {
            if (options_.verbose) std::cerr << "dovetail view: waiting for input" << std::endl;
            glfwWaitEvents();
        }
        if (glfwWindowShouldClose(window_.window())) {
            glfwSetWindowShouldClose(window_.window(), GLFW_FALSE);
            files_.closeRequested(window_.window(), workspace_ ? &workspace_->document : nullptr);
        }
        if (auto loaded = loading_.take()) finishLoading(std::move(*loaded));
        frame();
        countPopupFrames();
        // ImGui settles hover and focus on the frame after an event: draw a second one (no scene render).
        if (!busy && !done_) {
            frame();
            countPopupFrames();
        }
        if (files_.quitting()) done_ = true;
    }
    return exitCode_;
}

void ViewerWindow::countPopupFrames() {
    const bool open = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel);
    if (open && !popupWasOpen_) popupFramesLeft_ = 2;
    else if (popupFramesLeft_ > 0) --popupFramesLeft_;
    popupWasOpen_ = open;
}

void ViewerWindow::frame() {
    glfwGetFramebufferSize(window_.window(), &windowWidth_, &windowHeight_);
    int logicalWidth = 1, logicalHeight = 1;
    glfwGetWindowSize(window_.window(), &logicalWidth, &logicalHeight);
    pixelsPerUnit_ = logicalWidth > 0 ? double(windowWidth_) / logicalWidth : 1.0;
    panelPixels_ = static_cast<int>(std::lround(ScenePanel::kPanelWidth * pixelsPerUnit_));
    slicePixels_ = static_cast<int>(std::lround(sliceColumn(logicalHeight) * pixelsPerUnit_));
    viewWidth_ = std::max(0, windowWidth_ - panelPixels_ - slicePixels_);
    viewHeight_ = windowHeight_;

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ImageArea area;
    area.origin = ImVec2(float(ScenePanel::kPanelWidth), 0.0f);
    area.size = ImVec2(float(viewWidth_ / pixelsPerUnit_), float(viewHeight_ / pixelsPerUnit_));
    area.pixelsPerUnit = pixelsPerUnit_;

    const FrameInput input = input_.take();
    if (workspace_) workspace_->sessions.advance();
    keys(input);
    if (workspace_ && viewWidth_ > 0 && viewHeight_ > 0) imageInput(area, input);
    // Live while a drag moves a measured mesh; new colours are a change to draw.
    if (workspace_ && clearances_.update(workspace_->document)) bandsChanged_ = true;
    panel(input);
    files_.modals(workspace_ ? &workspace_->document : nullptr, messages_, input);
    if (workspace_) {
        // Only when it changes: on X11 a new title is a property event, which
        // would wake glfwWaitEvents at once and keep the idle loop spinning.
        std::string title = windowTitle(files_.path(), workspace_->document.isModified());
        if (title != shownTitle_) {
            glfwSetWindowTitle(window_.window(), title.c_str());
            shownTitle_ = title;
        }
        overlays(area);
    }
    ImGui::Render();

    if (workspace_ && viewWidth_ > 0 && viewHeight_ > 0) renderScene();
    clearWindow(windowWidth_, windowHeight_, kWindowBackground);
    if (haveFrame_)
        presentFrame(*renderer_, renderedWidth_, renderedHeight_, WindowViewport{panelPixels_, 0, viewWidth_, viewHeight_},
                     windowHeight_);
    bindWindowForDrawing();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    if (workspace_ && haveFrame_ && !pendingFull_) {
        if (stateRequested_) {
            writeState();
            stateRequested_ = false;
        }
        if (options_.frames > 0 && ++framesOfScene_ >= options_.frames) {
            if (!options_.screenshot.empty()) writeImage(readWindow(windowWidth_, windowHeight_), options_.screenshot);
            done_ = true;
        }
    } else if (!workspace_ && !loading_.running()) {
        // Nothing loaded (the scene failed): the state says so, with the error shown.
        if (stateRequested_) {
            writeState();
            stateRequested_ = false;
        }
    }
    if (options_.frames > 0 && !loading_.running() && !workspace_) {
        done_ = true;  // the scene failed to load: nothing to wait for (the error is on stderr below)
        exitCode_ = 2;
        for (const std::string& error : messages_.errors) std::cerr << "dovetail view: " << error << "\n";
    }
    window_.swapBuffers();
}

// The slice column opens beside the 3D view: the window grows by it (and
// shrinks back), so the 3D view keeps its size.
void ViewerWindow::toggleSlices() {
    int width = 0, height = 0;
    glfwGetWindowSize(window_.window(), &width, &height);
    const int before = sliceColumn(height);
    showSlices_ = !showSlices_;
    glfwSetWindowSize(window_.window(), width - before + sliceColumn(height), height);
}

void ViewerWindow::keys(const FrameInput& input) {
    Document* document = workspace_ ? &workspace_->document : nullptr;
    files_.keys(document, messages_, input);
    if (!options_.stateFile.empty() && input.pressed(GLFW_KEY_F12)) stateRequested_ = true;
    if (workspace_ && input.pressed(GLFW_KEY_F6)) toggleSlices();
    if (!workspace_ || ImGui::GetIO().WantTextInput || ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId)) return;
    ViewerContext& context = workspace_->context;
    if (handles_.dragging()) {
        if (input.pressed(GLFW_KEY_ESCAPE)) handles_.cancel(context);
        return;
    }
    camera_.keys(context, viewWidth_, viewHeight_, input);
    planning_.keys(context, input);
    workspace_->sessions.keys(input);
    const std::pair<int, NudgeKey> nudges[] = {{GLFW_KEY_LEFT, NudgeKey::Left},
                                               {GLFW_KEY_RIGHT, NudgeKey::Right},
                                               {GLFW_KEY_UP, NudgeKey::Up},
                                               {GLFW_KEY_DOWN, NudgeKey::Down}};
    for (const auto& [key, nudge] : nudges)
        for (int i = input.presses(key); i > 0; --i) handles_.nudge(context, nudge);
}

void ViewerWindow::imageInput(const ImageArea& area, const FrameInput& input) {
    ViewerContext& context = workspace_->context;
    const ImGuiIO& io = ImGui::GetIO();
    const ScreenView view = screenView();
    const bool popupOpen = ImGui::IsPopupOpen(nullptr, ImGuiPopupFlags_AnyPopupId);
    // Presses and releases in the order they came, each where the cursor was then.
    for (const MouseButtonEvent& event : input.buttons) {
        const ImVec2 at(float(event.position.x), float(event.position.y));
        const glm::dvec2 pixel = area.toPixel(at);
        const bool shift = event.mods & GLFW_MOD_SHIFT;
        if (handles_.dragging()) {
            if (event.pressed && event.button == GLFW_MOUSE_BUTTON_RIGHT) {
                handles_.cancel(context);
            } else if (!event.pressed && event.button == GLFW_MOUSE_BUTTON_LEFT) {
                handles_.move(context, pixel, shift);
                handles_.release(context);
            }
            continue;
        }
        if (camera_.dragging()) {
            if (!event.pressed) {
                camera_.drag(context, at, area, viewHeight_);
                camera_.stopDrag();
            }
            continue;
        }
        if (showSlices_ && event.pressed && !popupOpen && event.button == GLFW_MOUSE_BUTTON_LEFT && slices_.press(at))
            continue;
        if (!event.pressed && event.button == GLFW_MOUSE_BUTTON_LEFT && planning_.pressHeld()) {
            planning_.release(context, view, area);
            continue;
        }
        if (!event.pressed || popupOpen || !area.contains(at)) continue;
        if (event.button == GLFW_MOUSE_BUTTON_LEFT) {
            if (planning_.picking() && !shift) planning_.press(at);  // a click picks; moved away, it orbits
            else if (!handles_.press(context, view, pixel))
                camera_.startDrag(shift ? CameraControls::Drag::Pan : CameraControls::Drag::Orbit, at);
        } else if (event.button == GLFW_MOUSE_BUTTON_MIDDLE) {
            camera_.startDrag(CameraControls::Drag::Pan, at);
        }
    }
    // A drag still held follows the cursor.
    const glm::dvec2 pixel = area.toPixel(io.MousePos);
    hovered_ = HandlePart{};
    if (planning_.pressHeld()) {
        const ImVec2 from = planning_.pressedAt();
        if (planning_.becameDrag(io.MousePos)) camera_.startDrag(CameraControls::Drag::Orbit, from);
    }
    if (handles_.dragging()) {
        handles_.move(context, pixel, io.KeyShift);
        return;
    }
    if (camera_.dragging()) {
        camera_.drag(context, io.MousePos, area, viewHeight_);
        return;
    }
    if (io.WantCaptureMouse || popupOpen || !area.contains(io.MousePos)) return;
    HandleLayout layout = handles_.layout(context, view);
    if (layout.visible) hovered_ = pickHandle(view, layout, pixel).part;
    if (io.MouseWheel != 0.0f) camera_.zoom(context, io.MouseWheel);
}

void ViewerWindow::panel(const FrameInput& input) {
    ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
    ImGui::SetNextWindowSize(ImVec2(float(ScenePanel::kPanelWidth), ImGui::GetIO().DisplaySize.y), ImGuiCond_Always);
    ImGui::Begin("Dovetail", nullptr,
                 ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                     ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoTitleBar);
    // Fields leave room for their labels at the right.
    ImGui::PushItemWidth(-110.0f);
    Document* document = workspace_ ? &workspace_->document : nullptr;
    if (ImGui::BeginMenuBar()) {
        files_.menus(document, messages_);
        if (workspace_ && ImGui::BeginMenu("View")) {
            ImGui::MenuItem("Handles", nullptr, &workspace_->context.showHandles);
            ImGui::MenuItem("Orientation marker", nullptr, &workspace_->context.showMarker);
            if (ImGui::MenuItem("Slice views", "F6", showSlices_)) toggleSlices();
            ImGui::EndMenu();
        }
        ImGui::EndMenuBar();
    }
    if (std::string request = files_.takeOpenRequest(); !request.empty()) {
        if (workspace_ && workspace_->document.isModified())
            messages_.error("Save or undo the changes to " + files_.path() + " before opening another scene");
        else startLoading(request);
    }
    if (loading_.running()) {
        ImGui::TextWrapped("Loading %s ...", loading_.path().c_str());
        float phase = float(std::fmod(loading_.secondsRunning(), 1.0));
        ImGui::ProgressBar(phase, ImVec2(-1, 0), (std::to_string(int(loading_.secondsRunning())) + " s").c_str());
    } else if (!workspace_) {
        ImGui::TextWrapped("No scene loaded. File: Open to choose one.");
    }
    if (!messages_.warnings.empty() &&
        ImGui::CollapsingHeader(("Warnings (" + std::to_string(messages_.warnings.size()) + ")").c_str(),
                                ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const std::string& warning : messages_.warnings)
            ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", warning.c_str());
    }
    if (workspace_) {
        ViewerContext& context = workspace_->context;
        // A replay's timeline first; otherwise Record last, leaving the editors where they were.
        if (workspace_->sessions.replaying()) workspace_->sessions.draw(messages_);
        camera_.drawPanel(context, viewWidth_, viewHeight_);
        drawMeshPanel(context);
        planning_.drawPanels(context);
        pathPanel_.draw(context, showSlices_ ? &slices_.cursor() : nullptr);
        clearances_.draw(context);
        volumePanel_.draw(context, input);
        renderPanel_.draw(context, renderer_->stats(), lastFrame_, lastInteractive_, quality_, viewWidth_, viewHeight_);
        if (!workspace_->sessions.replaying()) workspace_->sessions.draw(messages_);
    }
    ImGui::PopItemWidth();
    ImGui::End();
}

void ViewerWindow::overlays(const ImageArea& area) {
    ViewerContext& context = workspace_->context;
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    draw->PushClipRect(area.origin, ImVec2(area.origin.x + area.size.x, area.origin.y + area.size.y));
    const ScreenView view = screenView();
    HandlePart highlighted = handles_.dragging() ? handles_.active() : hovered_;
    clearances_.drawOverlay(draw, view, area);
    handles_.draw(draw, view, handles_.layout(context, view), area, highlighted);
    planning_.drawOverlay(draw, context, view, area);
    markerBox_ = context.showMarker ? camera_.drawMarker(draw, context.document.scene(), area) : ImVec4(0, 0, 0, 0);
    cursorBox_ = showSlices_ ? slices_.drawCursor(draw, view, area) : ImVec4(0, 0, 0, 0);
    draw->PopClipRect();
    if (!showSlices_) return;
    slices_.setPath(pathPanel_.shownPath(context.document.scene()));
    const ImVec2 column(area.origin.x + area.size.x, 0.0f);
    slices_.layout(context.document.scene(), column, ImVec2(float(slicePixels_ / pixelsPerUnit_), area.size.y), pixelsPerUnit_);
    slices_.draw(draw);
}

// Brings the renderer up to date with the document as dovetail replay does
// (render/renderer_update.h): only what the change report asks for.
void ViewerWindow::syncRenderer() {
    Document& document = workspace_->document;
    // Spare transfer points from the first transfer edit while an editor is
    // on screen: the next points added there build no shader
    // (render/transfer_capacity.h); none otherwise (they cost each frame).
    if (volumePanel_.editor().canvases().empty()) editingTransfer_ = false;
    for (const auto& [id, change] : document.changes().objects())
        if (contains(change, Change::TransferFunction)) editingTransfer_ = true;
    renderer_->setTransferHeadroom(editingTransfer_ ? kEditingTransferHeadroom : kDefaultTransferHeadroom);
    rendererUpdate_.apply(*renderer_, document.scene(), document.changes());
    renderer_->setVertexBands(document.scene(), clearances_.vertexBands());  // only values that changed are sent
    bandsChanged_ = false;
    document.clearChanges();
}

void ViewerWindow::renderScene() {
    const bool changed = !workspace_->document.changes().empty() || !haveFrame_ || bandsChanged_ ||
                         renderedViewWidth_ != viewWidth_ || renderedViewHeight_ != viewHeight_;
    if (changed) lastChange_ = Clock::now();
    const bool lively = interacting() || settling();
    if (!changed && !(pendingFull_ && !lively)) return;
    try {
        syncRenderer();
        const RenderSettings& plan = workspace_->document.scene().render;
        Quality quality = quality_.choose(lively && haveFrame_, plan.slices, plan.msaa, double(viewWidth_) * viewHeight_);
        renderAt(quality);
        pendingFull_ = !quality.full;
    } catch (const std::exception& error) {
        messages_.error(std::string("Rendering failed: ") + error.what());
        haveFrame_ = false;
        pendingFull_ = false;
    }
}

void ViewerWindow::renderAt(const Quality& quality) {
    // The view's own size (the window's image area) and the quality of the
    // moment are not edits of the plan: the renderer takes them beside the scene.
    const Scene& scene = workspace_->document.scene();
    RenderSettings display = scene.render;
    display.width = std::max(1, static_cast<int>(std::lround(viewWidth_ * quality.resolutionScale)));
    display.height = std::max(1, static_cast<int>(std::lround(viewHeight_ * quality.resolutionScale)));
    display.slices = quality.slices;
    display.msaa = quality.msaa;
    renderer_->render(scene, display);
    if (options_.verbose) std::cerr << "dovetail view: rendered " << display.width << "x" << display.height << std::endl;
    renderedWidth_ = display.width;
    renderedHeight_ = display.height;
    const double frameMs = renderer_->stats().frameMs();
    quality_.record(quality, double(display.width) * display.height, frameMs);
    lastFrame_ = FrameFigures{quality, frameMs, std::nullopt};
    if (options_.errorModel) lastFrame_.estimatedRmse = options_.errorModel->at(quality.slices);
    if (!quality.full) lastInteractive_ = lastFrame_;
    renderedViewWidth_ = viewWidth_;
    renderedViewHeight_ = viewHeight_;
    haveFrame_ = true;
}

// The state the window tests read: what the user would see and edit.
void ViewerWindow::writeState() {
    nlohmann::json state;
    state["states_written"] = ++statesWritten_;
    state["loaded"] = workspace_ != nullptr;
    state["errors"] = messages_.errors;
    state["path"] = files_.path();
    if (!workspace_) {
        writeWholeFile(options_.stateFile, state.dump(2), "viewer state");
        return;
    }
    const Scene& scene = workspace_->document.scene();
    const ViewerContext& context = workspace_->context;
    state["title"] = windowTitle(files_.path(), workspace_->document.isModified());
    state["modified"] = workspace_->document.isModified();
    state["asking_to_save"] = files_.asking();
    state["undo_count"] = workspace_->document.undoCount();
    state["redo_count"] = workspace_->document.redoCount();
    state["warnings"] = messages_.warnings;
    state["window"] = {windowWidth_, windowHeight_};
    state["image"] = {{"x", panelPixels_}, {"y", 0}, {"width", viewWidth_}, {"height", viewHeight_}};
    auto figuresJson = [](const FrameFigures& figures) {
        nlohmann::json j = {{"slices", figures.quality.slices}, {"resolution_scale", figures.quality.resolutionScale},
                            {"frame_ms", figures.frameMs}};
        if (figures.estimatedRmse) j["estimated_rmse"] = *figures.estimatedRmse;
        return j;
    };
    state["quality"] = figuresJson(lastFrame_);
    state["quality"]["full"] = lastFrame_.quality.full;
    state["quality"]["msaa"] = lastFrame_.quality.msaa;
    state["last_interactive"] = figuresJson(lastInteractive_);
    const TimeModel& time = quality_.model();
    state["time_model"] = {{"a_ms", time.a}, {"b_ms_per_slice_pixel", time.b},
                           {"fixed_part_learned", quality_.fixedPartLearned()}, {"target_ms", quality_.targetMs()}};
    if (options_.errorModel) state["error_model"] = {{"c", options_.errorModel->c}, {"p", options_.errorModel->p}};
    state["camera"] = cameraJson(scene.camera);
    state["session"] = workspace_->sessions.state(pixelsPerUnit_);
    state["planning"] = planning_.state(context, screenView(), panelPixels_, pixelsPerUnit_);
    // Overlays, in window pixels: the parts of the image the panels cover.
    auto box = [&](const ImVec4& b) {
        return nlohmann::json::array({b.x * pixelsPerUnit_, b.y * pixelsPerUnit_, b.z * pixelsPerUnit_, b.w * pixelsPerUnit_});
    };
    nlohmann::json covered = nlohmann::json::array();
    if (context.showMarker) {
        covered.push_back(box(markerBox_));
        ImVec2 centre = camera_.markerCentre();
        state["marker"]["centre"] = {centre.x * pixelsPerUnit_, centre.y * pixelsPerUnit_};
        for (const CameraControls::DrawnLetter& letter : camera_.markerLetters())
            state["marker"]["letters"][std::string(1, letter.letter)] = {
                {"at", {letter.at.x * pixelsPerUnit_, letter.at.y * pixelsPerUnit_}}, {"toward_viewer", letter.front}};
    }
    const Mesh* mesh = findMesh(scene, context.selectedMesh);
    if (mesh) {
        state["selected_mesh"] = mesh->name;
        state["transform"] = transformJson(mesh->transform);
        const ScreenView view = screenView();
        HandleLayout layout = handles_.layout(context, view);
        auto windowPixel = [&](const glm::dvec3& world) {
            glm::dvec2 p = view.project(world).pixel;
            return nlohmann::json::array({p.x + panelPixels_, p.y});
        };
        if (layout.visible) {
            nlohmann::json handles;
            handles["pivot"] = windowPixel(layout.frame.origin);
            handles["pivot_world"] = vectorJson(layout.frame.origin);
            handles["millimetres_per_pixel"] = layout.millimetresPerPixel;
            for (int axis = 0; axis < 3; ++axis) {
                const ArrowGeometry& arrow = layout.arrows[axis];
                handles["arrows"].push_back({{"visible", arrow.visible}, {"start", windowPixel(arrow.start)},
                                             {"cone_base", windowPixel(arrow.coneBase)}, {"tip", windowPixel(arrow.tip)},
                                             {"axis", vectorJson(layout.frame.axis(axis))}});
            }
            state["handles"] = handles;
            // The rings' reach bounds everything the handles draw.
            glm::dvec2 pivot = view.project(layout.frame.origin).pixel;
            double reach = HandleStyle{}.ringRadiusPixels + 12.0;
            covered.push_back({pivot.x + panelPixels_ - reach, pivot.y - reach, pivot.x + panelPixels_ + reach,
                               pivot.y + reach});
        }
    }
    if (showSlices_) {
        covered.push_back(box(cursorBox_));
        state["slices"] = slices_.stateJson(pixelsPerUnit_);
    }
    state["clearances"] = clearances_.stateJson(screenView(), panelPixels_);
    state["covered"] = covered;
    state["scalpel_path"] = pathPanel_.stateJson(scene, pixelsPerUnit_);
    // Each volume's transfer function and, where its editor is on screen, the
    // canvas and its points in window pixels.
    for (const Volume& volume : scene.volumes) {
        nlohmann::json entry = {{"name", volume.name}, {"transfer_function", transferFunctionJson(volume.transfer)}};
        auto canvas = volumePanel_.editor().canvases().find(volume.id);
        if (canvas != volumePanel_.editor().canvases().end()) {
            const TransferCanvas& drawn = canvas->second;
            entry["canvas"] = {{"origin", {drawn.origin.x * pixelsPerUnit_, drawn.origin.y * pixelsPerUnit_}},
                               {"size", {drawn.size.x * pixelsPerUnit_, drawn.size.y * pixelsPerUnit_}},
                               {"scalar_low", drawn.scalarLow}, {"scalar_high", drawn.scalarHigh}};
            for (const TransferPoint& point : volume.transfer.points) {
                glm::dvec2 at = drawn.toPixel(point.scalar, point.rgba.a) * pixelsPerUnit_;
                entry["points"].push_back({at.x, at.y});
            }
        }
        state["volumes"].push_back(entry);
    }
    writeWholeFile(options_.stateFile, state.dump(2), "viewer state");
    if (!options_.screenshot.empty()) writeImage(readWindow(windowWidth_, windowHeight_), options_.screenshot);
}

}  // namespace

int runViewerWindow(const ViewerOptions& options) {
    try {
        ViewerWindow window(options);
        return window.run();
    } catch (const RefusedOption& refused) {
        std::cerr << "dovetail view: " << refused.what() << "\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << "dovetail view: " << error.what() << "\n";
        return 1;
    }
}

}  // namespace dovetail
