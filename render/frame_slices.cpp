#include "render/frame_slices.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/shown_objects.h"

namespace dovetail {

void FrameSlices::setScene(const Scene& scene) {
    bricks_.assign(scene.volumes.size(), BrickOccupancy());
    classified_.assign(scene.volumes.size(), 0);
    int contributing = -1, contributingCount = 0;
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (contributes(scene.volumes[v])) contributing = static_cast<int>(v), ++contributingCount;
    if (contributingCount == 1) classifyBricks(scene, contributing);
}

void FrameSlices::transferFunctionsChanged(const Scene& scene) {
    for (size_t v = 0; v < classified_.size() && v < scene.volumes.size(); ++v)
        if (classified_[v]) bricks_[v].classify(scene.volumes[v].transfer);
}

// Builds (the first time) and classifies the bricks of `volume`.
void FrameSlices::classifyBricks(const Scene& scene, int volume) {
    if (bricks_.size() != scene.volumes.size()) {
        bricks_.assign(scene.volumes.size(), BrickOccupancy());
        classified_.assign(scene.volumes.size(), 0);
    }
    if (classified_[volume]) return;
    bricks_[volume].build(scene.volumes[volume]);
    bricks_[volume].classify(scene.volumes[volume].transfer);
    classified_[volume] = 1;
}

// The contributing volumes have the same voxels' places: their bricks are the same boxes.
bool FrameSlices::contributingShareGrid(const Scene& scene) const {
    const Volume& first = scene.volumes[contributing_[0]];
    for (size_t v : contributing_)
        if (scene.volumes[v].dims != first.dims || scene.volumes[v].indexToWorld() != first.indexToWorld()) return false;
    return true;
}

void FrameSlices::build(const Scene& scene, const FrameView& view, int sliceCount, bool preintegrated,
                        bool skipEmptySpace) {
    skipping_ = false;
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
        // One volume: the box around its visible bricks.
        classifyBricks(scene, static_cast<int>(contributing_[0]));
        visible = bricks_[contributing_[0]].visibleBounds(first.dims, boxLow, boxHigh);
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
    glm::dvec3 margin(0.0);  // index units
    if (preintegrated && visible)
        for (int axis = 0; axis < 3; ++axis) {
            margin[axis] = 0.5 * layout_.spacing / glm::length(glm::dvec3(indexToWorld[axis]));
            boxLow[axis] -= margin[axis];
            boxHigh[axis] += margin[axis];
        }
    glm::dmat4 eyeFromIndex = view.eyeFromWorld * indexToWorld;
    BoxCorners eyeCorners;
    for (int i = 0; i < 8; ++i) {
        glm::dvec3 index((i & 1) ? boxHigh.x : boxLow.x, (i & 2) ? boxHigh.y : boxLow.y,
                         (i & 4) ? boxHigh.z : boxLow.z);
        eyeCorners[i] = glm::dvec3(eyeFromIndex * glm::dvec4(index, 1.0));
    }
    polygons_.build(layout_, eyeCorners, visible);

    if (!skipEmptySpace || !visible || (contributing_.size() > 1 && !contributingShareGrid(scene))) return;
    if (contributing_.size() > 1)
        for (size_t v : contributing_) classifyBricks(scene, static_cast<int>(v));
    buildBoxes(scene, view, boxLow, boxHigh, margin);
}

// The slices cut from the visible bricks of every contributing volume (one
// grid), merged into boxes, each clipped to the bound [boundLow, boundHigh]:
// so the boxes cover no point the bound leaves out, and inside it every point
// whose medium is not empty. `margin` (pre-integration): the bound's growth.
void FrameSlices::buildBoxes(const Scene& scene, const FrameView& view, const glm::dvec3& boundLow,
                             const glm::dvec3& boundHigh, const glm::dvec3& margin) {
    const Volume& first = scene.volumes[contributing_[0]];
    const glm::ivec3 counts = bricks_[contributing_[0]].brickCounts();
    grid_.counts = counts;
    grid_.occupied.assign(static_cast<size_t>(counts.x) * counts.y * counts.z, 0);
    for (size_t v : contributing_) bricks_[v].markVisible(grid_);
    glm::dmat4 indexToWorld = first.indexToWorld();
    if (margin != glm::dvec3(0.0)) {
        // A share reads the medium along its ray up to half a slab in depth
        // from its plane: a length of half a slab over the cosine of the
        // ray's angle to the view axis, largest at the viewport's corners
        // (tangents 1 / projection[0][0] and 1 / projection[1][1]). Along
        // index axis a that is at most the length times the norm of row a of
        // the world-to-index matrix. The bricks within it are grown in.
        double cornerTangentSquared =
            view.orthographic ? 0.0
                              : 1.0 / (view.projection[0][0] * view.projection[0][0]) +
                                    1.0 / (view.projection[1][1] * view.projection[1][1]);
        double reach = 0.5 * layout_.spacing * std::sqrt(1.0 + cornerTangentSquared);
        glm::dmat3 worldToIndex = glm::inverse(glm::dmat3(indexToWorld));
        int radius = 0;
        for (int axis = 0; axis < 3; ++axis) {
            glm::dvec3 row(worldToIndex[0][axis], worldToIndex[1][axis], worldToIndex[2][axis]);
            radius = std::max(radius, static_cast<int>(std::ceil(reach * glm::length(row) / BrickOccupancy::kBrickSize)));
        }
        dilate(grid_, radius);
    }
    glm::dmat4 eyeFromIndex = view.eyeFromWorld * indexToWorld;
    eyeBoxes_.clear();
    indexBoxes_.clear();
    for (const BrickBox& box : mergeIntoBoxes(grid_)) {
        glm::dvec3 low, high;
        for (int axis = 0; axis < 3; ++axis) {
            low[axis] = BrickOccupancy::gridCoordinate(box.low[axis], counts[axis], first.dims[axis]);
            high[axis] = BrickOccupancy::gridCoordinate(box.high[axis], counts[axis], first.dims[axis]);
            // A face on the volume's: out by the margin, as the bound is.
            if (box.low[axis] == 0) low[axis] -= margin[axis];
            if (box.high[axis] == counts[axis]) high[axis] += margin[axis];
        }
        low = glm::max(low, boundLow);
        high = glm::min(high, boundHigh);
        if (!(low.x < high.x && low.y < high.y && low.z < high.z)) continue;
        indexBoxes_.push_back({low, high});
        BoxCorners corners;
        for (int i = 0; i < 8; ++i) {
            glm::dvec3 index((i & 1) ? high.x : low.x, (i & 2) ? high.y : low.y, (i & 4) ? high.z : low.z);
            corners[i] = glm::dvec3(eyeFromIndex * glm::dvec4(index, 1.0));
        }
        eyeBoxes_.push_back(corners);
    }
    // Boxes that share part of a face: one's high end is the other's low end
    // along an axis (the same numbers: both come from gridCoordinate or the
    // bound), and they overlap along the other two.
    neighbours_.resize(indexBoxes_.size());
    for (auto& list : neighbours_) list.clear();
    for (size_t i = 0; i < indexBoxes_.size(); ++i)
        for (size_t j = i + 1; j < indexBoxes_.size(); ++j) {
            const auto &a = indexBoxes_[i], &b = indexBoxes_[j];
            for (int axis = 0; axis < 3; ++axis) {
                if (a[1][axis] != b[0][axis] && b[1][axis] != a[0][axis]) continue;
                int u = (axis + 1) % 3, v = (axis + 2) % 3;
                if (a[0][u] < b[1][u] && b[0][u] < a[1][u] && a[0][v] < b[1][v] && b[0][v] < a[1][v]) {
                    neighbours_[i].push_back(static_cast<int>(j));
                    neighbours_[j].push_back(static_cast<int>(i));
                }
                break;
            }
        }
    boxPolygons_.build(layout_, eyeBoxes_, neighbours_);
    skipping_ = true;
}

}  // namespace dovetail
