#pragma once
// The exact reference's volume integration along one ray, GL-free, shared by
// the CPU reference renderer (reference_renderer.h, exact mode) and picking
// (planning/picking.h), so that a pick finds the opacity the reference
// composites: samples a fraction of the smallest voxel apart, refined where
// the transfer function is steep over the data or the medium curves, each
// leaf composited as two homogeneous halves (the trapezoid rule).
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"
#include "scene/shading_normals.h"

namespace dovetail {

// One volume seen along a ray, in its index space.
struct VolumeOnRay {
    glm::dvec3 origin, direction;  // index coordinates at t = 0 and per unit t
    double tEnter, tExit;          // tEnter > tExit: the ray meets no medium of it
    glm::dvec3 towardEye{0.0};     // world, unit: the headlight's direction (shading)
};

class ExactVolumeIntegration {
public:
    // `stepFraction`: the step, as a fraction of the smallest voxel (halving
    // it halves every step and tolerance). Rays stop once the transmittance is
    // under `transmittanceCutoff`. Keeps a reference to `volumes`. Without
    // `shadedColours` the shaded volumes' colours are left unshaded (for
    // picking, which reads only the opacity: it spares the normals' set-up).
    ExactVolumeIntegration(const std::vector<Volume>& volumes, double stepFraction, double transmittanceCutoff,
                           bool shadedColours = true);

    // Volume i along the ray (unit direction, world), within [tNear, tFar].
    VolumeOnRay onRay(size_t i, const glm::dvec3& origin, const glm::dvec3& direction, double tNear,
                      double tFar) const;
    // Every volume along the ray, into `out` (kMaxVolumes entries).
    void onRay(const glm::dvec3& origin, const glm::dvec3& direction, double tNear, double tFar,
               VolumeOnRay* out) const;

    // Where the transmittance first falls to `transmittance`, if it does.
    struct Stop {
        double transmittance = 0.5;
        std::optional<double> t;  // set when reached
    };
    // Composites the medium over [t0, t1), front to back, into `color` and
    // `transmittance`. With a stop, ends where the transmittance reaches it,
    // inside the homogeneous half step where it does (Beer-Lambert there).
    void integrate(const VolumeOnRay* volumes, double t0, double t1, glm::dvec3& color, double& transmittance,
                   Stop* stop = nullptr) const;

    // Extinction per mm of volume i at ray parameter t (0 outside it).
    double extinction(const VolumeOnRay* volumes, size_t i, double t) const;

    // The colour volume i emits at `index` (its transfer function's `rgb`
    // there), shaded by its gradient when its shading is on (scene/volume_shading.h).
    glm::dvec3 emittedColor(const VolumeOnRay& ray, size_t i, const glm::dvec3& index, const glm::dvec3& rgb) const;

private:
    struct MediumSample {
        double t = 0, sigma = 0;
        glm::dvec3 emission{0.0};
        double scalars[kMaxVolumes];
    };
    MediumSample sampleAt(const VolumeOnRay* volumes, const bool* present, double t) const;
    bool integrateStep(const VolumeOnRay* volumes, const bool* present, const MediumSample& start,
                       const MediumSample& end, int depth, glm::dvec3& color, double& transmittance,
                       Stop* stop) const;

    const std::vector<Volume>& volumes_;
    std::vector<glm::dmat4> worldToIndex_;
    double transmittanceCutoff_;
    // The longest step, in mm along the ray (two samples apart); the most
    // scalar change per volume across a half step, and the most disagreement
    // of the trapezoid and midpoint optical depths of a step, before it is
    // halved, at most kDeepestHalving times (at the default fraction, from a
    // quarter voxel down to 1/16384 voxel).
    static constexpr double kOpticalDepthPerFraction = 1e-3;
    static constexpr int kDeepestHalving = 12;
    double exactStep_ = 1, opticalDepthStep_ = 1e-3;
    std::vector<double> scalarStep_;
    // Shading: each shaded volume's stored normals (empty for the others) and
    // their way from local axes to world (the inverse transpose of the
    // placement); whether any is shaded (then a step is also halved while the
    // emission curves, integrateStep).
    std::vector<ShadingNormals> normals_;
    std::vector<glm::dmat3> normalToWorld_;
    bool anyShaded_ = false;
};

}  // namespace dovetail
