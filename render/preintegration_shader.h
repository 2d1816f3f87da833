#pragma once
// The generated shader code of pre-integrated volumes (preintegration_table.h):
// per volume, the medium of a piece of ray from the scalars at its two ends,
// looked up in the volume's table. Part of the preludes of slice_shader.h,
// after its declarations of the volumes' uniforms.
#include <string>

namespace dovetail {

// Defines, per volume i < volumeCount, accumulateShare<i>(centre, front, back,
// extinction, emission) over texture coordinates (the centre decides whether
// the piece is inside the volume, as the one sample of the unintegrated code):
// two ramps, front to middle and middle to back, the scalar read at all three,
// and:
//   slices:   ACCUMULATE_VOLUMES, over the slice's share of the ray (half a
//             slab either side of its plane, from eyePosition, sliceSpacing
//             and orthographic of slice.frag);
//   polygons: mediumBetween(centre, near, far, extinction, emission) over eye
//             points, and PREINTEGRATED (polygon.frag's correction).
std::string preintegratedMediumCode(int volumeCount, bool forSlices);

}  // namespace dovetail
