#include "tests/render/reference_comparison.h"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "render/sample_positions.h"
#include "scene/camera.h"
#include "scene/transfer_function.h"

namespace dovetail::testing {

double floatBound(const Scene& scene) { return scene.render.slices * std::ldexp(1.0, -22) + 1e-4; }

// The slab reference at the GL context's sample positions (the context must be current).
ReferenceOptions slabReferenceOptions(const Scene& scene) {
    ReferenceOptions options;
    options.mode = ReferenceMode::Slab;
    options.samplePositions = querySamplePattern(scene.render.msaa).positions;
    return options;
}

std::vector<bool> coverageAmbiguous(const Scene& scene, const Image& reference) {
    std::vector<bool> ambiguous(reference.pixels.size(), false);
    const double d = 1.0 / 128;
    for (glm::dvec2 shift : {glm::dvec2(d, d), glm::dvec2(-d, d), glm::dvec2(d, -d), glm::dvec2(-d, -d)}) {
        ReferenceOptions options = slabReferenceOptions(scene);
        options.sampleOffset = shift;
        Image moved = renderReference(scene, options);
        for (size_t i = 0; i < moved.pixels.size(); ++i)
            if (glm::length(glm::dvec3(moved.pixels[i] - reference.pixels[i])) > 1e-3) ambiguous[i] = true;
    }
    return ambiguous;
}

std::vector<bool> stepsWithin(const Scene& scene, const Image& reference, double threshold) {
    std::vector<bool> steps(reference.pixels.size(), false);
    const double d = 1.0 / 128;
    for (glm::dvec2 diagonal : {glm::dvec2(d, d), glm::dvec2(-d, d)}) {
        ReferenceOptions options = slabReferenceOptions(scene);
        options.sampleOffset = diagonal;
        Image ahead = renderReference(scene, options);
        options.sampleOffset = -diagonal;
        Image behind = renderReference(scene, options);
        for (size_t i = 0; i < reference.pixels.size(); ++i)
            for (int c = 0; c < 3; ++c)
                if (std::abs(double(ahead.pixels[i][c]) + behind.pixels[i][c] - 2.0 * reference.pixels[i][c]) > threshold)
                    steps[i] = true;
    }
    return steps;
}

double worstErrorOutside(const Image& gl, const Image& reference, const std::vector<bool>& left, size_t& excluded,
                         size_t* over1) {
    double worst = 0.0;
    excluded = 0;
    for (size_t i = 0; i < gl.pixels.size(); ++i) {
        if (left[i]) {
            ++excluded;
            continue;
        }
        double e = 0.0;
        for (int c = 0; c < 3; ++c) e = std::max(e, double(std::abs(gl.pixels[i][c] - reference.pixels[i][c])));
        worst = std::max(worst, e);
        if (over1 && e > 1.0 / 255) ++*over1;
    }
    return worst;
}

double worstDefinedErrorOf(const Scene& scene, const Image& gl, size_t& excluded, size_t* over1) {
    Image reference = renderReference(scene, slabReferenceOptions(scene));
    return worstErrorOutside(gl, reference, coverageAmbiguous(scene, reference), excluded, over1);
}

// The longest ray per unit of eye depth in the image: 1 / cos of the corner ray.
double longestRayPerDepth(const Scene& scene) {
    if (scene.camera.projection == Projection::Orthographic) return 1.0;
    double tanHalf = std::tan(glm::radians(scene.camera.fovDegrees) * 0.5);
    double aspect = double(scene.render.width) / scene.render.height;
    return std::sqrt(1.0 + tanHalf * tanHalf * (1.0 + aspect * aspect));
}

// At most the slab spacing: the volumes' whole depth range over the slice
// count (the near plane can only shorten it).
double largestSlabSpacing(const Scene& scene) {
    EyeFrame frame = eyeFrame(scene.camera);
    double low = 1e300, high = -1e300;
    for (const Volume& volume : scene.volumes)
        for (const glm::dvec3& corner : volume.worldCorners()) {
            low = std::min(low, frame.depth(corner));
            high = std::max(high, frame.depth(corner));
        }
    return (high - low) / scene.render.slices;
}

// Storage order's error bound with lighting and the correction: the paper's
// a_i a_j |C_i - C_j| over every pair of translucent layers one ray can meet
// (`layers` per mesh: 2 for a convex mesh), with the colours a layer can
// take. Lit, a channel lies in [0.3, 1] times the mesh's (the headlight,
// 0.3 + 0.7 |n . v|). Corrected, the layer's colour moves by a_m (e - C) in
// front of the far slice and by a_m (C - e) / (1 - a_m) behind the near one
// (docs/design.md), so by at most s = a_m / (1 - a_m) for colours in [0, 1],
// a_m the opacity of half a slab of the densest medium along the longest ray.
double storageOrderBound(const Scene& scene, const std::vector<int>& layers) {
    double shift = 0.0;
    if (scene.render.attenuationCorrection && !scene.volumes.empty()) {
        double sigma = 0.0;  // overlapping volumes' extinctions add
        for (const Volume& volume : scene.volumes) {
            double densest = 0.0;
            for (const TransferPoint& point : volume.transfer.points)
                densest = std::max(densest, extinctionFromOpacity(point.rgba.a, volume.transfer.unitDistance));
            sigma += densest;
        }
        double alphaMedium = -std::expm1(-sigma * 0.5 * largestSlabSpacing(scene) * longestRayPerDepth(scene));
        shift = alphaMedium / (1.0 - alphaMedium);
    }
    struct Layer {
        double alpha;
        glm::dvec3 low, high;
    };
    std::vector<Layer> all;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        if (!mesh.translucent()) continue;
        glm::dvec3 color(mesh.color);
        for (int l = 0; l < layers.at(m); ++l) all.push_back({mesh.color.a, mesh.lit ? 0.3 * color : color, color});
    }
    double bound = 0.0;
    for (size_t i = 0; i < all.size(); ++i)
        for (size_t j = i + 1; j < all.size(); ++j) {
            double difference = 0.0;
            for (int c = 0; c < 3; ++c)
                difference = std::max({difference, all[i].high[c] - all[j].low[c], all[j].high[c] - all[i].low[c]});
            bound += all[i].alpha * all[j].alpha * (difference + 2.0 * shift);
        }
    return bound;
}

}  // namespace dovetail::testing
