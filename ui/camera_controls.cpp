#include "ui/camera_controls.h"

#include <algorithm>
#include <string>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "edit/scene_commands.h"
#include "ui/camera_orbit.h"

namespace dovetail {
namespace {

void setCamera(ViewerContext& context, const Camera& camera) {
    context.execute(std::make_unique<SetCamera>(camera));
}

constexpr StandardView kViews[6] = {StandardView::Anterior, StandardView::Posterior, StandardView::Left,
                                    StandardView::Right,    StandardView::Superior,  StandardView::Inferior};
constexpr const char* kViewNames[6] = {"anterior", "posterior", "left", "right", "superior", "inferior"};

}  // namespace

void CameraControls::startDrag(Drag drag, const ImVec2& mouse) {
    drag_ = drag;
    last_ = mouse;
}

void CameraControls::drag(ViewerContext& context, const ImVec2& mouse, const ImageArea& area, int imageHeight) {
    if (drag_ == Drag::None) return;
    double dx = (mouse.x - last_.x) * area.pixelsPerUnit, dy = (mouse.y - last_.y) * area.pixelsPerUnit;
    last_ = mouse;
    if (dx == 0.0 && dy == 0.0) return;
    Camera camera = context.document.scene().camera;
    if (drag_ == Drag::Orbit) orbitCamera(camera, dx, dy);
    else panCamera(camera, imageHeight, dx, dy);
    setCamera(context, camera);
}

void CameraControls::zoom(ViewerContext& context, double wheelSteps) {
    Camera camera = context.document.scene().camera;
    zoomCamera(camera, wheelSteps);
    setCamera(context, camera);
}

void CameraControls::standardView(ViewerContext& context, StandardView view, int width, int height) {
    Camera camera = context.document.scene().camera;
    setStandardView(camera, context.document.scene(), view, width, height);
    setCamera(context, camera);
}

void CameraControls::reset(ViewerContext& context, int width, int height) {
    Camera camera = context.document.scene().camera;
    resetCamera(camera, context.document.scene(), width, height);
    setCamera(context, camera);
}

void CameraControls::drawPanel(ViewerContext& context, int width, int height) {
    if (!ImGui::CollapsingHeader("Camera", ImGuiTreeNodeFlags_DefaultOpen)) return;
    for (int i = 0; i < 6; ++i) {
        if (i % 3) ImGui::SameLine();
        std::string label = std::to_string(i + 1) + " " + kViewNames[i];
        if (ImGui::Button(label.c_str(), ImVec2(100, 0))) standardView(context, kViews[i], width, height);
    }
    if (ImGui::Button("reset (Home)")) reset(context, width, height);
    ImGui::SameLine();
    if (ImGui::Button("frame the scene")) {
        Camera camera = context.document.scene().camera;
        frameScene(camera, context.document.scene(), width, height);
        setCamera(context, camera);
    }
    ImGui::TextDisabled("left drag: orbit; middle or Shift+left: pan; wheel: zoom");
}

void CameraControls::keys(ViewerContext& context, int width, int height, const FrameInput& input) {
    for (int i = 0; i < 6; ++i)
        if (input.pressed(GLFW_KEY_1 + i)) standardView(context, kViews[i], width, height);
    if (input.pressed(GLFW_KEY_HOME)) reset(context, width, height);
}

ImVec4 CameraControls::drawMarker(ImDrawList* draw, const Scene& scene, const ImageArea& area) const {
    const float radius = 34.0f, margin = 14.0f;
    ImVec2 centre(area.origin.x + margin + radius, area.origin.y + area.size.y - margin - radius);
    draw->AddCircleFilled(centre, radius + 10.0f, IM_COL32(0, 0, 0, 110));
    auto letters = orientationMarker(scene.camera, scenePatientFrame(scene));
    // Behind-the-screen letters first, so the ones towards the viewer sit on top.
    std::sort(letters.begin(), letters.end(),
              [](const OrientationLetter& a, const OrientationLetter& b) { return a.towardViewer < b.towardViewer; });
    for (const OrientationLetter& letter : letters) {
        ImVec2 tip(centre.x + float(letter.screen.x) * radius, centre.y + float(letter.screen.y) * radius);
        bool front = letter.towardViewer >= 0.0;
        ImU32 color = front ? IM_COL32(255, 255, 255, 255) : IM_COL32(150, 150, 150, 200);
        draw->AddLine(centre, tip, color, 1.0f);
        char text[2] = {letter.letter, 0};
        ImVec2 size = ImGui::CalcTextSize(text);
        draw->AddText(ImVec2(tip.x - size.x / 2, tip.y - size.y / 2), color, text);
    }
    float extent = radius + 10.0f;
    return ImVec4(centre.x - extent, centre.y - extent, centre.x + extent, centre.y + extent);
}

}  // namespace dovetail
