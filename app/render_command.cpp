#include "app/render_command.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>

#include "app/command_line.h"
#include "app/quality_budget.h"
#include "render/context_limits.h"
#include "app/stats_output.h"
#include "io/image_file.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "render/error_metrics.h"
#include "render/gl_context.h"
#include "render/reference/reference_renderer.h"
#include "render/sample_positions.h"
#include "render/slab_renderer.h"

namespace dovetail {

const char* const kRenderUsage =
    "dovetail render SCENE.json -o OUT.png|OUT.pfm [options]\n"
    "  --width W --height H   image size (overrides render.width/height)\n"
    "  --slices N             slice count (overrides render.slices)\n"
    "  --max-error E          the fewest slices whose RMSE against the exact reference is at most E\n"
    "                         (linear RGB 0..1, as sweep's rmse; measured on a sub-sampled image, MSAA 1)\n"
    "  --target-ms T          the most slices (least error) whose frame takes at most T ms here\n"
    "                         (time ~ a + b x slices x pixels from timed frames; the choice goes to stderr\n"
    "                         and --stats)\n"
    "  --msaa S               samples per pixel: 1, 2, 4, 8 or 16, as many as the GL context gives\n"
    "  --order none|bsp|adaptive|per-pixel  intra-slab order (overrides render.intra_slab_order)\n"
    "  --attenuation-correction on|off  the per-fragment slab correction (default on)\n"
    "  --early-termination on|off  stop a pixel once its transmittance is under 1/1024 (overrides\n"
    "                         render.early_termination; moves no channel by more than 1/1024)\n"
    "  --empty-space-skipping on|off  slices only over the visible bricks (overrides\n"
    "                         render.empty_space_skipping, default off; MSAA 1 only; the same image)\n"
    "  --slab-assignment buckets|naive|active-list|cpu-clip  how triangles reach slabs (the paper's alternatives)\n"
    "  --stats FILE.json      frame time split, slice and triangle counts, fragments shaded and skipped\n"
    "  --bench N              render N timed frames (after 3 warm-up frames), print medians\n"
    "  --backend NAME         auto, osmesa, egl or glfw (default auto: osmesa, then egl)\n"
    "  --verbose              print the GL renderer\n"
    "  --reference exact|slab render with the CPU reference instead of OpenGL (with MSAA at the\n"
    "                         sample positions of the GL context --backend gives)\n"
    "  --error-vs exact|slab  render with OpenGL and the reference; print both times and the error\n"
    "  --step-fraction F      exact reference: samples this fraction of the smallest voxel apart, closer\n"
    "                         where the transfer function is steep (default 0.125; not the slices)\n"
    "  --threads N            reference threads (default: one per core)\n"
    "  --json                 with --error-vs: print the result as JSON too\n";

namespace {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

void applyOverrides(const CommandLine& line, RenderSettings& settings) {
    if (auto w = line.integer("--width", 1, kMaxImageSide)) settings.width = *w;
    if (auto h = line.integer("--height", 1, kMaxImageSide)) settings.height = *h;
    if (auto s = line.integer("--slices", 1, kMaxSlices)) settings.slices = *s;
    if (auto m = line.integer("--msaa", 1, 16)) {
        if (*m & (*m - 1)) throw UsageError("--msaa: expected 1, 2, 4, 8 or 16");
        settings.msaa = *m;
    }
    if (auto correction = line.value("--attenuation-correction")) {
        if (*correction != "on" && *correction != "off")
            throw UsageError("--attenuation-correction: expected on or off");
        settings.attenuationCorrection = *correction == "on";
    }
    if (auto termination = line.value("--early-termination")) {
        if (*termination != "on" && *termination != "off") throw UsageError("--early-termination: expected on or off");
        settings.earlyTermination = *termination == "on";
    }
    if (auto skipping = line.value("--empty-space-skipping")) {
        if (*skipping != "on" && *skipping != "off") throw UsageError("--empty-space-skipping: expected on or off");
        settings.emptySpaceSkipping = *skipping == "on";
    }
    if (auto assignment = line.value("--slab-assignment"))
        if (!parseSlabAssignment(*assignment, settings.slabAssignment))
            throw UsageError("--slab-assignment: unknown '" + *assignment + "' (valid: buckets, naive, active-list, cpu-clip)");
    if (auto order = line.value("--order"))
        if (!parseIntraSlabOrder(*order, settings.intraSlabOrder))
            throw UsageError("--order: unknown order '" + *order + "' (valid: none, bsp, adaptive, per-pixel)");
    // The scene file's own settings were checked as it was read.
    std::string conflict = settingsConflict(settings);
    if (!conflict.empty()) throw UsageError("with the command line's settings: " + conflict);
}

// The exact reference walks a ray's stretch through the volumes in steps of
// `fraction` of the slice spacing, and that stretch spans at most every slice:
// slices / fraction steps, counted in an int.
void checkStepCount(double fraction, int slices, const std::string& text) {
    double steps = slices / fraction;
    if (steps > std::numeric_limits<int>::max() - 1.0) {
        char message[160];
        std::snprintf(message, sizeof(message), "%d slices / %.3g is %.3g steps along a ray, more than %d", slices,
                      fraction, steps, std::numeric_limits<int>::max());
        throw UsageError("--step-fraction " + text + ": " + message);
    }
}

void runBench(SlabRenderer& renderer, const Scene& scene, int frames) {
    renderer.render(scene);
    const FrameStats first = renderer.stats();  // builds what later frames reuse (the bsp trees)
    for (int i = 0; i < 2; ++i) renderer.render(scene);
    std::vector<double> total, bucketing, upload, drawing, traversal;
    for (int i = 0; i < frames; ++i) {
        renderer.render(scene);
        const FrameStats& s = renderer.stats();
        total.push_back(s.frameMs());
        bucketing.push_back(s.bucketingMs);
        upload.push_back(s.uploadMs);
        drawing.push_back(s.drawingMs);
        traversal.push_back(s.bspTraversalMs);
    }
    const FrameStats& s = renderer.stats();
    double frame = median(total);
    std::printf("bench: %dx%d, %d slices, msaa %d, %zu translucent triangles (%zu drawn, ratio %.2f)\n",
                scene.render.width, scene.render.height, s.slices, scene.render.msaa,
                s.translucentTriangles, s.trianglesDrawn, s.drawnRatio());
    std::printf("frame: median %.2f ms (%.1f frames/s), min %.2f, max %.2f over %d frames\n", frame,
                1000.0 / frame, *std::min_element(total.begin(), total.end()),
                *std::max_element(total.begin(), total.end()), frames);
    std::printf("stages (median ms): bucketing %.3f, upload %.3f, drawing %.2f\n", median(bucketing),
                median(upload), median(drawing));
    std::printf("early termination: %s, %d mask passes\n", scene.render.earlyTermination ? "on" : "off",
                s.terminationPasses);
    std::printf("empty-space skipping: %s, %d proxy boxes, %zu slice triangles\n",
                scene.render.emptySpaceSkipping ? "on" : "off", s.proxyBoxes, s.sliceTriangles);
    if (s.translucentTriangles)
        std::printf("bucketing per 10k triangles: %.3f ms\n",
                    median(bucketing) * 10000.0 / s.translucentTriangles);
    if (first.bspTreesBuilt)
        std::printf("bsp: first frame built %d trees in %.2f ms (%d groups, %zu pieces); traversal median %.3f ms\n",
                    first.bspTreesBuilt, first.bspBuildMs, first.bspGroups, s.trianglesAfterSplit, median(traversal));
}

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int renderWithReference(const Scene& scene, const ReferenceOptions& options, const std::string& output) {
    try {
        auto start = std::chrono::steady_clock::now();
        Image image = renderReference(scene, options);
        std::printf("reference (%s): %.2f s\n", options.mode == ReferenceMode::Exact ? "exact" : "slab",
                    secondsSince(start));
        if (!output.empty()) writeImage(image, output);
    } catch (const InputError& error) {
        std::cerr << "dovetail render: " << error.what() << "\n";
        return 2;
    }
    return 0;
}

void reportError(const Scene& scene, const ReferenceOptions& options, const FrameStats& stats, const Image& image,
                 bool json) {
    auto start = std::chrono::steady_clock::now();
    Image referenceImage = renderReference(scene, options);
    double seconds = secondsSince(start);
    ErrorMetrics error = compareImages(image, referenceImage);
    const char* mode = options.mode == ReferenceMode::Exact ? "exact" : "slab";
    std::printf("gl (order %s): %.2f ms; reference (%s): %.2f s\n", intraSlabOrderName(scene.render.intraSlabOrder),
                stats.frameMs(), mode, seconds);
    std::printf("error vs %s: %s\n", mode, error.line().c_str());
    if (json)
        std::printf("{\"order\": \"%s\", \"gl_frame_ms\": %.4g, \"reference\": \"%s\", \"reference_s\": %.4g, "
                    "\"error\": %s}\n",
                    intraSlabOrderName(scene.render.intraSlabOrder), stats.frameMs(), mode, seconds,
                    error.json().c_str());
}

}  // namespace

int runRenderCommand(const std::vector<std::string>& arguments) {
    CommandLine line;
    Scene scene;
    std::string output;
    ReferenceOptions reference;
    QualityBudget budget;
    try {
        line = CommandLine::parse(arguments,
                                  {"--output", "--width", "--height", "--slices", "--max-error", "--target-ms", "--msaa", "--order", "--attenuation-correction", "--early-termination",
                                   "--empty-space-skipping",
                                   "--slab-assignment", "--stats", "--bench", "--backend", "--reference", "--error-vs",
                                   "--step-fraction", "--threads"},
                                  {"--verbose", "--json"});
        if (line.positionals.size() != 1) throw UsageError("expected one scene file");
        if (!line.value("--output") && !line.value("--bench"))
            throw UsageError("expected -o OUT.png or OUT.pfm (or --bench N)");
        // Every output is checked before the scene is even read.
        output = line.outputPath("--output", {".png", ".pfm"}).value_or("");
        line.outputPath("--stats", {".json"});
        scene = loadSceneFile(line.positionals[0]);
        for (const std::string& warning : scene.warnings) std::cerr << "dovetail render: warning: " << warning << "\n";
        applyOverrides(line, scene.render);
        budget = parseQualityBudget(line);
        if (budget.any() && line.value("--reference"))
            throw UsageError("--max-error and --target-ms choose the GL renderer's slices: not with --reference");
        line.integer("--bench", 1, 100000);
        line.integer("--threads", 1, 256);
        for (const char* option : {"--reference", "--error-vs"})
            if (auto mode = line.value(option))
                if (!parseReferenceMode(*mode, reference.mode))
                    throw UsageError(std::string(option) + ": unknown reference '" + *mode + "' (valid: exact, slab)");
        if (line.value("--reference") && line.value("--error-vs"))
            throw UsageError("--reference and --error-vs exclude each other");
        if (auto fraction = line.number("--step-fraction")) {
            if (!(*fraction > 0 && *fraction <= 1))
                throw UsageError("--step-fraction: expected a number in (0, 1], got '" + *line.value("--step-fraction") + "'");
            reference.stepFraction = *fraction;
            checkStepCount(*fraction, scene.render.slices, *line.value("--step-fraction"));
        }
        reference.threads = line.integer("--threads", 1, 256).value_or(0);
    } catch (const UsageError& error) {
        std::cerr << "dovetail render: " << error.what() << "\n\n" << kRenderUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail render: " << error.what() << "\n";
        return 2;
    }

    // Without MSAA the reference needs no context; with it, the context's sample positions.
    bool referenceOnly = line.value("--reference").has_value();
    if (referenceOnly && scene.render.msaa <= 1) return renderWithReference(scene, reference, output);

    std::unique_ptr<GLContext> context;
    try {
        context = createContext(line.value("--backend").value_or("auto"));
        if (referenceOnly || line.value("--error-vs"))
            reference.samplePositions = querySamplePattern(scene.render.msaa).positions;
    } catch (const std::runtime_error& error) {  // no backend, or not that many samples
        std::cerr << "dovetail render: " << error.what() << "\n";
        return 2;
    }
    if (referenceOnly) return renderWithReference(scene, reference, output);
    if (line.has("--verbose"))
        std::cerr << "backend " << context->backendName() << ", GL_RENDERER " << context->rendererName() << "\n";
    std::string refused = contextRefuses(scene.render, queryContextLimits());
    if (!refused.empty()) {
        std::cerr << "dovetail render: " << refused << "\n";
        return 2;
    }

    try {
        SlabRenderer renderer;
        renderer.setScene(scene);
        std::optional<BudgetChoice> chosen;
        if (budget.any()) {
            chosen = budget.maxError ? chooseForMaxError(renderer, scene, *budget.maxError, reference)
                                     : chooseForTargetMs(renderer, scene, *budget.targetMs, reference);
            scene.render.slices = chosen->slices;
            std::cerr << "dovetail render: " << chosen->line() << "\n";
        }
        if (auto frames = line.integer("--bench", 1, 100000)) runBench(renderer, scene, *frames);
        renderer.setCountFragments(line.value("--stats").has_value());  // a second, untimed drawing
        renderer.render(scene);
        Image image;
        renderer.readImage(image);
        if (!output.empty()) writeImage(image, output);
        if (line.value("--error-vs")) reportError(scene, reference, renderer.stats(), image, line.has("--json"));
        if (auto stats = line.value("--stats"))
            writeTextFile(*stats, chosen ? statsWithBudget(statsJson(renderer.stats()), *chosen)
                                         : statsJson(renderer.stats()));
        // Per-pixel lists that overflowed: grown and drawn again, or drawn in the bsp order.
        if (std::string report = fragmentListReport(renderer.stats()); !report.empty())
            std::cerr << "dovetail render: " << report << "\n";
    } catch (const InputError& error) {
        std::cerr << "dovetail render: " << error.what() << "\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << "dovetail render: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace dovetail
