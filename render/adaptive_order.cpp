#include "render/adaptive_order.h"

#include <algorithm>
#include <cmath>

#include "render/shown_objects.h"
#include "render/triangle_bucketing.h"

namespace dovetail {

void AdaptiveOrder::order(const OrderingFrame& frame, SlabDrawList& drawList) {
    bsp_.bucketPieces(frame);
    measureOrderBounds(frame);
    const double tolerance = frame.settings.adaptiveTolerance;
    const SlabBuckets& storage = frame.storage.buckets();
    const std::vector<uint32_t>& toGlobal = frame.storage.translucentToGlobal();
    const uint32_t base = frame.meshes.baseTriangleCount();
    drawList.begin(frame.layout.bucketCount());
    for (int b = 0; b < frame.layout.bucketCount(); ++b) {
        const bool sorted = slabBounds_[b] > tolerance;
        if (sorted) ++frame.stats.slabsSorted;
        else frame.stats.largestUnsortedBound = std::max(frame.stats.largestUnsortedBound, slabBounds_[b]);
        const SlabBuckets& from = sorted ? bsp_.buckets() : storage;
        const uint32_t* entries = from.entries().data() + from.bucketBegin(b);
        for (uint32_t i = 0; i < from.bucketSize(b); ++i)
            drawList.entries.push_back(sorted ? base + entries[i] : toGlobal[entries[i]]);
        drawList.endBucket(b);
    }
}

// The paper's bound on the storage-order error of each slab: the sum over
// pairs of its triangles whose screen boxes overlap of a_i a_j |C_i - C_j|
// (largest channel), over the colours composited (order_bound.h; a mesh's
// band colours when it is coloured by bands): lit colours at the ends of their shading range [0.3, 1] (see polygon.frag),
// and with the slab correction on, rewritten by up to half a slab of medium.
void AdaptiveOrder::measureOrderBounds(const OrderingFrame& frame) {
    const Scene& scene = frame.scene;
    const SlabLayout& layout = frame.layout;
    const FrameView& view = frame.view;
    const int count = layout.bucketCount();
    slabBounds_.assign(count, 0.0);
    // The scalars the GPU can meet: its texture values 0 to 1, mapped. Read
    // each frame: visibility and opacity scales change without a new upload.
    scalarRanges_.clear();
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        glm::dvec2 map(frame.volumes.valueToScalar(i));
        scalarRanges_.push_back({std::min(map.y, map.x + map.y), std::max(map.y, map.x + map.y)});
    }
    const MediumBounds medium = mediumBounds(scene.volumes, scalarRanges_);
    double mediumOpacity = 0.0;
    if (frame.settings.attenuationCorrection && layout.sliceCount > 0) {
        // Ray length per unit depth, largest at the corners of the view.
        double perDepth = 1.0;
        if (!view.orthographic) {
            double tangent = std::tan(glm::radians(0.5 * scene.camera.fovDegrees));
            double aspect = static_cast<double>(view.width) / view.height;
            perDepth = std::sqrt(1.0 + tangent * tangent * (1.0 + aspect * aspect));
        }
        mediumOpacity = -std::expm1(-medium.extinction * 0.5 * layout.spacing * perDepth);
    }
    meshColors_.resize(scene.meshes.size());
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        // A mesh coloured by bands composites its band colours, not its own.
        const VertexBands* bands = frame.meshes.bandsOf(m);
        const ColorRange shaded = bands ? bandedRange(scene.meshes[m], bands->colors) : shadedRange(scene.meshes[m]);
        meshColors_[m] = correctedRange(shaded, medium, mediumOpacity);
    }
    // Screen boxes of the storage-order triangles, in NDC.
    const std::vector<glm::vec3>& positions = frame.meshes.positions();
    const size_t triangles = frame.storage.translucentToGlobal().size();
    screenBoxes_.resize(triangles);
    triangleMesh_.resize(triangles);
    for (size_t m = 0, k = 0; m < scene.meshes.size(); ++m) {
        if (!scene.meshes[m].translucent() || !drawn(scene.meshes[m])) continue;
        glm::dmat4 clipFromMesh = view.projection * frame.storage.eyeFromMesh(m);
        uint32_t first = frame.meshes.firstTriangle(m);
        for (uint32_t t = first; t < first + frame.meshes.triangleCount(m); ++t, ++k) {
            glm::vec4 box(1e30f, 1e30f, -1e30f, -1e30f);
            for (int c = 0; c < 3; ++c) {
                glm::dvec4 clip = clipFromMesh * glm::dvec4(glm::dvec3(positions[3 * t + c]), 1.0);
                if (clip.w <= 0) {
                    box = glm::vec4(-1e30f, -1e30f, 1e30f, 1e30f);  // crosses the eye plane: anywhere
                    break;
                }
                glm::vec2 p(clip.x / clip.w, clip.y / clip.w);
                box = glm::vec4(glm::min(glm::vec2(box), p), glm::max(glm::vec2(box.z, box.w), p));
            }
            screenBoxes_[k] = box;
            triangleMesh_[k] = static_cast<uint32_t>(m);
        }
    }
    auto boundOf = [&](uint32_t i, uint32_t j) {
        const uint32_t a = triangleMesh_[i], b = triangleMesh_[j];
        return pairBound(scene.meshes[a].color.a, meshColors_[a], scene.meshes[b].color.a, meshColors_[b]);
    };
    const double tolerance = frame.settings.adaptiveTolerance;
    const SlabBuckets& buckets = frame.storage.buckets();
    for (int b = 0; b < count; ++b) {
        const uint32_t* entries = buckets.entries().data() + buckets.bucketBegin(b);
        uint32_t size = buckets.bucketSize(b);
        // Sweep along x: only pairs whose x ranges overlap are tested.
        sweep_.assign(entries, entries + size);
        std::sort(sweep_.begin(), sweep_.end(), [&](uint32_t i, uint32_t j) { return screenBoxes_[i].x < screenBoxes_[j].x; });
        double bound = 0.0;
        for (size_t i = 0; i < sweep_.size() && bound <= tolerance; ++i) {
            const glm::vec4& bi = screenBoxes_[sweep_[i]];
            for (size_t j = i + 1; j < sweep_.size() && screenBoxes_[sweep_[j]].x <= bi.z; ++j) {
                const glm::vec4& bj = screenBoxes_[sweep_[j]];
                if (bj.y > bi.w || bj.w < bi.y) continue;
                bound += boundOf(sweep_[i], sweep_[j]);
                if (bound > tolerance) break;
            }
        }
        slabBounds_[b] = bound;
    }
}

}  // namespace dovetail
