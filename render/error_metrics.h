#pragma once
// How far one image is from another, on linear RGB in [0, 1]. A pixel's error
// is its largest channel difference; RMSE and PSNR are over all channels.
#include <string>

#include "scene/image.h"

namespace dovetail {

struct ErrorMetrics {
    double rmse = 0.0;
    double maxAbs = 0.0;
    double psnr = 0.0;            // dB, infinite for identical images
    double shareOver1 = 0.0;      // pixels with error above 1/255
    double shareOver4 = 0.0;      // above 4/255
    int worstX = 0, worstY = 0;   // where maxAbs is

    std::string line() const;     // one human-readable line
    std::string json() const;     // one JSON object
};

// The images must have the same size (std::invalid_argument otherwise).
ErrorMetrics compareImages(const Image& a, const Image& b);

// Per-pixel error as a heat map: black (0) through red (1/255) and yellow
// (4/255) to white (16/255 and above).
Image errorHeatmap(const Image& a, const Image& b);

}  // namespace dovetail
