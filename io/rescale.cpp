#include "io/rescale.h"

#include <cmath>
#include <cstdint>

namespace dovetail {

void applyRescale(Volume& volume, double slope, double intercept) {
    if (slope == 1.0 && intercept == 0.0) return;
    VoxelData& source = volume.voxels;
    bool integral = source.type() != ScalarType::Float32 && source.type() != ScalarType::Float64 &&
                    slope == std::floor(slope) && intercept == std::floor(intercept);
    bool fitsInt16 = integral;
    for (size_t i = 0; integral && i < source.count(); ++i) {
        double v = source.at(i) * slope + intercept;
        if (v < INT16_MIN || v > INT16_MAX) fitsInt16 = false;
    }
    VoxelData result;
    result.allocate(fitsInt16 ? ScalarType::Int16 : ScalarType::Float32, source.count());
    for (size_t i = 0; i < source.count(); ++i) {
        double v = source.at(i) * slope + intercept;
        if (fitsInt16) result.set(i, static_cast<int16_t>(v));
        else result.set(i, static_cast<float>(v));
    }
    volume.voxels = std::move(result);
}

}  // namespace dovetail
