#pragma once
// The per-scene part of the slice fragment shader: for each volume, its
// sampling and its transfer function unrolled point by point, so that llvmpipe
// never indexes a uniform array with a variable (it would gather per pixel).
#include <string>
#include <vector>

namespace dovetail {

// `pointCounts[i]`: transfer points of volume i. The text goes right after #version.
std::string sliceShaderPrelude(const std::vector<int>& pointCounts);

}  // namespace dovetail
