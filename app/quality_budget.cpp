#include "app/quality_budget.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "render/error_metrics.h"
#include "render/slab_renderer.h"

namespace dovetail {

std::optional<double> parseMaxError(const CommandLine& line) {
    std::optional<double> maxError = line.number("--max-error");
    if (maxError && !(*maxError > 0.0 && *maxError <= 1.0))
        throw UsageError("--max-error: expected an RMSE in (0, 1] (linear RGB), got '" + *line.value("--max-error") + "'");
    return maxError;
}

QualityBudget parseQualityBudget(const CommandLine& line) {
    QualityBudget budget;
    budget.maxError = line.number("--max-error");
    budget.targetMs = line.number("--target-ms");
    if (budget.maxError && budget.targetMs) throw UsageError("--max-error and --target-ms exclude each other");
    budget.maxError = parseMaxError(line);
    if (budget.targetMs && !(*budget.targetMs > 0.0))
        throw UsageError("--target-ms: expected milliseconds above 0, got '" + *line.value("--target-ms") + "'");
    if (budget.any() && line.value("--slices"))
        throw UsageError(std::string(budget.maxError ? "--max-error" : "--target-ms") +
                         " chooses the slices: not with --slices");
    return budget;
}

int probeSampleStep(int width, int height) {
    constexpr long kProbeSamples = 128L * 128L;
    int common = std::gcd(width, height), best = 1;
    for (int k = 1; k <= common; ++k)
        if (common % k == 0 && static_cast<long>(width / k) * (height / k) >= kProbeSamples) best = k;
    return best;
}

double rmseUpperBound(const Image& image, const Image& reference, double z) {
    const size_t n = image.pixels.size();
    if (n == 0 || reference.pixels.size() != n) throw std::invalid_argument("rmseUpperBound: image sizes differ");
    std::vector<double> squared(n);
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        double squares = 0.0;
        for (int c = 0; c < 3; ++c) {
            double d = double(image.pixels[i][c]) - reference.pixels[i][c];
            squares += d * d;
        }
        squared[i] = squares / 3.0;
        sum += squared[i];
    }
    const double mean = sum / n;
    double deviations = 0.0;  // two passes: no cancellation when every pixel errs alike
    for (double value : squared) deviations += (value - mean) * (value - mean);
    const double variance = n > 1 ? deviations / (n - 1) : 0.0;
    return std::sqrt(mean + z * std::sqrt(variance / n));
}

glm::dvec2 probeSampleOffset(int step) {
    // Sample i of the small image lies at k (i + 1/2 + offset) full pixels:
    // pixel k i + k/2 's centre for odd k with no offset, and for even k with
    // half a full pixel (1 / (2k) small ones) added.
    return glm::dvec2(step % 2 ? 0.0 : 0.5 / step);
}

Image subsample(const Image& image, int step) {
    if (step == 1) return image;
    Image small(image.width / step, image.height / step);
    for (int y = 0; y < small.height; ++y)
        for (int x = 0; x < small.width; ++x) small.at(x, y) = image.at(step * x + step / 2, step * y + step / 2);
    return small;
}

namespace {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Restores the scene's render settings however the measuring ends.
struct KeptSettings {
    Scene& scene;
    RenderSettings kept;
    explicit KeptSettings(Scene& s) : scene(s), kept(s.render) {}
    ~KeptSettings() { scene.render = kept; }
};

// The GL image at full size against the exact reference at the probe's
// pixels, at MSAA 1 (the error of slicing; MSAA adds the edge pixels'
// averages, docs/accuracy.md).
class ErrorProbe {
public:
    ErrorProbe(SlabRenderer& renderer, Scene& scene, const ReferenceOptions& options, BudgetChoice& choice)
        : renderer_(renderer), scene_(scene), choice_(choice) {
        const RenderSettings full = scene.render;
        step_ = probeSampleStep(full.width, full.height);
        choice.sampleStep = step_;
        choice.probeWidth = full.width / step_;
        choice.probeHeight = full.height / step_;
        ReferenceOptions traced = options;
        traced.mode = ReferenceMode::Exact;
        traced.samplePositions.clear();  // one sample at each pixel centre
        traced.sampleOffset = probeSampleOffset(step_);
        scene.render.width = choice.probeWidth;
        scene.render.height = choice.probeHeight;
        scene.render.msaa = 1;
        auto start = std::chrono::steady_clock::now();
        reference_ = renderReference(scene, traced);
        choice.referenceSeconds = secondsSince(start);
        scene.render = full;
        scene.render.msaa = 1;
    }

