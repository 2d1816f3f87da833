#pragma once
// The generated shader code of pre-integrated volumes (preintegration_table.h):
// per volume, the medium of a piece of ray from the scalars at its two ends,
// looked up in the volume's table. Part of the preludes of slice_shader.h,
// after its declarations of the volumes' uniforms.
#include <string>

namespace dovetail {

// Defines compositePiece(near, far, length, extinction, emission) over eye
// points: the piece of ray from `near` to `far` cut into
// preintegrationSubsteps (a uniform, render.preintegration_substeps) equal
// ramps between scalars read along it, each ramp's medium the sum over the
// volumes whose box holds the ramp's middle of their tables' means, the ramps
// composited front to back; added to extinction and emission as the
// homogeneous medium of that length that composites the same. And:
//   slices:   ACCUMULATE_VOLUMES, over the slice's share of the ray (half a
//             slab either side of its plane, from eyePosition, sliceSpacing
//             and orthographic of slice.frag);
//   polygons: mediumBetween(near, far, extinction, emission), and
//             PREINTEGRATED (polygon.frag's correction).
std::string preintegratedMediumCode(int volumeCount, bool forSlices);

}  // namespace dovetail
