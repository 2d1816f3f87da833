#pragma once
// One frame rendered with its fragments counted (SlabRenderer::setCountFragments),
// for the early-termination and empty-space tests, and the largest channel difference of two images.
#include <string>
#include <utility>
#include <vector>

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

// The sample scenes the frame tests run over: the clinical ones (a head CT with
// a cranial plate, an MRI with vessels and a scalpel) when ./run has made
// sample_data/generated (else skipped, said on stderr), and the bench scene.
std::vector<std::pair<std::string, Scene>> loadSampleScenes();

}  // namespace dovetail::testing
