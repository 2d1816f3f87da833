#pragma once
// The selected mesh's handles over the image (ImGui's draw list: no GL), and
// their drags as document gestures: a press on a part opens a gesture, every
// move executes SetMeshPose (merged into one undo step), the release closes
// it; Esc or a right-click cancels (the gesture is undone: the start pose
// comes back). Arrow keys nudge, one undo step each. The maths is
// dovetail_ui_math's (handle_geometry.h, handle_drag.h).
#include <optional>

#include <imgui.h>

#include "ui/handle_drag.h"
#include "ui/viewer_context.h"

namespace dovetail {

// Where the image sits in ImGui's coordinates, and how many image pixels one
// ImGui unit spans (the framebuffer scale).
struct ImageArea {
    ImVec2 origin{0, 0};
    ImVec2 size{0, 0};     // ImGui units
    double pixelsPerUnit = 1.0;
    glm::dvec2 toPixel(const ImVec2& point) const {
        return {(point.x - origin.x) * pixelsPerUnit, (point.y - origin.y) * pixelsPerUnit};
    }
    ImVec2 fromPixel(const glm::dvec2& pixel) const {
        return ImVec2(origin.x + float(pixel.x / pixelsPerUnit), origin.y + float(pixel.y / pixelsPerUnit));
    }
    bool contains(const ImVec2& point) const {
        return point.x >= origin.x && point.y >= origin.y && point.x < origin.x + size.x && point.y < origin.y + size.y;
    }
};

class HandlesOverlay {
public:
    // The handles of the selected mesh for this view; layout.visible is false
    // when there is none to show.
    HandleLayout layout(const ViewerContext& context, const ScreenView& view) const;

    // A press at `pixel`: starts a drag when a part is under it (returns true).
    bool press(ViewerContext& context, const ScreenView& view, const glm::dvec2& pixel);
    // While the button is held; `freely`: the modifier that suspends snapping.
    void move(ViewerContext& context, const glm::dvec2& pixel, bool freely);
    void release(ViewerContext& context);
    void cancel(ViewerContext& context);
    bool dragging() const { return drag_.has_value(); }

    // The arrow keys' nudges along the frame axis nearest the image's right or up.
    void nudge(ViewerContext& context, NudgeKey key);

    void draw(ImDrawList* draw, const ScreenView& view, const HandleLayout& layout, const ImageArea& area,
              HandlePart highlighted) const;
    HandlePart active() const { return drag_ ? drag_->part() : HandlePart{}; }

private:
    std::optional<HandleDrag> drag_;
    ObjectId mesh_ = kNoObjectId;
};

}  // namespace dovetail
