#pragma once
// GL images against the CPU references, as the hard-case tests compare them
// (tests/render/hard_case_test.cpp explains each allowance):
//  - float32: each of the N slices costs at most 4 roundings of a value at
//    most 1, N 2^-22 in all, with 1e-4 for the rest (floatBound);
//  - coverage: llvmpipe snaps vertices to 1/256 pixel, so a pixel whose
//    centre lies that close to an edge may or may not be covered; such pixels
//    are found by moving the reference's samples by 1/128 pixel diagonally
//    and left out (coverageAmbiguous);
//  - storage order: the paper's a_i a_j |C_i - C_j| over the layer pairs a
//    ray can meet, with lighting and the slab correction (storageOrderBound).
#include <cstddef>
#include <vector>

#include "render/reference/reference_renderer.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace dovetail::testing {

double floatBound(const Scene& scene);

// The slab reference at the GL context's sample positions (the context must be current).
ReferenceOptions slabReferenceOptions(const Scene& scene);

// Pixels whose reference value depends on where, within 1/128 pixel, the
// sample lies: moving the samples by 1/128 pixel diagonally changes the rgb
// by more than 1e-3 (in length).
std::vector<bool> coverageAmbiguous(const Scene& scene, const Image& reference);

// Pixels with a step of more than `threshold` (any channel) within 1/128
// pixel of their samples: the second difference of the reference along
// either diagonal, f(p + d) + f(p - d) - 2 f(p), which a smooth image keeps
// near 0 however steep it is (d^2 times its curvature) and a step at most d
// away makes the size of the step. For bounds below 1e-3, where a coverage
// flip of a faint layer (a slice's edge at the far end of a thin slab) would
// otherwise be neither left out nor within the bound.
std::vector<bool> stepsWithin(const Scene& scene, const Image& reference, double threshold);

// The largest error (any channel) of `gl` against `reference` over the pixels
// not `left` out; `excluded` counts those, `over1` (when given) the others
// more than 1/255 off.
double worstErrorOutside(const Image& gl, const Image& reference, const std::vector<bool>& left, size_t& excluded,
                         size_t* over1 = nullptr);

// The largest error of the GL image against the slab reference over the
// pixels whose coverage is defined (coverageAmbiguous).
double worstDefinedErrorOf(const Scene& scene, const Image& gl, size_t& excluded, size_t* over1 = nullptr);

// The longest ray per unit of eye depth in the image: 1 / cos of the corner ray.
double longestRayPerDepth(const Scene& scene);

// At most the slab spacing: the volumes' whole depth range over the slice
// count (the near plane can only shorten it).
double largestSlabSpacing(const Scene& scene);

// Storage order's error bound with lighting and the correction: the paper's
// a_i a_j |C_i - C_j| over every pair of translucent layers one ray can meet
// (`layers` per mesh: 2 for a convex mesh), with the colours a layer can
// take. Lit, a channel lies in [0.3, 1] times the mesh's (the headlight,
// 0.3 + 0.7 |n . v|). Corrected, the layer's colour moves by a_m (e - C) in
// front of the far slice and by a_m (C - e) / (1 - a_m) behind the near one
// (docs/design.md), so by at most s = a_m / (1 - a_m) for colours in [0, 1],
// a_m the opacity of half a slab of the densest medium along the longest ray.
double storageOrderBound(const Scene& scene, const std::vector<int>& layers);

}  // namespace dovetail::testing
