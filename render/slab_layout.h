#pragma once
// Where the slices lie. Slices are planes of constant eye depth spanning the
// depth range of all volumes (cut at the near plane when the camera is inside),
// at the midpoints of `count` equal intervals: slice k at back - (k + 0.5) * spacing.
//
// Buckets partition all depths with half-open intervals, back to front:
//   bucket 0:         depth >= slice 0          (behind every slice)
//   bucket k (1..N-1): slice k <= depth < slice k-1   (the thin slab after slice k-1)
//   bucket N:         depth < slice N-1         (in front of every slice)
// Drawing order: bucket 0, slice 0, bucket 1, slice 1, ..., slice N-1, bucket N.
#include <vector>

namespace dovetail {

struct SlabLayout {
    int sliceCount = 0;    // 0 when the scene has no volume: one bucket holds all
    double back = 0.0;     // far end of the volumes' depth range
    double spacing = 1.0;  // distance between slices along the view direction
    std::vector<double> sliceDepths;

    // `front` and `back` bound the volumes' depth, `front` already cut at the
    // near plane. Keeps the storage of the previous layout.
    void rebuild(double front, double back, int count);

    int bucketCount() const { return sliceCount + 1; }
    double sliceDepth(int k) const { return sliceDepths[k]; }
    // The bucket a point at this depth belongs to (see above).
    int bucketOf(double depth) const;
    // The half-open depth interval [low, high) of a bucket; infinite at the ends.
    void bucketRange(int bucket, double& low, double& high) const;
};


}  // namespace dovetail
