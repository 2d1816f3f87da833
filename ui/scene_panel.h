#pragma once
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_stats.h"
#include "scene/scene.h"

namespace dovetail {

// The ImGui panel: render settings and, for each mesh, its colour and a
// translation and rotation on top of the placement the scene file gave.
class ScenePanel {
public:
    static constexpr int kPanelWidth = 340;  // pixels left of the image
    explicit ScenePanel(const Scene& scene);
    // Draws the panel; returns true when the scene changed.
    bool draw(Scene& scene, const FrameStats& stats);

private:
    struct MeshPlacement {
        glm::dmat4 base;
        glm::vec3 translate{0.0f};
        glm::vec3 rotateDegrees{0.0f};
    };
    std::vector<MeshPlacement> placements_;
    int selected_ = 0;
    double lastBuildMs_ = 0.0;  // the bsp build, shown after the frame that paid it
    int lastTreesBuilt_ = 0;
};

}  // namespace dovetail
