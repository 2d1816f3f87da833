#include "planning/picking.h"

#include <limits>
#include <stdexcept>
#include <vector>

#include "geometry/triangle_bvh.h"
#include "render/reference/exact_volume_integration.h"
#include "render/shown_objects.h"

namespace dovetail {

struct ScenePicker::Impl {
    const Scene& scene;
    PickOptions options;
    ExactVolumeIntegration integration;
    std::vector<glm::dvec3> worldVertices;
    std::vector<uint32_t> triangleMesh, meshTriangle;  // per BVH triangle: its mesh, its index in it
    TriangleBvh bvh;

    Impl(const Scene& s, PickOptions o)
        // No ray is cut off early: the stop ends it. Opacity only: no shaded colours.
        : scene(s), options(o), integration(s.volumes, o.stepFraction, 0.0, false) {
        for (size_t m = 0; m < scene.meshes.size(); ++m) {
            const Mesh& mesh = scene.meshes[m];
            if (!drawn(mesh) || !options.meshes) continue;
            if (options.onlyMesh != kNoObjectId && mesh.id != options.onlyMesh) continue;
            for (size_t t = 0; t < mesh.triangleCount(); ++t) {
                for (int c = 0; c < 3; ++c)
                    worldVertices.push_back(glm::dvec3(mesh.transform * glm::dvec4(mesh.positions[3 * t + c], 1.0)));
                triangleMesh.push_back(uint32_t(m));
                meshTriangle.push_back(uint32_t(t));
            }
        }
        bvh.build(worldVertices);
    }
};

ScenePicker::ScenePicker(const Scene& scene, PickOptions options) {
    if (!(options.surfaceFraction > 0.0 && options.surfaceFraction < 1.0))
        throw std::invalid_argument("picking: the surface fraction must be in (0, 1), not " +
                                    std::to_string(options.surfaceFraction));
    if (!(options.airOpacity >= 0.0 && options.airOpacity < 1.0))
        throw std::invalid_argument("picking: the air opacity must be in [0, 1), not " +
                                    std::to_string(options.airOpacity));
    if (scene.volumes.size() > kMaxVolumes)
        throw std::invalid_argument("picking: a scene holds at most " + std::to_string(kMaxVolumes) + " volumes");
    impl_ = new Impl(scene, options);
}

ScenePicker::~ScenePicker() { delete impl_; }

Pick ScenePicker::pick(const Ray& ray) const {
    const Impl& impl = *impl_;
    Pick pick;
    const double far = std::numeric_limits<double>::max();
    std::vector<RayHit> hits;
    impl.bvh.intersectAll(ray.origin, ray.direction, 0.0, far, hits);
    const RayHit* nearest = nullptr;
    for (const RayHit& hit : hits)
        if (!nearest || hit.t < nearest->t) nearest = &hit;
    const double meshDistance = nearest ? nearest->t : far;

    // The volumes up to the mesh: a volume point in front of it wins.
    VolumeOnRay volumes[kMaxVolumes];
    impl.integration.onRay(ray.origin, ray.direction, 0.0, meshDistance, volumes);
    ExactVolumeIntegration::Stop stop;
    double end = meshDistance;
    if (!nearest) {  // integrate to where the last volume ends
        end = 0.0;
        for (size_t i = 0; i < impl.scene.volumes.size(); ++i)
            if (volumes[i].tEnter <= volumes[i].tExit) end = std::max(end, volumes[i].tExit);
    }
    if (impl.options.volumes && !impl.scene.volumes.empty() && end > 0.0) {
        // The ray's total: a mesh hit ends it opaque (it is picked whatever its
        // alpha); without one, what the volumes accumulate through.
        double total = 1.0;
        if (!nearest) {
            glm::dvec3 color(0.0);
            double transmittance = 1.0;
            impl.integration.integrate(volumes, 0.0, end, color, transmittance);
            total = 1.0 - transmittance;
        }
        if (nearest || (total > 0.0 && total >= impl.options.airOpacity)) {
            stop.transmittance = 1.0 - impl.options.surfaceFraction * total;
            glm::dvec3 color(0.0);
            double transmittance = 1.0;
            impl.integration.integrate(volumes, 0.0, end, color, transmittance, &stop);
        }
    }
    if (stop.t) {
        pick.kind = PickedKind::Volume;
        pick.distance = *stop.t;
        pick.world = ray.at(*stop.t);
        double most = -1.0;
        for (size_t i = 0; i < impl.scene.volumes.size(); ++i) {
            double sigma = impl.integration.extinction(volumes, i, *stop.t);
            if (sigma > most) {
                most = sigma;
                pick.index = i;
            }
        }
        pick.object = impl.scene.volumes[pick.index].id;
        pick.local = glm::dvec3(glm::inverse(impl.scene.volumes[pick.index].transform) * glm::dvec4(pick.world, 1.0));
        return pick;
    }
    if (nearest) {
        const Mesh& mesh = impl.scene.meshes[impl.triangleMesh[nearest->triangle]];
        const size_t t = impl.meshTriangle[nearest->triangle];
        pick.kind = PickedKind::Mesh;
        pick.index = impl.triangleMesh[nearest->triangle];
        pick.object = mesh.id;
        pick.triangle = uint32_t(t);
        pick.distance = nearest->t;
        pick.world = ray.at(nearest->t);
        // From the barycentric weights on the mesh's own vertices: exact in
        // its frame, whatever the transform's rounding.
        pick.local = (1.0 - nearest->u - nearest->v) * mesh.positions[3 * t] + nearest->u * mesh.positions[3 * t + 1] +
                     nearest->v * mesh.positions[3 * t + 2];
    }
    return pick;
}

Pick pickPixel(const Scene& scene, int width, int height, double pixelX, double pixelY, PickOptions options) {
    return ScenePicker(scene, options).pick(pixelRay(scene.camera, width, height, pixelX, pixelY));
}

}  // namespace dovetail
