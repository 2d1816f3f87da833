#pragma once
// The rows `dovetail sweep` measures, their Pareto front, and their output as
// CSV, JSON and a text table.
//
// Units: times in milliseconds; errors on linear RGB in 0..1 (not /255), as
// render/error_metrics.h defines them: rmse over all channels, max_error the
// largest channel difference of any pixel, share_over_1 and share_over_4 the
// share (0..1) of pixels whose error exceeds 1/255 and 4/255.
#include <string>
#include <vector>

#include "app/sweep_plan.h"
#include "render/error_metrics.h"

namespace dovetail {

// Frame times over the timed frames; stddev is the sample standard deviation
// (n - 1 in the denominator; 0 for one frame).
struct FrameTimes {
    int frames = 0;
    double median = 0.0, min = 0.0, max = 0.0, stddev = 0.0;
};
FrameTimes summarizeFrameTimes(std::vector<double> milliseconds);

struct SweepRow {
    SweepSetting setting;
    FrameTimes time;
    std::vector<double> frameMs;                // each timed frame, in order
    double bucketingMs = 0.0, drawingMs = 0.0;  // medians of the frame's stages
    double drawnRatio = 0.0;                    // bucket entries over translucent triangles
    ErrorMetrics error;
    double referenceSeconds = 0.0;  // what tracing its reference cost (0: given by --reference-image)
    bool pareto = false;
};

// Within each image size (each has its own reference and its own pixels), a
// row is on the front unless another row is at most as slow and at most as
// far off (RMSE), and better in one of the two.
void markParetoFront(std::vector<SweepRow>& rows);

// A setting's curve in the plot: everything but its size and slice count,
// e.g. "none / MSAA 1 / pre-integration 8" (no commas: a plain CSV field).
std::string sweepMethod(const SweepSetting& setting);

// The spec's columns first (scene .. pareto), then: attenuation_correction,
// reference, reference_s, bucketing_ms, drawing_ms, drawn_ratio,
// preintegration (on/off), substeps (ramps per share; 0 when off), method.
std::string sweepCsv(const std::string& scene, const std::string& reference, const std::vector<SweepRow>& rows);
// The same fields, one object per row, in a JSON array, and frame_ms: every
// timed frame's time.
std::string sweepJson(const std::string& scene, const std::string& reference, const std::vector<SweepRow>& rows);
// For a person: one line per row, errors in /255 and percent.
std::string sweepTable(const std::vector<SweepRow>& rows);

}  // namespace dovetail
