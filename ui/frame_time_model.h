#pragma once
// The viewer's time model, learned from the frames it renders: frame ms ~
// a + b x slices x pixels, the model render --target-ms fits
// (render/quality_model.h), here from a window of recent frames (GL-free;
// tests/ui/interactive_quality_test.cpp).
//
// Shape: from the window's frames whose work amounts (slices x pixels)
// differ by at least `kSeparation`, b is the median of the slopes between
// such pairs and a the median of the frames' ms - b x work (Theil and Sen's
// line: a slow frame moves a minority of the slopes and residuals, so not
// the medians). A negative a, which no frame has, is taken as 0.
// Level: a and b are then scaled together so that the median, over the
// newest `kLevelFrames` frames, of measured ms over modelled ms is 1: the
// model follows a dearer view within two frames and ignores one slow frame
// in three. Until the window holds two such work amounts the shape is the
// last one learned (a steady drag keeps its fixed part), and before any the
// line through the origin, b = ms / work (the viewer's proportional
// estimate before it had this model). A new fit replaces a learned shape
// only where it fits the window at least as well (the median of
// |ms / modelled - 1|): with two slopes, their median is their mean, which
// one slow frame moves.
#include <cstddef>
#include <deque>

#include "render/quality_model.h"

namespace dovetail {

class FrameTimeModel {
public:
    static constexpr size_t kWindow = 8;          // the frames the shape is fitted to
    static constexpr size_t kLevelFrames = 3;     // the newest frames the level follows
    static constexpr double kSeparation = 1.25;   // closer work amounts give a slope mostly of noise

    // A frame's time; frames without work or with a time not above 0 are ignored.
    void add(const TimedFrame& frame);
    const TimeModel& model() const { return model_; }
    bool known() const { return model_.b > 0.0; }
    // a from two separated work amounts (else a = 0, the proportional estimate).
    bool fixedPartLearned() const { return learned_; }
    size_t frames() const { return window_.size(); }

private:
    TimeModel levelled(const TimeModel& shape) const;
    double misfit(const TimeModel& model) const;

    std::deque<TimedFrame> window_;  // oldest first
    TimeModel model_;                // b = 0: no frame yet
    bool learned_ = false;
};

}  // namespace dovetail
