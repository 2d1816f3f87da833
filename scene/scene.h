#pragma once
// The one scene model every part of Dovetail shares: volumes, meshes, camera and
// render settings, in world millimetres, positions in double precision.
#include <string>
#include <vector>

#include "scene/camera.h"
#include "scene/mesh.h"
#include "scene/render_settings.h"
#include "scene/volume.h"

namespace dovetail {

struct Scene {
    std::vector<Volume> volumes;
    std::vector<Mesh> meshes;
    Camera camera;
    glm::dvec3 background{0.0, 0.0, 0.0};
    RenderSettings render;

    // Every field of every object, voxels and triangles included.
    bool operator==(const Scene&) const = default;
};

}  // namespace dovetail
