#pragma once
// Picking: what a pixel's ray (scene/view_ray.h) meets first, on the CPU, in
// double precision, as the renderers draw it:
//   - a mesh: the first triangle of a drawn mesh hit (meshes in world space by
//     their transforms, the BVH and watertight test of geometry/), any opacity;
//   - a volume: the first point where the volumes' accumulated opacity along
//     the ray, 1 - transmittance, reaches a fraction of what the whole ray
//     accumulates (up to the mesh hit, counted opaque, or through every
//     volume), composited from the voxels and transfer functions by the exact
//     reference's integration (render/reference/exact_volume_integration.h),
//     from the eye on. Relative, so that a translucent preset (bone whose
//     opacity never reaches 0.5 along the ray) is picked on the surface seen,
//     whatever the preset; a ray accumulating less than a floor is air.
// The nearer of the two wins. Hidden meshes and volumes (and volumes whose
// opacity is scaled to 0) are not picked, as they are not drawn.
#include <cstdint>

#include "scene/object_id.h"
#include "scene/scene.h"
#include "scene/view_ray.h"

namespace dovetail {

struct PickOptions {
    // In (0, 1): the share of the ray's total opacity reached at the volume's
    // surface. A quarter: on the head CT's translucent bone it lands 0.5-3 mm
    // past the bone's first 200 HU (half: 2-11 mm, scalp and the far wall pull
    // it deep; a tenth: before the bone, in the scalp). docs/design.md, picking.
    double surfaceFraction = 0.25;
    // In [0, 1): a ray through the volumes accumulating less is air, refused.
    double airOpacity = 0.01;
    double stepFraction = 0.125;    // the integration's step (ReferenceOptions::stepFraction)
    // What may be picked (the rest is looked through): a landmark's fixed side
    // lies on the patient (volumes only), its moving side on one mesh.
    bool meshes = true;
    bool volumes = true;
    ObjectId onlyMesh = kNoObjectId;  // with meshes: this one alone (kNoObjectId: any drawn mesh)
};

enum class PickedKind { Nothing, Mesh, Volume };

struct Pick {
    PickedKind kind = PickedKind::Nothing;
    ObjectId object = kNoObjectId;  // the mesh, or the volume of most extinction at the point
    size_t index = 0;               // in scene.meshes or scene.volumes
    double distance = 0.0;          // along the ray from its origin, mm
    glm::dvec3 world{0.0};          // the point, world mm
    glm::dvec3 local{0.0};          // a mesh: the point in the mesh's own coordinates
    uint32_t triangle = 0;          // a mesh: the triangle hit
};

class ScenePicker {
public:
    // Keeps a reference to `scene`; build again after it changes. Throws
    // std::invalid_argument for a fraction outside (0, 1) or a floor outside [0, 1).
    ScenePicker(const Scene& scene, PickOptions options = {});
    ~ScenePicker();
    ScenePicker(const ScenePicker&) = delete;
    ScenePicker& operator=(const ScenePicker&) = delete;

    Pick pick(const Ray& ray) const;

private:
    struct Impl;
    Impl* impl_;
};

// One pick through the continuous pixel position of a width x height view.
Pick pickPixel(const Scene& scene, int width, int height, double pixelX, double pixelY, PickOptions options = {});

}  // namespace dovetail
