#pragma once
// The panel's scalpel-path section (issue 13, item 5): the scene's paths; a
// new one from where a blade lies; its entry and target typed in world mm or
// taken from the slice views' cursor; the structure (a volume and threshold,
// or a mesh) and the margin; the depth slider that advances the blade (a drag
// is one undo step); the clearance profile plotted against depth with the
// margin, the first depth under it and the depth now; and the 3D camera
// looking along the path. Every edit is a document command
// (edit/scalpel_path_command.h, edit/scalpel_depth_command.h); the profile is
// computed off the UI thread (ui/scalpel_path_editing.h). The blade combo
// hands the path to another mesh (edit/scalpel_blade_command.h).
#include <optional>

#include <imgui.h>
#include <nlohmann/json.hpp>

#include "ui/scalpel_path_editing.h"
#include "ui/viewer_context.h"

namespace dovetail {

class ScalpelPathPanel {
public:
    // A new scene: the first path shown.
    void reset() { mesh_ = kNoObjectId; }
    // `cursor`: the slice views' cursor while they are open (else nullptr).
    void draw(ViewerContext& context, const glm::dvec3* cursor);
    // The path the panel shows (nullptr when none), for the perpendicular slice view.
    const ScalpelPath* shownPath(const Scene& scene) const;
    // A profile is being computed: the window keeps polling until it is in.
    bool computing() const { return worker_.computing(); }
    // For the window tests: the path, its profile, and the slider's track in window pixels.
    nlohmann::json stateJson(const Scene& scene, double pixelsPerUnit) const;

private:
    void choosePath(ViewerContext& context);
    void editPath(ViewerContext& context, const ScalpelPath& path, const glm::dvec3* cursor);
    void bladeCombo(ViewerContext& context, const ScalpelPath& path);
    void depthSlider(ViewerContext& context, const ScalpelPath& path);
    void plot(const ScalpelPath& path);

    ObjectId mesh_ = kNoObjectId;  // the blade of the path shown
    PathProfileWorker worker_;
    ImVec2 sliderMin_{0, 0}, sliderMax_{0, 0};  // the slider's frame, ImGui units
    float grabSize_ = 0.0f;
    ImVec2 lookButton_{0, 0};  // the "look along path" button's centre
    ImVec2 bladeCombo_{0, 0};  // the blade combo's centre
    nlohmann::json bladeChoices_ = nlohmann::json::object();  // while it is open: each mesh's centre
    bool drawn_ = false;
};

}  // namespace dovetail
