#pragma once
// The histogram of a volume's voxel values, drawn under its transfer
// function in the editor (GL-free; tests/ui/transfer_editing_test.cpp).
#include <cstdint>
#include <vector>

#include "scene/volume.h"

namespace dovetail {

struct VolumeHistogram {
    double low = 0.0, high = 0.0;   // the volume's smallest and largest voxel
    std::vector<uint64_t> counts;   // equal bins over [low, high], the last one closed
    uint64_t largest() const;
    // The bin's scalar range.
    double binLow(size_t bin) const { return low + (high - low) * double(bin) / double(counts.size()); }
};

// One pass over the voxels. A volume of one value puts every voxel in bin 0
// (low == high); an empty volume gives no bins.
VolumeHistogram computeHistogram(const Volume& volume, int bins = 256);

}  // namespace dovetail
