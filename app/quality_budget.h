#pragma once
// Quality by budget for `dovetail render` (and the viewer's idle quality):
// `--max-error E`, the fewest slices whose RMSE against the exact reference
// stays at most E, or `--target-ms T`, the most slices (so the least error)
// whose frame takes at most T ms on this context. The fitting is
// render/quality_model.h; this file measures what it fits (GL).
//
// --max-error: the exact reference is traced once on a sub-sampled image
// (every k-th pixel of each side, k dividing both sides, as few as leave
// 128 x 128 samples; k = 1 for smaller images), and the GL image at full size,
// MSAA 1, is compared on those pixels. Errors at 16, 32, 64 and 128 slices
// fit error ~ c / slices^p; the fit predicts a count, which a search over
// measured counts then checks (a sweep at the probe pixels): it ends on a
// count n measured at most E with n - 1 measured above E (or on 1, or on
// kMostBudgetSlices when even that errs by more). Sub-sampled, "measured" is
// the RMSE's upper confidence bound (rmseUpperBound), the stated margin.
//
// --target-ms: frames timed at the final size and MSAA at two slice counts
// fit time ~ a + b x slices x pixels x samples, solved for T; the error fit
// (the same probes) gives the error that count is predicted to have.
#include <optional>
#include <string>
#include <vector>

#include "app/command_line.h"
#include "render/quality_model.h"
#include "render/reference/reference_renderer.h"
#include "scene/scene.h"

namespace dovetail {

class SlabRenderer;

struct QualityBudget {
    std::optional<double> maxError;  // RMSE, linear RGB in 0..1 (as dovetail sweep's rmse)
    std::optional<double> targetMs;
    bool any() const { return maxError || targetMs; }
};

// --max-error and --target-ms from `line`: UsageError for both, for a value
// not above 0 (or an RMSE above 1), or for either with --slices.
QualityBudget parseQualityBudget(const CommandLine& line);
// --max-error alone (the viewer's idle quality): UsageError outside (0, 1].
std::optional<double> parseMaxError(const CommandLine& line);

constexpr int kMostBudgetSlices = 2048;  // the search stops here

struct BudgetChoice {
    std::string goal;       // "max-error" or "target-ms"
    double goalValue = 0.0;
    int slices = 0;
    int sampleStep = 1;  // k: the probe's pixels, every k-th of each side
    int probeWidth = 0, probeHeight = 0;
    PowerLaw errorFit;
    std::vector<ErrorSample> measured;  // every probe, in the order measured
    double predictedError = 0.0;        // the fit at the chosen count
    double measuredError = -1.0;        // measured at the probe pixels (-1: not measured)
    TimeModel timeFit;                  // target-ms only
    double predictedMs = -1.0;          // target-ms only
    double referenceSeconds = 0.0;

    std::string line() const;  // for stderr
    std::string json() const;  // one JSON object
};

// Both need a current GL context and `renderer` holding `scene`
// (setScene); they leave scene.render as they found it.
BudgetChoice chooseForMaxError(SlabRenderer& renderer, Scene& scene, double maxError,
                               const ReferenceOptions& reference);
BudgetChoice chooseForTargetMs(SlabRenderer& renderer, Scene& scene, double targetMs,
                               const ReferenceOptions& reference);

// The side step k for an image: the largest divisor of both sides that leaves
// at least 128 x 128 samples (1 when the image has no more).
int probeSampleStep(int width, int height);
// The GL image's pixels at the probe's samples: pixel (k i + k/2, k j + k/2)
// (rounded down), the pixel whose centre the reference traced (with its
// half-pixel offset for even k, see the .cpp).
Image subsample(const Image& image, int step);
// With a sub-sampled probe (step > 1) the full image's RMSE is estimated
// from a sample of its pixels: `sqrt(m + z s / sqrt(N))`, m and s the mean and
// standard deviation of the N pixels' squared errors (mean over RGB, as
// compareImages), is its upper confidence bound (z = 2: about 97.7% one-sided
// when the central limit theorem holds). The search holds that bound to E.
double rmseUpperBound(const Image& image, const Image& reference, double z);
constexpr double kProbeConfidenceZ = 2.0;
// The reference's sample offset (in probe pixels) that puts its samples on those pixels' centres.
glm::dvec2 probeSampleOffset(int step);

// `stats` (a JSON object) with "quality_budget": choice.json() added.
std::string statsWithBudget(const std::string& stats, const BudgetChoice& choice);

}  // namespace dovetail
