#pragma once
// The panel's clearance section and its overlay: the scene's clearance
// set-ups listed with their minimum and per-band vertex counts, one added
// (a mesh to a volume's threshold or to another mesh), bands edited or a
// set-up removed (SetClearances, one undoable edit each); the line from each
// minimum's mesh point to its structure point drawn over the image with the
// distance (ImGui's draw list: no GL). The figures follow every edit, a drag
// included: planning/clearance_view.h computes again only what moved, and
// the meshes' colouring by bands goes to the renderer beside the scene.
#include <nlohmann/json.hpp>

#include "planning/clearance_view.h"
#include "ui/handles_overlay.h"
#include "ui/viewer_context.h"

namespace dovetail {

class ClearancePanel {
public:
    // Before the panels draw, each frame: results computed again for what
    // moved (and, after `changes` of an object's triangles or voxels, what was
    // built from them). A new document starts afresh. True when the colouring
    // may have changed.
    bool update(const Document& document);
    const MeshVertexBands& vertexBands() const { return view_.vertexBands(); }
    // A distance transform is being built: the window keeps polling.
    bool pending() const { return view_.pending(); }

    void draw(ViewerContext& context);
    void drawOverlay(ImDrawList* draw, const ScreenView& view, const ImageArea& area) const;
    // For the window tests: each set-up's figures, and its line in window
    // pixels (`left`: the image's left edge in the window).
    nlohmann::json stateJson(const ScreenView& view, int left) const;

private:
    void addForm(ViewerContext& context);

    ClearanceView view_;
    const Document* document_ = nullptr;
    int addMesh_ = 0, addStructure_ = 0;  // indices into the add form's lists
    float addThreshold_ = 300.0f;
};

}  // namespace dovetail
