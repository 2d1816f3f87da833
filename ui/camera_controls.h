#pragma once
// The camera from the mouse (orbit: left drag on empty space; pan: middle
// drag or Shift + left drag; zoom: the wheel), the reset and the six standard
// views (buttons and the keys 1 to 6, Home for reset), and the orientation
// marker (the letters L R A P S I at the image's lower-left corner). Every
// move is a SetCamera command (not an undo step), so sessions can record it.
#include "ui/handles_overlay.h"
#include "ui/input_queue.h"
#include "ui/standard_views.h"

namespace dovetail {

class CameraControls {
public:
    enum class Drag { None, Orbit, Pan };
    void startDrag(Drag drag, const ImVec2& mouse);
    // Moves the camera for the cursor's travel since the last call.
    void drag(ViewerContext& context, const ImVec2& mouse, const ImageArea& area, int imageHeight);
    void stopDrag() { drag_ = Drag::None; }
    bool dragging() const { return drag_ != Drag::None; }

    void zoom(ViewerContext& context, double wheelSteps);
    void standardView(ViewerContext& context, StandardView view, int width, int height);
    void reset(ViewerContext& context, int width, int height);

    // The panel's buttons.
    void drawPanel(ViewerContext& context, int width, int height);
    // The keys, when no text field has the keyboard.
    void keys(ViewerContext& context, int width, int height, const FrameInput& input);
    // Returns the marker's box in ImGui units (for the tests: the overlays' places).
    ImVec4 drawMarker(ImDrawList* draw, const Scene& scene, const ImageArea& area) const;

private:
    Drag drag_ = Drag::None;
    ImVec2 last_{0, 0};
};

}  // namespace dovetail
