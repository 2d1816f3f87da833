#pragma once
// Scenes with closed-form answers, rendered through OSMesa.
//
// The standard set-up: a box volume filling [0, 64]^3 mm (64^3 voxels of 1 mm)
// seen head-on down -z from z = 200, so its faces sit at eye depth 136 and 200
// and N slices cut it into slabs of 64 / N mm whose planes are exact in float.
#include <glm/glm.hpp>

#include "render/frame_stats.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace dovetail::testing {

constexpr double kEyeZ = 200.0;
constexpr double kBoxSize = 64.0;

// Renders through one OSMesa context shared by the whole test program.
Image render(const Scene& scene);
// The statistics of rendering it once.
FrameStats renderStats(const Scene& scene);

// A constant medium over the box: emission `rgb`, opacity `alpha` per 1 mm.
Volume gelBox(const glm::dvec3& rgb, double alpha);
// Flat (unlit) square in the plane z = `z`, centred on the box axis.
Mesh flatSquare(double z, double size, const glm::vec4& color);
// Orthographic (or perspective) head-on view of the box; `size` pixels square.
Scene headOnScene(int size, int slices, bool orthographic);

// Extinction per mm of a layer `alpha` opaque per 1 mm.
double extinction(double alpha);

// The same size and the same bytes in every pixel.
bool sameBytes(const Image& a, const Image& b);

}  // namespace dovetail::testing
