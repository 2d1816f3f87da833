#pragma once
// A frame's slices: the slab layout over the depth range of the volumes that
// contribute (shown_objects.h) and each slice's proxy polygons. The bound
// proxy is cut from the box around the visible bricks of a lone volume
// (brick_occupancy.h) or from the first volume's box grown around the others.
// With empty-space skipping (render.empty_space_skipping), when one volume
// contributes or all that do share one grid, the slices are cut instead from
// the visible bricks merged into disjoint boxes (brick_boxes.h), inside the
// bound: the empty bricks inside the bound cost no fragments either.
#include <array>
#include <vector>

#include "render/brick_occupancy.h"
#include "render/frame_view.h"
#include "render/slab_layout.h"
#include "render/slice_polygons.h"
#include "scene/scene.h"

namespace dovetail {

class FrameSlices {
public:
    // A new scene: the bricks of the one volume that contributes, classified
    // now rather than in the first frame.
    void setScene(const Scene& scene);
    // The transfer functions changed: the bricks are classified again.
    void transferFunctionsChanged(const Scene& scene);
    // `preintegrated`: each slice stands for the ramps of its share, half a
    // slab either side of its plane, each present where its middle is inside
    // a volume (preintegration_shader.h); the box is grown by half a slab so
    // a share whose plane passes beside the box but whose half reaches into
    // it is drawn too, and with `skipEmptySpace` the visible bricks are grown
    // by the reach of a share before they are merged.
    void build(const Scene& scene, const FrameView& view, int sliceCount, bool preintegrated = false,
               bool skipEmptySpace = false);

    const SlabLayout& layout() const { return layout_; }
    // The polygons the slices draw: the boxes' cuts when skipping, else the bound's.
    const SlicePolygons& polygons() const { return skipping_ ? boxPolygons_ : polygons_; }
    // The slices cut from the bound alone (what they draw without skipping):
    // early termination marks under these, and --stats counts the fragments
    // skipping spared against them.
    const SlicePolygons& boundPolygons() const { return polygons_; }
    // This frame's slices come from the boxes (else the bound).
    bool skipping() const { return skipping_; }
    int boxCount() const { return skipping_ ? static_cast<int>(eyeBoxes_.size()) : 1; }

private:
    void classifyBricks(const Scene& scene, int volume);
    bool contributingShareGrid(const Scene& scene) const;
    void buildBoxes(const Scene& scene, const FrameView& view, const glm::dvec3& boundLow, const glm::dvec3& boundHigh,
                    const glm::dvec3& margin);

    SlabLayout layout_;
    SlicePolygons polygons_, boxPolygons_;
    std::vector<BrickOccupancy> bricks_;  // per volume: built for those that contributed
    std::vector<int> classified_;  // per volume: 1 once its bricks are built and classified
    std::vector<size_t> contributing_;  // per frame, kept for its capacity
    bool skipping_ = false;
    BrickGrid grid_;  // per frame, kept for its capacity
    std::vector<BoxCorners> eyeBoxes_;
    std::vector<std::array<glm::dvec3, 2>> indexBoxes_;  // low, high: voxel-index coordinates
    std::vector<std::vector<int>> neighbours_;
};

}  // namespace dovetail
