#include "planning/scalpel_path.h"

#include <cmath>
#include <stdexcept>

#include "scene/scene_objects.h"

namespace dovetail {
namespace {

// Bisection steps refining the first depth under the margin: 2^-30 of a
// sample interval.
constexpr int kRefineSteps = 30;
constexpr double kBladeSampling = 0.25;  // mm: the most the blade's sampling bound may be

}  // namespace

double pathLength(const ScalpelPath& path) { return glm::length(path.target - path.entry); }

glm::dmat4 scalpelPose(const ScalpelPath& path, double depth) {
    double length = pathLength(path);
    if (!(length > 0)) throw std::invalid_argument("scalpel path: the entry is the target");
    glm::dvec3 along = (path.target - path.entry) / length;
    glm::dvec3 x = -along;  // the handle behind the tip
    glm::dvec3 reference = std::abs(along.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    glm::dvec3 y = glm::normalize(reference - glm::dot(reference, x) * x);
    glm::dvec3 z = glm::cross(x, y);
    glm::dmat4 pose(1.0);
    pose[0] = glm::dvec4(x, 0.0);
    pose[1] = glm::dvec4(y, 0.0);
    pose[2] = glm::dvec4(z, 0.0);
    pose[3] = glm::dvec4(path.entry + depth * along, 1.0);
    return pose;
}

PathProfile clearanceProfile(const Scene& scene, const ScalpelPath& path, ClearanceCache& cache) {
    const Mesh* blade = findMesh(scene, path.mesh);
    if (!blade) throw std::invalid_argument("scalpel path: no mesh has the id " + std::to_string(path.mesh));
    const Volume* volume = path.structure.isVolume() ? findVolume(scene, path.structure.object) : nullptr;
    const Mesh* structure = path.structure.isVolume() ? nullptr : findMesh(scene, path.structure.object);
    if (!volume && !structure)
        throw std::invalid_argument("scalpel path: no " + std::string(path.structure.isVolume() ? "volume" : "mesh") +
                                    " has the id " + std::to_string(path.structure.object));
    if (path.profileSamples < 2) throw std::invalid_argument("scalpel path: fewer than 2 profile samples");
    double sampling = kBladeSampling;

    Mesh placed = *blade;
    auto measure = [&](double depth) {
        placed.transform = scalpelPose(path, depth);
        ClearanceResult result = volume ? cache.toVolume(placed, *volume, *path.structure.threshold, {}, sampling)
                                        : cache.toMesh(placed, *structure, {}, sampling);
        return result;
    };
    PathProfile profile;
    double length = pathLength(path);
    for (int k = 0; k < path.profileSamples; ++k) {
        double depth = length * k / (path.profileSamples - 1);
        ClearanceResult result = measure(depth);
        if (!result.found) return profile;  // an empty structure: no profile
        profile.samples.push_back({depth, result.minimum, result.meshPoint, result.structurePoint});
        profile.samplingBound = result.samplingBound;
        profile.structureBound = result.structureBound;
    }
    for (size_t k = 0; k < profile.samples.size(); ++k) {
        if (profile.samples[k].distance >= path.margin) continue;
        if (k == 0) {
            profile.firstDepthUnderMargin = 0.0;
            break;
        }
        double above = profile.samples[k - 1].depth, below = profile.samples[k].depth;
        for (int step = 0; step < kRefineSteps; ++step) {
            double middle = 0.5 * (above + below);
            (measure(middle).minimum < path.margin ? below : above) = middle;
        }
        profile.firstDepthUnderMargin = below;
        break;
    }
    return profile;
}

}  // namespace dovetail
