#pragma once
// The per-scene part of the slice fragment shader: for each volume, its
// sampling and its transfer function unrolled point by point, so that llvmpipe
// never indexes a uniform array with a variable (it would gather per pixel).
#include <string>
#include <vector>

namespace dovetail {

// `pointCounts[i]`: the transfer points volume i's code holds, its capacity
// (transfer_capacity.h: a spare term, its delta zero, adds an exact zero).
// The text goes right after #version.
// It defines accumulate<i>(coordinate, extinction, emission) per volume and
//   slice shader:   ACCUMULATE_VOLUMES, from the interpolated textureCoordinate[i];
//   polygon shader: MEDIUM_AT(eyePoint), from the textureFromEye[i] uniforms
//                   (the medium a fragment's slab correction needs).
// preintegrated: the medium of each slice's share, and of a fragment's wrong
// part, from pre-integration tables instead (preintegration_shader.h).
// shaded[i]: volume i's emission is shaded by its gradient (volume_shading.h);
// not with pre-integration, whose tables hold the unshaded emission.
std::string sliceShaderPrelude(const std::vector<int>& pointCounts, bool preintegrated = false,
                               const std::vector<bool>& shaded = {});
std::string polygonShaderPrelude(const std::vector<int>& pointCounts, bool preintegrated = false,
                                 const std::vector<bool>& shaded = {});

}  // namespace dovetail
