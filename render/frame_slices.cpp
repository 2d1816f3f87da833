#include "render/frame_slices.h"

#include <algorithm>
#include <limits>

#include "render/shown_objects.h"

namespace dovetail {

void FrameSlices::setScene(const Scene& scene) {
    bricksVolume_ = -1;
    int contributing = -1, contributingCount = 0;
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (contributes(scene.volumes[v])) contributing = static_cast<int>(v), ++contributingCount;
    if (contributingCount == 1) classifyBricks(scene, contributing);
}

void FrameSlices::transferFunctionsChanged(const Scene& scene) {
    if (bricksVolume_ >= 0) bricks_.classify(scene.volumes[bricksVolume_].transfer);
}

// Builds (when it holds another volume) and classifies the bricks of `volume`.
void FrameSlices::classifyBricks(const Scene& scene, int volume) {
    if (bricksVolume_ != volume) bricks_.build(scene.volumes[volume]);
    bricksVolume_ = volume;
    bricks_.classify(scene.volumes[volume].transfer);
}

void FrameSlices::build(const Scene& scene, const FrameView& view, int sliceCount, bool preintegrated) {
    // Only the volumes that contribute set the slices (shown_objects.h).
    contributing_.clear();
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (contributes(scene.volumes[v])) contributing_.push_back(v);
    if (contributing_.empty()) {
        layout_.rebuild(0.0, 0.0, 0);
        return;
    }
    double low = std::numeric_limits<double>::max(), high = -low;
    for (size_t v : contributing_)
        for (const glm::dvec3& corner : scene.volumes[v].worldCorners()) {
            double d = view.depth(corner);
            low = std::min(low, d);
            high = std::max(high, d);
        }
    // A camera inside the volumes sees only what lies beyond the near plane.
    double front = view.orthographic ? low : std::max(low, view.nearDepth * (1.0 + 1e-6));
    layout_.rebuild(front, high, sliceCount);

    // The proxy box, in the first contributing volume's index space.
    const Volume& first = scene.volumes[contributing_[0]];
    glm::dvec3 boxLow = glm::dvec3(-0.5), boxHigh = glm::dvec3(first.dims) - 0.5;
    bool visible = true;
    if (contributing_.size() == 1) {
        // One volume: the box around its visible bricks. (One cell per brick
        // skips more empty space but multiplies the slice triangles; on
        // llvmpipe that measured twice as slow, docs/design.md.)
        if (bricksVolume_ != static_cast<int>(contributing_[0])) classifyBricks(scene, static_cast<int>(contributing_[0]));
        visible = bricks_.visibleBounds(first.dims, boxLow, boxHigh);
    } else {
        // Several volumes: the first one's box, grown to hold every other.
        glm::dmat4 worldToIndex = glm::inverse(first.indexToWorld());
        for (size_t k = 1; k < contributing_.size(); ++k)
            for (const glm::dvec3& corner : scene.volumes[contributing_[k]].worldCorners()) {
                glm::dvec3 index(worldToIndex * glm::dvec4(corner, 1.0));
                boxLow = glm::min(boxLow, index);
                boxHigh = glm::max(boxHigh, index);
            }
    }
    glm::dmat4 indexToWorld = first.indexToWorld();
    if (preintegrated && visible)
        for (int axis = 0; axis < 3; ++axis) {
            double margin = 0.5 * layout_.spacing / glm::length(glm::dvec3(indexToWorld[axis]));  // index units
            boxLow[axis] -= margin;
            boxHigh[axis] += margin;
        }
    glm::dmat4 eyeFromIndex = view.eyeFromWorld * indexToWorld;
    BoxCorners eyeCorners;
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 index((i & 1) ? boxHigh.x : boxLow.x, (i & 2) ? boxHigh.y : boxLow.y,
                         (i & 4) ? boxHigh.z : boxLow.z);
        eyeCorners[i] = glm::dvec3(eyeFromIndex * glm::dvec4(index, 1.0));
    }
    polygons_.build(layout_, eyeCorners, visible);
}

}  // namespace dovetail
