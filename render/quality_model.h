#pragma once
// The models quality by budget chooses slices with (GL-free;
// tests/render/quality_model_test.cpp):
//
//   error: slicing error against the exact reference ~ c / slices^p, fitted
//          in log-log space to errors measured at a few slice counts. Slab
//          sampling of a transfer function is of first order in the spacing
//          (p near 1; docs/accuracy.md), so p is fitted, not assumed.
//   time:  frame ms ~ a + b * slices * pixels (every slice is a polygon over
//          the volume's footprint, shaded per pixel and sample on llvmpipe),
//          fitted by least squares to a few timed frames.
#include <vector>

namespace dovetail {

struct ErrorSample {
    int slices = 0;
    double error = 0.0;  // RMSE against the exact reference
};

struct PowerLaw {
    double c = 0.0, p = 0.0;
    double at(double slices) const;  // c / slices^p
    // The fewest slices whose modelled error is at most `maxError`, within
    // [1, largest]; `largest` when even that is not enough.
    int slicesFor(double maxError, int largest) const;
};

// Least squares of log(error) on log(slices). Samples with no error (0) carry
// no information about the slope and are left out. Throws
// std::invalid_argument with fewer than two usable samples at distinct counts.
PowerLaw fitPowerLaw(const std::vector<ErrorSample>& samples);

struct TimedFrame {
    double slices = 0.0;
    double pixels = 0.0;  // pixels x samples per pixel shaded
    double ms = 0.0;
};

struct TimeModel {
    double a = 0.0;  // ms per frame whatever the slices
    double b = 0.0;  // ms per slice and pixel
    double at(double slices, double pixels) const { return a + b * slices * pixels; }
    // The most slices whose modelled time is at most `targetMs` (0 when even
    // the fixed part is over it), at most `largest`.
    int slicesFor(double targetMs, double pixels, int largest) const;
};

// Least squares of ms on slices x pixels. With one distinct work amount (or a
// fit whose fixed part comes out negative, which no frame has) the line goes
// through the origin: a = 0, b the mean ms over the mean work. Throws
// std::invalid_argument for no frame with work.
TimeModel fitTimeModel(const std::vector<TimedFrame>& frames);

}  // namespace dovetail
