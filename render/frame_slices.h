#pragma once
// A frame's slices: the slab layout over the depth range of the volumes that
// contribute (shown_objects.h) and each slice's proxy polygon, cut from the
// box around the visible bricks of a lone volume (brick_occupancy.h) or from
// the first volume's box grown around the others.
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
    // it is drawn too.
    void build(const Scene& scene, const FrameView& view, int sliceCount, bool preintegrated = false);

    const SlabLayout& layout() const { return layout_; }
    const SlicePolygons& polygons() const { return polygons_; }

private:
    void classifyBricks(const Scene& scene, int volume);

    SlabLayout layout_;
    SlicePolygons polygons_;
    BrickOccupancy bricks_;
    int bricksVolume_ = -1;  // the volume bricks_ holds: the one volume that contributes, when one does
    std::vector<size_t> contributing_;  // per frame, kept for its capacity
};

}  // namespace dovetail
