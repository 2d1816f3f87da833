#include "ui/planning_overlay.h"

#include <optional>
#include <string>

#include "planning/measurements.h"
#include "scene/scene_objects.h"

namespace dovetail {
namespace {

const ImU32 kPatientColour = IM_COL32(80, 220, 255, 255);   // the fixed side: on the patient
const ImU32 kMeshColour = IM_COL32(255, 160, 40, 255);      // the moving side: on the mesh
const ImU32 kPairLineColour = IM_COL32(255, 255, 120, 200);
const ImU32 kMeasureColour = IM_COL32(255, 255, 255, 255);
const ImU32 kPendingColour = IM_COL32(255, 80, 255, 255);
const ImU32 kShadow = IM_COL32(0, 0, 0, 200);

// Where a world point is drawn; none behind the eye.
std::optional<ImVec2> drawnAt(const ScreenView& view, const ImageArea& area, const glm::dvec3& world) {
    const PixelPoint point = view.project(world);
    if (!(point.depth > 0.0)) return std::nullopt;
    return area.fromPixel(point.pixel);
}

// Text with a dark outline, legible over bright and dark parts of the image.
void label(ImDrawList* draw, ImVec2 at, ImU32 colour, const std::string& text) {
    for (const ImVec2 offset : {ImVec2(-1, 0), ImVec2(1, 0), ImVec2(0, -1), ImVec2(0, 1)})
        draw->AddText(ImVec2(at.x + offset.x, at.y + offset.y), kShadow, text.c_str());
    draw->AddText(at, colour, text.c_str());
}

void line(ImDrawList* draw, ImVec2 a, ImVec2 b, ImU32 colour) {
    draw->AddLine(a, b, kShadow, 3.5f);
    draw->AddLine(a, b, colour, 1.5f);
}

void landmarks(ImDrawList* draw, const Scene& scene, const ScreenView& view, const ImageArea& area) {
    for (size_t i = 0; i < scene.plan.landmarks.size(); ++i) {
        const LandmarkPair& pair = scene.plan.landmarks[i];
        const Mesh* mesh = findMesh(scene, pair.mesh);
        const std::optional<ImVec2> fixed = drawnAt(view, area, pair.fixed);
        std::optional<ImVec2> moving;
        if (mesh && mesh->visible) moving = drawnAt(view, area, glm::dvec3(mesh->transform * glm::dvec4(pair.moving, 1.0)));
        if (fixed && moving) line(draw, *fixed, *moving, kPairLineColour);
        if (fixed) {
            draw->AddCircleFilled(*fixed, 5.0f, kShadow);
            draw->AddCircleFilled(*fixed, 4.0f, kPatientColour);
            label(draw, ImVec2(fixed->x + 6, fixed->y - 16), kPatientColour, std::to_string(i + 1));
        }
        if (moving) {
            const ImVec2 low(moving->x - 4, moving->y - 4), high(moving->x + 4, moving->y + 4);
            draw->AddRect(ImVec2(low.x - 1, low.y - 1), ImVec2(high.x + 1, high.y + 1), kShadow, 0.0f, 0, 3.0f);
            draw->AddRect(low, high, kMeshColour, 0.0f, 0, 2.0f);
            label(draw, ImVec2(moving->x + 6, moving->y + 2), kMeshColour, std::to_string(i + 1));
        }
    }
}

void measurements(ImDrawList* draw, const Scene& scene, const ScreenView& view, const ImageArea& area) {
    for (const Measurement& measurement : scene.plan.measurements) {
        std::vector<ImVec2> points;
        for (const glm::dvec3& point : measurement.points)
            if (auto at = drawnAt(view, area, point)) points.push_back(*at);
        if (points.size() != measurement.points.size()) continue;  // a point behind the eye
        for (size_t i = 0; i + 1 < points.size(); ++i) line(draw, points[i], points[i + 1], kMeasureColour);
        for (const ImVec2& point : points) draw->AddCircleFilled(point, 3.5f, kMeasureColour);
        // The value beside the line's middle (a distance) or the vertex (an angle).
        const ImVec2 anchor = measurement.isAngle() ? points[1]
                                                    : ImVec2(0.5f * (points[0].x + points[1].x), 0.5f * (points[0].y + points[1].y));
        label(draw, ImVec2(anchor.x + 8, anchor.y + 4), kMeasureColour, measurementText(measurement));
    }
}

}  // namespace

void drawPlanningOverlay(ImDrawList* draw, const Scene& scene, const ScreenView& view, const ImageArea& area,
                         const PickMode& pick) {
    landmarks(draw, scene, view, area);
    measurements(draw, scene, view, area);
    std::optional<ImVec2> previous;
    for (const glm::dvec3& point : pick.pending()) {
        const std::optional<ImVec2> at = drawnAt(view, area, point);
        if (!at) continue;
        if (previous && pick.tool() != PickTool::Landmark) line(draw, *previous, *at, kPendingColour);
        draw->AddCircle(*at, 6.0f, kPendingColour, 0, 2.0f);
        previous = at;
    }
}

}  // namespace dovetail
