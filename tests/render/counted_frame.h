#pragma once
// One frame rendered with its fragments counted (SlabRenderer::setCountFragments),
// for the early-termination and empty-space tests, and the largest channel difference of two images.
#include "render/frame_stats.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace dovetail::testing {

struct CountedFrame {
    Image image;
    FrameStats stats;
};

CountedFrame renderCounted(const Scene& scene);

// The largest difference of any colour channel of any pixel.
double largestDifference(const Image& a, const Image& b);

}  // namespace dovetail::testing