    double errorAt(int slices) {
        scene_.render.slices = slices;
        renderer_.render(scene_);
        renderer_.readImage(image_);
        // The whole image: its RMSE; a sample of its pixels: the bound on it.
        double error = step_ == 1 ? compareImages(image_, reference_).rmse
                                  : rmseUpperBound(subsample(image_, step_), reference_, kProbeConfidenceZ);
        choice_.measured.push_back({slices, error});
        return error;
    }

private:
    SlabRenderer& renderer_;
    Scene& scene_;
    BudgetChoice& choice_;
    int step_ = 1;
    Image reference_, image_;
};

constexpr int kFitSlices[] = {16, 32, 64, 128};

PowerLaw fitProbes(ErrorProbe& probe, BudgetChoice& choice) {
    for (int slices : kFitSlices) probe.errorAt(slices);
    try {
        return fitPowerLaw(choice.measured);
    } catch (const std::invalid_argument&) {
        return PowerLaw{0.0, 1.0};  // no error at any probe: one slice will do
    }
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

BudgetChoice chooseForMaxError(SlabRenderer& renderer, Scene& scene, double maxError,
                               const ReferenceOptions& reference) {
    KeptSettings kept(scene);
    BudgetChoice choice;
    choice.goal = "max-error";
    choice.goalValue = maxError;
    ErrorProbe probe(renderer, scene, reference, choice);
    choice.errorFit = fitProbes(probe, choice);
    const int predicted = choice.errorFit.slicesFor(maxError, kMostBudgetSlices);

    // The search keeps `over` (measured above E; 0 stands for none) and
    // `under` (measured at most E) and halves the gap between them.
    int over = 0, under = -1;
    for (const ErrorSample& sample : choice.measured)
        if (sample.error > maxError) over = std::max(over, sample.slices);
    auto errorAt = [&](int slices) {
        for (const ErrorSample& sample : choice.measured)
            if (sample.slices == slices) return sample.error;
        return probe.errorAt(slices);
    };
    int start = std::max(predicted, over + 1);
    if (errorAt(start) <= maxError) {
        under = start;
    } else {
        over = start;
        // Past the fit's count: widen by a quarter each time until one is under.
        for (int next = start; under < 0;) {
            next = std::min(kMostBudgetSlices, std::max(next + 1, next + next / 4));
            if (errorAt(next) <= maxError) under = next;
            else if (next == kMostBudgetSlices) break;
            else over = next;
        }
    }
    // Any count measured under E below `under` narrows the search too.
    if (under > 0)
        for (const ErrorSample& sample : choice.measured)
            if (sample.error <= maxError && sample.slices > over && sample.slices < under) under = sample.slices;
    if (under < 0) {
        choice.slices = kMostBudgetSlices;  // E not reached
    } else {
        while (under - over > 1) {
            int middle = over + (under - over) / 2;
            if (errorAt(middle) <= maxError) under = middle;
            else over = middle;
        }
        choice.slices = under;
    }
    choice.predictedError = choice.errorFit.at(choice.slices);
    choice.measuredError = errorAt(choice.slices);
    return choice;
}

BudgetChoice chooseForTargetMs(SlabRenderer& renderer, Scene& scene, double targetMs,
                               const ReferenceOptions& reference) {
    KeptSettings kept(scene);
    BudgetChoice choice;
    choice.goal = "target-ms";
    choice.goalValue = targetMs;
    // Time first, at the final settings: one untimed frame (uploads, shaders), then two timed.
    const double pixels = double(scene.render.width) * scene.render.height * std::max(1, scene.render.msaa);
    std::vector<TimedFrame> frames;
    for (int slices : {32, 128}) {
        scene.render.slices = slices;
        renderer.render(scene);
        std::vector<double> ms;
        for (int i = 0; i < 2; ++i) {
            renderer.render(scene);
            ms.push_back(renderer.stats().frameMs());
        }
        frames.push_back({double(slices), pixels, median(ms)});
    }
    choice.timeFit = fitTimeModel(frames);
    choice.slices = std::max(1, choice.timeFit.slicesFor(targetMs, pixels, kMaxSlices));
    choice.predictedMs = choice.timeFit.at(choice.slices, pixels);
    scene.render = kept.kept;
    ErrorProbe probe(renderer, scene, reference, choice);
    choice.errorFit = fitProbes(probe, choice);
    choice.predictedError = choice.errorFit.at(choice.slices);
    return choice;
}

std::string BudgetChoice::line() const {
    char text[512];
    int n = std::snprintf(text, sizeof(text), "--%s %g: %d slices; ", goal.c_str(), goalValue, slices);
    if (goal == "target-ms")
        n += std::snprintf(text + n, sizeof(text) - n, "predicted %.3g ms (%.3g + %.3g ms per slice x megapixel), ",
                           predictedMs, timeFit.a, timeFit.b * 1e6);
    n += std::snprintf(text + n, sizeof(text) - n, "predicted RMSE %.4g (fit %.3g / slices^%.3f", predictedError,
                       errorFit.c, errorFit.p);
    if (measuredError >= 0.0)
        n += std::snprintf(text + n, sizeof(text) - n, "; measured %.4g%s", measuredError,
                           sampleStep > 1 ? " (upper bound, z = 2)" : "");
    std::snprintf(text + n, sizeof(text) - n, ", on %dx%d pixels (every %d of each side), MSAA 1; reference %.2f s)",
                  probeWidth, probeHeight, sampleStep, referenceSeconds);
    return text;
}

std::string BudgetChoice::json() const {
    nlohmann::json j;
    j["goal"] = goal;
    j["goal_value"] = goalValue;
    j["slices"] = slices;
    j["predicted_rmse"] = predictedError;
    if (measuredError >= 0.0) j["measured_rmse"] = measuredError;
    j["error_fit"] = {{"c", errorFit.c}, {"p", errorFit.p}};
    if (predictedMs >= 0.0) {
        j["predicted_ms"] = predictedMs;
        j["time_fit"] = {{"a_ms", timeFit.a}, {"b_ms_per_slice_pixel", timeFit.b}};
    }
    j["probe"] = {{"width", probeWidth}, {"height", probeHeight}, {"sample_step", sampleStep},
                  {"reference_s", referenceSeconds}};
    nlohmann::json measuredRows = nlohmann::json::array();
    for (const ErrorSample& sample : measured) measuredRows.push_back({{"slices", sample.slices}, {"rmse", sample.error}});
    j["measured"] = measuredRows;
    return j.dump();
}

std::string statsWithBudget(const std::string& stats, const BudgetChoice& choice) {
    nlohmann::json j = nlohmann::json::parse(stats);
    j["quality_budget"] = nlohmann::json::parse(choice.json());
    return j.dump(2) + "\n";
}

}  // namespace dovetail
