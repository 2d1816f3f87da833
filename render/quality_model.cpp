#include "render/quality_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dovetail {

double PowerLaw::at(double slices) const { return c / std::pow(slices, p); }

int PowerLaw::slicesFor(double maxError, int largest) const {
    if (!(maxError > 0.0) || !(c > 0.0)) return 1;
    if (p <= 0.0) return at(1.0) <= maxError ? 1 : largest;  // more slices do not help
    // c / n^p <= E  <=>  n >= (c / E)^(1/p).
    double slices = std::ceil(std::pow(c / maxError, 1.0 / p) - 1e-9);
    return static_cast<int>(std::clamp(slices, 1.0, static_cast<double>(largest)));
}

PowerLaw fitPowerLaw(const std::vector<ErrorSample>& samples) {
    double n = 0, sumX = 0, sumY = 0, sumXX = 0, sumXY = 0;
    for (const ErrorSample& sample : samples) {
        if (!(sample.error > 0.0) || sample.slices < 1) continue;
        double x = std::log(static_cast<double>(sample.slices)), y = std::log(sample.error);
        n += 1;
        sumX += x;
        sumY += y;
        sumXX += x * x;
        sumXY += x * y;
    }
    double spread = n * sumXX - sumX * sumX;
    if (n < 2 || !(spread > 1e-12 * std::max(1.0, n * sumXX)))
        throw std::invalid_argument("error model: need errors above 0 at two slice counts or more");
    double slope = (n * sumXY - sumX * sumY) / spread;  // log error falls by p per log slice
    double intercept = (sumY - slope * sumX) / n;
    return PowerLaw{std::exp(intercept), -slope};
}

int TimeModel::slicesFor(double targetMs, double pixels, int largest) const {
    if (!(b > 0.0) || !(pixels > 0.0)) return largest;
    double slices = std::floor((targetMs - a) / (b * pixels) + 1e-9);
    return static_cast<int>(std::clamp(slices, 0.0, static_cast<double>(largest)));
}

TimeModel fitTimeModel(const std::vector<TimedFrame>& frames) {
    double n = 0, sumX = 0, sumY = 0, sumXX = 0, sumXY = 0;
    for (const TimedFrame& frame : frames) {
        double x = frame.slices * frame.pixels;
        if (!(x > 0.0) || !std::isfinite(frame.ms)) continue;
        n += 1;
        sumX += x;
        sumY += frame.ms;
        sumXX += x * x;
        sumXY += x * frame.ms;
    }
    if (n < 1) throw std::invalid_argument("time model: no frame with slices and pixels");
    double spread = n * sumXX - sumX * sumX;
    if (n >= 2 && spread > 1e-9 * n * sumXX) {
        TimeModel line;
        line.b = (n * sumXY - sumX * sumY) / spread;
        line.a = (sumY - line.b * sumX) / n;
        if (line.a >= 0.0 && line.b > 0.0) return line;
    }
    return TimeModel{0.0, sumY / sumX};
}

}  // namespace dovetail
