#include "ui/frame_time_model.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace dovetail {
namespace {

double work(const TimedFrame& frame) { return frame.slices * frame.pixels; }

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

// `shape` scaled to the level of the window's newest frames.
TimeModel FrameTimeModel::levelled(const TimeModel& shape) const {
    std::vector<double> ratios;
    for (size_t i = window_.size() - std::min(window_.size(), kLevelFrames); i < window_.size(); ++i)
        ratios.push_back(window_[i].ms / shape.at(window_[i].slices, window_[i].pixels));
    const double level = median(ratios);
    return TimeModel{shape.a * level, shape.b * level};
}

// How far the window's frames are from `model`: the median of |ms / modelled - 1|.
double FrameTimeModel::misfit(const TimeModel& model) const {
    std::vector<double> residuals;
    for (const TimedFrame& frame : window_) residuals.push_back(std::abs(frame.ms / model.at(frame.slices, frame.pixels) - 1.0));
    return median(residuals);
}

void FrameTimeModel::add(const TimedFrame& frame) {
    if (!(work(frame) > 0.0) || !(frame.ms > 0.0) || !std::isfinite(frame.ms)) return;
    window_.push_back(frame);
    if (window_.size() > kWindow) window_.pop_front();

    std::vector<double> slopes;
    for (size_t i = 0; i < window_.size(); ++i)
        for (size_t j = i + 1; j < window_.size(); ++j) {
            const double low = std::min(work(window_[i]), work(window_[j]));
            const double high = std::max(work(window_[i]), work(window_[j]));
            if (high >= kSeparation * low)
                slopes.push_back((window_[j].ms - window_[i].ms) / (work(window_[j]) - work(window_[i])));
        }
    const TimeModel kept = levelled(known() ? model_ : TimeModel{0.0, 1.0});
    model_ = kept;
    if (slopes.empty()) return;
    const double slope = median(slopes);
    if (!(slope > 0.0)) return;
    std::vector<double> residuals;
    for (const TimedFrame& seen : window_) residuals.push_back(seen.ms - slope * work(seen));
    const TimeModel fitted = levelled(TimeModel{std::max(0.0, median(residuals)), slope});
    // With few pairs a slow frame can still sway the median slope (of two,
    // the mean): the new line replaces the last one only where it fits the
    // window's frames as well or better.
    if (known() && learned_ && misfit(fitted) > misfit(kept)) return;
    model_ = fitted;
    learned_ = fitted.a > 0.0;
}

}  // namespace dovetail
