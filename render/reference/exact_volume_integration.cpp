#include "render/reference/exact_volume_integration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/shown_objects.h"

namespace dovetail {

// The exact step, from the volumes alone (not the slices): samples a
// fraction of the smallest voxel apart, refined where the transfer
// function is steep over the data (integrateStep).
ExactVolumeIntegration::ExactVolumeIntegration(const std::vector<Volume>& volumes, double stepFraction,
                                               double transmittanceCutoff, bool shadedColours)
    : volumes_(volumes), transmittanceCutoff_(transmittanceCutoff) {
    double voxel = std::numeric_limits<double>::max();
    for (const Volume& volume : volumes) {
        worldToIndex_.push_back(glm::inverse(volume.indexToWorld()));
        normalToWorld_.push_back(glm::transpose(glm::inverse(glm::dmat3(volume.transform))));
        normals_.push_back(volume.shading.enabled && shadedColours ? shadingNormals(volume) : ShadingNormals{});
        anyShaded_ = anyShaded_ || volume.shading.enabled;
        glm::dmat3 axes(volume.indexToWorld());
        for (int a = 0; a < 3; ++a) voxel = std::min(voxel, glm::length(axes[a]));
        double narrowest = std::numeric_limits<double>::infinity();
        const std::vector<TransferPoint>& points = volume.transfer.points;
        for (size_t j = 1; j < points.size(); ++j)
            if (points[j].rgba != points[j - 1].rgba)
                narrowest = std::min(narrowest, points[j].scalar - points[j - 1].scalar);
        scalarStep_.push_back(stepFraction * narrowest);
    }
    exactStep_ = 2 * stepFraction * voxel;  // a step is two halves
    opticalDepthStep_ = stepFraction * kOpticalDepthPerFraction;
}

VolumeOnRay ExactVolumeIntegration::onRay(size_t i, const glm::dvec3& origin, const glm::dvec3& direction,
                                          double tNear, double tFar) const {
    const Volume& volume = volumes_[i];
    VolumeOnRay r;
    r.origin = glm::dvec3(worldToIndex_[i] * glm::dvec4(origin, 1.0));
    r.direction = glm::dvec3(worldToIndex_[i] * glm::dvec4(direction, 0.0));
    r.tEnter = tNear;
    r.tExit = tFar;
    r.towardEye = -glm::normalize(direction);
    if (!contributes(volume)) r.tEnter = r.tExit + 1;  // never entered: the ray meets no medium of it
    for (int a = 0; a < 3; ++a) {
        double low = -0.5, high = volume.dims[a] - 0.5;
        if (std::abs(r.direction[a]) < 1e-300) {
            if (r.origin[a] < low || r.origin[a] > high) r.tEnter = r.tExit + 1;
            continue;
        }
        double t0 = (low - r.origin[a]) / r.direction[a], t1 = (high - r.origin[a]) / r.direction[a];
        if (t0 > t1) std::swap(t0, t1);
        r.tEnter = std::max(r.tEnter, t0);
        r.tExit = std::min(r.tExit, t1);
    }
    return r;
}

void ExactVolumeIntegration::onRay(const glm::dvec3& origin, const glm::dvec3& direction, double tNear, double tFar,
                                   VolumeOnRay* out) const {
    for (size_t i = 0; i < volumes_.size(); ++i) out[i] = onRay(i, origin, direction, tNear, tFar);
}

double ExactVolumeIntegration::extinction(const VolumeOnRay* volumes, size_t i, double t) const {
    if (!(t >= volumes[i].tEnter && t <= volumes[i].tExit)) return 0.0;
    const Volume& volume = volumes_[i];
    glm::dvec3 index = glm::clamp(volumes[i].origin + volumes[i].direction * t, glm::dvec3(-0.5),
                                  glm::dvec3(volume.dims) - 0.5);
    bool inside = false;
    glm::dvec4 rgba = volume.transfer.evaluate(volume.sampleIndex(index, inside));
    return extinctionFromOpacity(rgba.a, volume.transfer.unitDistance) * extinctionScale(volume);
}

// The medium at t of the volumes present on the piece of ray being
// integrated, their positions held to their bounds (the piece's ends lie
// on bounds, within rounding).
ExactVolumeIntegration::MediumSample ExactVolumeIntegration::sampleAt(const VolumeOnRay* volumes, const bool* present,
                                                                      double t) const {
    MediumSample sample;
    sample.t = t;
    for (size_t i = 0; i < volumes_.size(); ++i) {
        if (!present[i]) continue;
        const Volume& volume = volumes_[i];
        glm::dvec3 index = glm::clamp(volumes[i].origin + volumes[i].direction * t, glm::dvec3(-0.5),
                                      glm::dvec3(volume.dims) - 0.5);
        bool inside = false;
        sample.scalars[i] = volume.sampleIndex(index, inside);
        glm::dvec4 rgba = volume.transfer.evaluate(sample.scalars[i]);
        double sigma = extinctionFromOpacity(rgba.a, volume.transfer.unitDistance) * extinctionScale(volume);
        sample.sigma += sigma;
        sample.emission += sigma * (sigma > 0 ? emittedColor(volumes[i], i, index, glm::dvec3(rgba)) : glm::dvec3(rgba));
    }
    return sample;
}

glm::dvec3 ExactVolumeIntegration::emittedColor(const VolumeOnRay& ray, size_t i, const glm::dvec3& index,
                                                const glm::dvec3& rgb) const {
    const Volume& volume = volumes_[i];
    if (!volume.shading.enabled || normals_[i].rgba.empty()) return rgb;
    glm::dvec4 normal = sampleShadingNormal(normals_[i], index);
    return shadeEmission(volume.shading, rgb, normal.w, normalToWorld_[i] * glm::dvec3(normal), ray.towardEye);
}

// Exact: cut at every volume's entry and exit (where the medium jumps),
// then equal steps no longer than exactStep_, refined where needed.
void ExactVolumeIntegration::integrate(const VolumeOnRay* volumes, double t0, double t1, glm::dvec3& color,
                                       double& transmittance, Stop* stop) const {
    const size_t count = volumes_.size();
    double cuts[2 * kMaxVolumes + 2];
    size_t cutCount = 0;
    cuts[cutCount++] = t0;
    for (size_t i = 0; i < count; ++i)
        for (double cut : {volumes[i].tEnter, volumes[i].tExit})
            if (volumes[i].tEnter < volumes[i].tExit && cut > t0 && cut < t1) cuts[cutCount++] = cut;
    cuts[cutCount++] = t1;
    std::sort(cuts, cuts + cutCount);
    bool present[kMaxVolumes];
    for (size_t c = 0; c + 1 < cutCount; ++c) {
        const double a = cuts[c], b = cuts[c + 1];
        if (!(b > a)) continue;
        bool any = false;
        for (size_t i = 0; i < count; ++i) {
            double middle = 0.5 * (a + b);
            present[i] = middle >= volumes[i].tEnter && middle <= volumes[i].tExit;
            any = any || present[i];
        }
        if (!any) continue;
        const int steps = std::max(1, static_cast<int>(std::ceil((b - a) / exactStep_)));
        MediumSample start = sampleAt(volumes, present, a);
        for (int k = 0; k < steps; ++k) {
            MediumSample end = sampleAt(volumes, present, k + 1 == steps ? b : a + (k + 1) * (b - a) / steps);
            if (!integrateStep(volumes, present, start, end, 0, color, transmittance, stop)) return;
            start = end;
        }
    }
}

// One step, halved (front half first) while the trapezoid rule and the
// midpoint rule disagree on its optical depth by more than
// opticalDepthStep_ (the integrand curves or jumps inside it: where the
// opacity nears 1, extinction is steeper than any segment width says), or
// a volume's scalar changes across a half by more than its scalarStep_ (a
// fraction of the transfer function's narrowest segment: steep data meets
// every segment). A leaf is composited as two homogeneous halves with the
// means of their ends' extinction and emission (the trapezoid rule, second
// order). False once the ray is opaque or has reached the stop.
bool ExactVolumeIntegration::integrateStep(const VolumeOnRay* volumes, const bool* present, const MediumSample& start,
                                           const MediumSample& end, int depth, glm::dvec3& color,
                                           double& transmittance, Stop* stop) const {
    const size_t count = volumes_.size();
    const double length = end.t - start.t;
    const MediumSample middle = sampleAt(volumes, present, 0.5 * (start.t + end.t));
    bool refine = std::abs(middle.sigma - 0.5 * (start.sigma + end.sigma)) * length > opticalDepthStep_;
    // Shaded, the colour no longer follows the extinction: the emission's
    // trapezoid and midpoint integrals must agree to the same tolerance.
    for (int c = 0; c < 3 && anyShaded_ && !refine; ++c)
        refine = std::abs(middle.emission[c] - 0.5 * (start.emission[c] + end.emission[c])) * length > opticalDepthStep_;
    for (size_t i = 0; i < count && !refine; ++i)
        refine = present[i] && std::max(std::abs(middle.scalars[i] - start.scalars[i]),
                                        std::abs(end.scalars[i] - middle.scalars[i])) > scalarStep_[i];
    if (refine && depth < kDeepestHalving)
        return integrateStep(volumes, present, start, middle, depth + 1, color, transmittance, stop) &&
               integrateStep(volumes, present, middle, end, depth + 1, color, transmittance, stop);
    for (const auto& [a, b] : {std::pair{&start, &middle}, std::pair{&middle, &end}}) {
        const double sigma = 0.5 * (a->sigma + b->sigma);
        if (sigma <= 0) continue;
        double alpha = -std::expm1(-sigma * 0.5 * length);
        if (stop && transmittance * (1.0 - alpha) <= stop->transmittance) {
            // Homogeneous in the half: T(s) = T exp(-sigma s) reaches the stop at s.
            const double s = std::max(0.0, std::log(transmittance / stop->transmittance) / sigma);
            stop->t = a->t + s;
            color += transmittance * 0.5 * (a->emission + b->emission) / sigma * -std::expm1(-sigma * s);
            transmittance = stop->transmittance;
            return false;
        }
        color += transmittance * 0.5 * (a->emission + b->emission) / sigma * alpha;
        transmittance *= 1.0 - alpha;
    }
    return transmittance >= transmittanceCutoff_;
}

}  // namespace dovetail
