#pragma once
// Three slice views (axial, coronal, sagittal: planning/slice_image.h) in a
// column beside the 3D view, each with the visible meshes' cross-section
// outlines and a linked cursor: a click in one moves the cursor point, the
// others follow and the 3D view marks the point. Draws with ImGui draw lists;
// the slice images reach the window through render/image_texture.h.
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "geometry/mesh_cross_section.h"
#include "planning/slice_image.h"
#include "scene/planning_setups.h"
#include "scene/scene.h"
#include "ui/handles_overlay.h"
#include "ui/screen_view.h"

namespace dovetail {

class ImageTexture;

class SliceViews {
public:
    SliceViews();
    ~SliceViews();

    // The column's width (ImGui units) for a window `height` tall: three square views.
    static float columnWidth(float height) { return std::floor(height / 3.0f); }

    // A new scene: the cursor goes back to the centre of its first volume.
    void reset();
    // With a path, a fourth view below the three: the slice through the
    // blade's tip perpendicular to the path (planning/path_view.h), its
    // structure tinted, the tip marked; nullptr: three views.
    void setPath(const ScalpelPath* path);
    // Places the views in the column at `origin` (ImGui units) and brings their
    // images and outlines up to date with the scene and the cursor.
    void layout(const Scene& scene, const ImVec2& origin, const ImVec2& size, double pixelsPerUnit);
    // A left press at `at` (ImGui units) in a view moves the cursor there; true when it did.
    bool press(const ImVec2& at);
    void draw(ImDrawList* draw) const;
    // The cursor in the 3D view: a ring and a cross; the box it covers (ImGui units).
    ImVec4 drawCursor(ImDrawList* draw, const ScreenView& view, const ImageArea& area) const;

    const glm::dvec3& cursor() const { return cursor_; }
    // For the window tests: the cursor and, per view, its rectangle and the
    // cursor's place in it, in window pixels.
    nlohmann::json stateJson(double pixelsPerUnit) const;

private:
    struct View {
        SliceOrientation orientation = SliceOrientation::Axial;
        bool alongPath = false;           // the view perpendicular to the path
        ImVec2 origin{0, 0}, size{0, 0};  // ImGui units
        SliceFrame frame;                 // in framebuffer pixels
        std::unique_ptr<ImageTexture> texture;
        std::vector<std::pair<ImU32, CrossSectionLoop>> outlines;  // colour, loop
        std::vector<double> drawnFor;     // what the image and outlines were made from
        ImVec2 toScreen(const glm::dvec3& world, double pixelsPerUnit) const;
    };
    std::array<View, 4> views_;  // axial, coronal, sagittal, along the path
    size_t shown_ = 3;           // 4 with a path
    std::optional<ScalpelPath> path_;
    glm::dvec3 cursor_{0.0};
    bool haveCursor_ = false;
    double pixelsPerUnit_ = 1.0;
};

}  // namespace dovetail
