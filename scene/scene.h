#pragma once
// The one scene model every part of Dovetail shares: volumes, meshes, camera and
// render settings, in world millimetres, positions in double precision.
#include <string>
#include <vector>

#include "scene/camera.h"
#include "scene/mesh.h"
#include "scene/planning_setups.h"
#include "scene/plan_objects.h"
#include "scene/render_settings.h"
#include "scene/volume.h"

namespace dovetail {

// The most volumes a scene may hold, in every renderer (scene files refuse
// more, and both renderers throw if handed more). Each volume is one sampler
// in the GL fragment shaders, and OpenGL 4.5 guarantees 16 texture units per
// stage (GL_MAX_TEXTURE_IMAGE_UNITS; llvmpipe has 32). Its other per-volume
// costs fit what 4.5 guarantees too at 16: the slice vertex shader's outputs
// (3 floats per volume and 3 more, 51 of 64 components) and its matrices (256
// of 1024 uniform components). The transfer functions' uniforms grow with
// volumes times points and may not fit a small fragment uniform budget: that
// limit is the context's (GL_MAX_FRAGMENT_UNIFORM_COMPONENTS), checked by the
// shader linker.
constexpr size_t kMaxVolumes = 16;

struct Scene {
    std::vector<Volume> volumes;
    std::vector<Mesh> meshes;
    Camera camera;
    glm::dvec3 background{0.0, 0.0, 0.0};
    RenderSettings render;
    // The planning tools' set-ups, saved with the plan.
    std::vector<ClearanceSetup> clearances;
    std::vector<ScalpelPath> scalpelPaths;
    // Landmarks and measurements (scene/plan_objects.h).
    PlanObjects plan;
    // What the readers found while loading (a slice missing, a spacing
    // assumed) and what was done, each naming its volume: for the user.
    std::vector<std::string> warnings;

    // Every field of every object, voxels and triangles included.
    bool operator==(const Scene&) const = default;
};

}  // namespace dovetail
