#include "ui/handles_overlay.h"

#include "edit/scene_commands.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

ImU32 axisColor(int axis, bool highlighted, float alpha = 1.0f) {
    if (highlighted) return ImGui::GetColorU32(ImVec4(1.0f, 0.85f, 0.2f, alpha));
    const ImVec4 colors[3] = {{0.95f, 0.25f, 0.25f, alpha}, {0.3f, 0.9f, 0.3f, alpha}, {0.3f, 0.5f, 1.0f, alpha}};
    return ImGui::GetColorU32(colors[axis]);
}

}  // namespace

HandleLayout HandlesOverlay::layout(const ViewerContext& context, const ScreenView& view) const {
    const Mesh* mesh = findMesh(context.document.scene(), context.selectedMesh);
    if (!mesh || !context.showHandles || !mesh->visible) return HandleLayout{};
    // During a drag the handles stay where the drag's frame is (the pivot moves with the mesh).
    return layoutHandles(view, handleFrame(context.document.scene(), *mesh, context.handles));
}

bool HandlesOverlay::press(ViewerContext& context, const ScreenView& view, const glm::dvec2& pixel) {
    const Mesh* mesh = findMesh(context.document.scene(), context.selectedMesh);
    HandleLayout handles = layout(context, view);
    if (!mesh || !handles.visible) return false;
    HandleHit hit = pickHandle(view, handles, pixel);
    if (hit.part.kind == HandleKind::None) return false;
    drag_.emplace(hit.part, handles.frame, mesh->transform, view, pixel);
    mesh_ = mesh->id;
    if (!context.document.gestureOpen()) context.document.beginGesture();
    return true;
}

void HandlesOverlay::move(ViewerContext& context, const glm::dvec2& pixel, bool freely) {
    if (!drag_) return;
    DragResult result = drag_->update(pixel, context.handles.snapping, freely);
    if (!result.cursorUsable) return;
    context.execute(std::make_unique<SetMeshPose>(mesh_, result.transform));
}

void HandlesOverlay::release(ViewerContext& context) {
    if (!drag_) return;
    drag_.reset();
    if (context.document.gestureOpen()) context.document.endGesture();
}

void HandlesOverlay::cancel(ViewerContext& context) {
    if (!drag_) return;
    drag_.reset();
    // The start pose comes back, and no redo step is left for the cancelled drag.
    if (context.document.gestureOpen()) context.document.cancelGesture();
}

void HandlesOverlay::nudge(ViewerContext& context, NudgeKey key) {
    const Scene& scene = context.document.scene();
    const Mesh* mesh = findMesh(scene, context.selectedMesh);
    if (!mesh || drag_) return;
    AxisFrame frame = handleFrame(scene, *mesh, context.handles);
    glm::dvec3 step = nudgeTranslation(scene.camera, frame, key, context.handles.snapping.stepMm);
    glm::dmat4 moved = mesh->transform;
    moved[3] += glm::dvec4(step, 0.0);
    context.execute(std::make_unique<SetMeshPose>(mesh->id, moved));
}

void HandlesOverlay::draw(ImDrawList* draw, const ScreenView& view, const HandleLayout& handles,
                          const ImageArea& area, HandlePart highlighted) const {
    if (!handles.visible) return;
    auto at = [&](const glm::dvec3& world) { return area.fromPixel(view.project(world).pixel); };
    for (int axis = 0; axis < 3; ++axis) {
        const RingGeometry& ring = handles.rings[axis];
        if (!ring.visible) continue;
        bool lit = highlighted == HandlePart{HandleKind::Ring, axis};
        std::vector<glm::dvec3> points = ringPolyline(ring, 96);
        std::vector<ImVec2> line;
        for (const glm::dvec3& p : points) line.push_back(at(p));
        draw->AddPolyline(line.data(), static_cast<int>(line.size()), axisColor(axis, lit, 0.9f), 0, lit ? 3.0f : 2.0f);
    }
    for (int axis = 0; axis < 3; ++axis) {
        const SquareGeometry& square = handles.squares[axis];
        if (!square.visible) continue;
        bool lit = highlighted == HandlePart{HandleKind::Square, axis};
        ImVec2 c[4];
        for (int i = 0; i < 4; ++i) c[i] = at(square.corners[i]);
        draw->AddQuadFilled(c[0], c[1], c[2], c[3], axisColor(axis, lit, lit ? 0.6f : 0.35f));
        draw->AddQuad(c[0], c[1], c[2], c[3], axisColor(axis, lit), 1.0f);
    }
    for (int axis = 0; axis < 3; ++axis) {
        const ArrowGeometry& arrow = handles.arrows[axis];
        if (!arrow.visible) continue;
        bool lit = highlighted == HandlePart{HandleKind::Arrow, axis};
        ImU32 color = axisColor(axis, lit);
        draw->AddLine(at(arrow.start), at(arrow.coneBase), color, lit ? 4.0f : 3.0f);
        // The cone's outline as seen: its base's two sides across the shaft, and the tip.
        glm::dvec2 base = view.project(arrow.coneBase).pixel, tip = view.project(arrow.tip).pixel;
        glm::dvec2 along = tip - base;
        double length = glm::length(along);
        if (length > 0.0) {
            glm::dvec2 across = glm::dvec2(-along.y, along.x) / length * (arrow.coneRadius / handles.millimetresPerPixel);
            draw->AddTriangleFilled(area.fromPixel(base + across), area.fromPixel(tip), area.fromPixel(base - across), color);
        }
    }
    draw->AddCircleFilled(at(handles.frame.origin), 3.0f, IM_COL32(255, 255, 255, 230));
}

}  // namespace dovetail
