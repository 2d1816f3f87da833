#include "app/sweep_command.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <tuple>

#include <unistd.h>

#include "app/command_line.h"
#include "app/stats_output.h"
#include "app/sweep_plan.h"
#include "app/plot_script.h"
#include "app/sweep_results.h"
#include "io/image_file.h"
#include "io/input_error.h"
#include "io/scene_file.h"
#include "render/error_metrics.h"
#include "render/gl_context.h"
#include "render/reference/reference_renderer.h"
#include "render/slab_renderer.h"

namespace dovetail {

const char* const kSweepUsage =
    "dovetail sweep SCENE.json [options]: frame time against error, one row per setting\n"
    "  --size 300,512x256     image sizes, N or WIDTHxHEIGHT (default: the scene's)\n"
    "  --slices 32,64,128     slice counts (default: the scene's)\n"
    "  --msaa 1,4             samples per pixel (default: the scene's)\n"
    "  --order none,bsp,adaptive,per-pixel  intra-slab orders (default: the scene's; per-pixel at MSAA 1 only)\n"
    "  --attenuation-correction on,off      the per-fragment slab correction (default: on)\n"
    "  --preintegration off,on  pre-integrated slabs, render.preintegration (default: the scene's)\n"
    "  --substeps 2,4,8       ramps per share with pre-integration, render.preintegration_substeps\n"
    "                         (1 to 64; default: the scene's; needs --preintegration on or the scene's)\n"
    "  --frames N             timed frames per setting (default 20)\n"
    "  --warmup N             untimed frames before them (default 3, as render --bench)\n"
    "  --reference exact|slab the error's reference (default exact: once per size; slab: per size and slices)\n"
    "  --reference-image R.pfm  a precomputed exact reference, used for the size it has\n"
    "  --reference-msaa 1|same  the references' samples per pixel: 1 (pixel centres, the default) or the\n"
    "                         setting's MSAA (the reference's own sample pattern, reference_renderer.h)\n"
    "  --step-fraction F      exact reference step, a fraction of the smallest voxel (0.125)\n"
    "  --threads N            reference threads (default: one per core)\n"
    "  --csv OUT.csv          the rows as CSV\n"
    "  --json OUT.json        the rows as a JSON array\n"
    "  --plot OUT.png         median frame time against RMSE, log axes, one curve per method\n"
    "                         (bench/plot_sweep.py: python3 with matplotlib; $DOVETAIL_PYTHON picks the interpreter)\n"
    "  --images FOLDER        every setting's image and every reference, as PFM\n"
    "  --backend NAME         auto, osmesa, egl or glfw (default auto)\n"
    "Frame time: bucketing + upload + drawing, drawing ending in glFinish, as render --bench measures it.\n"
    "Errors: linear RGB in 0..1 (not /255), as dovetail compare: rmse, max_error, share_over_1 and\n"
    "share_over_4 (the share of pixels off by more than 1/255 and 4/255). With --reference-msaa 1 the\n"
    "error at MSAA above 1 includes the difference of edge pixels' averages to their centres.\n"
    "pareto: 1 where no setting of the same size is no slower and no worse, and better in one.\n"
    "More columns: attenuation_correction, reference, reference_s (its tracing time; 0 when given),\n"
    "bucketing_ms and drawing_ms (medians), drawn_ratio, preintegration (on/off), substeps (0 when off),\n"
    "method (order, MSAA, correction and pre-integration: a curve of the plot); the JSON adds frame_ms,\n"
    "every timed frame.\n";

namespace {

namespace fs = std::filesystem;

constexpr int kDefaultFrames = 20;
constexpr int kDefaultWarmup = 3;

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string sizeName(const ImageSize& size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

// An output file's folder must exist before the sweep starts, not after it.
void requireFolderOf(const std::string& option, const std::string& path) {
    fs::path folder = fs::path(path).parent_path();
    if (!folder.empty() && !fs::is_directory(folder))
        throw UsageError(option + ": folder '" + folder.string() + "' does not exist");
}

struct SweepOptions {
    std::string scenePath;
    SweepPlan plan;
    int frames = kDefaultFrames, warmup = kDefaultWarmup;
    ReferenceOptions reference;
    bool referenceMatchesMsaa = false;     // --reference-msaa same
    std::optional<Image> givenReference;  // --reference-image
    std::string csv, json, plot, images, backend = "auto";
    std::optional<PlotScript> plotTool;
};

SweepOptions parseOptions(const std::vector<std::string>& arguments, Scene& scene) {
    CommandLine line = CommandLine::parse(
        arguments,
        {"--size", "--slices", "--msaa", "--order", "--attenuation-correction", "--preintegration", "--substeps",
         "--frames", "--warmup",
         "--reference", "--reference-msaa", "--reference-image", "--step-fraction", "--threads", "--csv", "--json",
         "--plot", "--images", "--backend"},
        {});
    if (line.positionals.size() != 1) throw UsageError("expected one scene file");
    SweepOptions options;
    options.frames = line.integer("--frames", 1, 100000).value_or(kDefaultFrames);
    options.warmup = line.integer("--warmup", 0, 100000).value_or(kDefaultWarmup);
    options.reference.threads = line.integer("--threads", 1, 256).value_or(0);
    if (auto mode = line.value("--reference"))
        if (!parseReferenceMode(*mode, options.reference.mode))
            throw UsageError("--reference: unknown reference '" + *mode + "' (valid: exact, slab)");
    if (auto samples = line.value("--reference-msaa")) {
        if (*samples != "1" && *samples != "same")
            throw UsageError("--reference-msaa: expected 1 or same, got '" + *samples + "'");
        options.referenceMatchesMsaa = *samples == "same";
    }
    if (auto fraction = line.value("--step-fraction")) {
        char* end = nullptr;
        options.reference.stepFraction = std::strtod(fraction->c_str(), &end);
        if (*end != '\0' || !(options.reference.stepFraction > 0 && options.reference.stepFraction <= 1))
            throw UsageError("--step-fraction: expected a number in (0, 1], got '" + *fraction + "'");
    }
    options.csv = line.value("--csv").value_or("");
    options.json = line.value("--json").value_or("");
    options.plot = line.value("--plot").value_or("");
    options.images = line.value("--images").value_or("");
    options.backend = line.value("--backend").value_or("auto");
    if (!options.csv.empty()) requireFolderOf("--csv", options.csv);
    if (!options.json.empty()) requireFolderOf("--json", options.json);
    if (!options.images.empty()) {
        fs::path folder = fs::path(options.images).lexically_normal();
        if (folder.filename().empty()) folder = folder.parent_path();  // "out/" is the folder out
        if (fs::exists(folder) && !fs::is_directory(folder))
            throw UsageError("--images: '" + options.images + "' is not a folder");
        requireFolderOf("--images", folder.string());
    }
    if (!options.plot.empty()) {
        if (fs::path(options.plot).extension() != ".png")
            throw UsageError("--plot " + options.plot + ": expected a .png file");
        requireFolderOf("--plot", options.plot);
    }

    options.scenePath = line.positionals[0];
    scene = loadSceneFile(options.scenePath);
    options.plan = SweepPlan::parse(line, scene.render);
    if (auto path = line.value("--reference-image")) {
        if (options.reference.mode != ReferenceMode::Exact || options.referenceMatchesMsaa)
            throw UsageError("--reference-image: only with --reference exact and --reference-msaa 1");
        options.givenReference = readImage(*path);
        ImageSize size{options.givenReference->width, options.givenReference->height};
        bool used = false;
        for (const ImageSize& swept : options.plan.sizes) used = used || swept == size;
        if (!used)
            throw UsageError("--reference-image: " + *path + " is " + sizeName(size) +
                             ", none of the sweep's sizes (--size)");
    }
    // Last, as it starts programs: a missing matplotlib is found before any work.
    if (!options.plot.empty()) options.plotTool = findPlotScript("plot_sweep.py");
    return options;
}

// The references, each computed once and kept: exact per size, slab per size
// and slice count (and per MSAA with --reference-msaa same).
class ReferenceCache {
public:
    // Traces `scene` with its render settings changed for the reference, and
    // restores them (no copy of the volumes).
    ReferenceCache(Scene& scene, const SweepOptions& options) : scene_(scene), options_(options) {}

    struct Traced {
        Image image;
        double seconds = 0.0;  // 0 when given
    };

    const Traced& referenceFor(const SweepSetting& setting) {
        const bool exact = options_.reference.mode == ReferenceMode::Exact;
        // One exact reference per size (its step is a fraction of the smallest voxel, whatever the slices).
        const int slices = exact ? options_.plan.largestSliceCount() : setting.slices;
        const int samples = options_.referenceMatchesMsaa ? setting.msaa : 1;
        // The slab reference models pre-integration (its ramps too); the exact one has neither.
        const int ramps = !exact && setting.preintegration ? setting.substeps : 0;
        auto key = std::make_tuple(setting.size.width, setting.size.height, slices, samples, ramps);
        auto found = images_.find(key);
        if (found != images_.end()) return found->second;
        if (exact && options_.givenReference && options_.givenReference->width == setting.size.width &&
            options_.givenReference->height == setting.size.height) {
            std::printf("reference exact %s: given (--reference-image)\n", sizeName(setting.size).c_str());
            return images_[key] = {*options_.givenReference, 0.0};
        }
        const RenderSettings kept = scene_.render;
        scene_.render.width = setting.size.width;
        scene_.render.height = setting.size.height;
        scene_.render.slices = slices;
        scene_.render.msaa = samples;
        scene_.render.preintegration = ramps > 0;
        if (ramps > 0) scene_.render.preintegrationSubsteps = ramps;
        auto start = std::chrono::steady_clock::now();
        Image image = renderReference(scene_, options_.reference);
        scene_.render = kept;
        const double seconds = secondsSince(start);
        if (exact)
            std::printf("reference exact %s, MSAA %d: %.2f s (step %g of the smallest voxel)\n",
                        sizeName(setting.size).c_str(), samples, seconds, options_.reference.stepFraction);
        else
            std::printf("reference slab %s, %d slices, MSAA %d%s: %.2f s\n", sizeName(setting.size).c_str(), slices,
                        samples, ramps ? (", pre-integrated, " + std::to_string(ramps) + " ramps").c_str() : "",
                        seconds);
        std::fflush(stdout);
        if (!options_.images.empty()) {
            std::string name = "reference_" + std::string(exact ? "exact" : "slab") + "_" + sizeName(setting.size) +
                               (exact ? "" : "_s" + std::to_string(slices)) +
                               (samples > 1 ? "_msaa" + std::to_string(samples) : "") +
                               (ramps ? "_preintegrated" + std::to_string(ramps) : "") + ".pfm";
            writeImage(image, (fs::path(options_.images) / name).string());
        }
        return images_[key] = {std::move(image), seconds};
    }

private:
    Scene& scene_;
    const SweepOptions& options_;
    std::map<std::tuple<int, int, int, int, int>, Traced> images_;
};

std::string imageName(const SweepSetting& s) {
    return sizeName(s.size) + "_s" + std::to_string(s.slices) + "_msaa" + std::to_string(s.msaa) + "_" +
           intraSlabOrderName(s.order) + (s.attenuationCorrection ? "" : "_uncorrected") +
           (s.preintegration ? "_preintegrated" + std::to_string(s.substeps) : "") + ".pfm";
}

// One setting on the renderer that has the scene: warm-up, timed frames, the
// last frame's image against the reference.
SweepRow measure(SlabRenderer& renderer, Scene& scene, const SweepSetting& setting, const SweepOptions& options,
                 ReferenceCache& references) {
    RenderSettings& settings = scene.render;
    settings.width = setting.size.width;
    settings.height = setting.size.height;
    settings.slices = setting.slices;
    settings.msaa = setting.msaa;
    settings.intraSlabOrder = setting.order;
    settings.attenuationCorrection = setting.attenuationCorrection;
    settings.preintegration = setting.preintegration;
    if (setting.preintegration) settings.preintegrationSubsteps = setting.substeps;
    for (int i = 0; i < options.warmup; ++i) renderer.render(scene);
    std::vector<double> total, bucketing, drawing;
    for (int i = 0; i < options.frames; ++i) {
        renderer.render(scene);
        const FrameStats& stats = renderer.stats();
        total.push_back(stats.frameMs());
        bucketing.push_back(stats.bucketingMs);
        drawing.push_back(stats.drawingMs);
    }
    SweepRow row;
    row.setting = setting;
    row.time = summarizeFrameTimes(total);
    row.frameMs = total;
    row.bucketingMs = summarizeFrameTimes(bucketing).median;
    row.drawingMs = summarizeFrameTimes(drawing).median;
    row.drawnRatio = renderer.stats().drawnRatio();
    Image image;
    renderer.readImage(image);
    if (!options.images.empty()) writeImage(image, (fs::path(options.images) / imageName(setting)).string());
    const ReferenceCache::Traced& reference = references.referenceFor(setting);
    row.error = compareImages(image, reference.image);
    row.referenceSeconds = reference.seconds;
    return row;
}

void writeOutputs(const SweepOptions& options, const std::vector<SweepRow>& rows) {
    const std::string scene = fs::path(options.scenePath).stem().string();
    const std::string reference = options.reference.mode == ReferenceMode::Exact ? "exact" : "slab";
    const std::string csv = sweepCsv(scene, reference, rows);
    if (!options.csv.empty()) writeTextFile(options.csv, csv);
    if (!options.json.empty()) writeTextFile(options.json, sweepJson(scene, reference, rows));
    if (!options.plotTool) return;
    std::string csvPath = options.csv;
    fs::path scratch;
    if (csvPath.empty()) {  // the script reads a file: a hidden one beside the plot, removed after
        fs::path plot(options.plot);
        scratch = plot.parent_path() / ("." + plot.filename().string() + ".csv");
        writeTextFile(scratch.string(), csv);
        csvPath = scratch.string();
    }
    try {
        runPlotScript(*options.plotTool, csvPath, options.plot, scene + ", error against " + reference);
    } catch (...) {
        std::error_code ignored;
        if (!scratch.empty()) fs::remove(scratch, ignored);
        throw;
    }
    std::error_code ignored;
    if (!scratch.empty()) fs::remove(scratch, ignored);
}

}  // namespace

int runSweepCommand(const std::vector<std::string>& arguments) {
    Scene scene;
    SweepOptions options;
    try {
        options = parseOptions(arguments, scene);
    } catch (const UsageError& error) {
        std::cerr << "dovetail sweep: " << error.what() << "\n\n" << kSweepUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail sweep: " << error.what() << "\n";
        return 2;
    }
    std::vector<std::string> skipped;
    const std::vector<SweepSetting> settings = options.plan.settings(skipped);
    for (const std::string& what : skipped) std::cerr << "dovetail sweep: skipped " << what << "\n";
    if (settings.empty()) {
        std::cerr << "dovetail sweep: no setting left to run\n";
        return 2;
    }

    std::unique_ptr<GLContext> context;
    try {
        context = createContext(options.backend);
    } catch (const BackendError& error) {
        std::cerr << "dovetail sweep: " << error.what() << "\n";
        return 2;
    }
    try {
        if (!options.images.empty()) fs::create_directories(options.images);
        std::printf("sweep: %s, %zu settings, %d warm-up and %d timed frames each, GL_RENDERER %s\n",
                    options.scenePath.c_str(), settings.size(), options.warmup, options.frames,
                    context->rendererName().c_str());
        std::fflush(stdout);
        ReferenceCache references(scene, options);
        SlabRenderer renderer;
        renderer.setScene(scene);
        std::vector<SweepRow> rows;
        const bool showProgress = ::isatty(STDERR_FILENO);
        for (const SweepSetting& setting : settings) {
            references.referenceFor(setting);  // first, so its cost is printed before the GL rows
            rows.push_back(measure(renderer, scene, setting, options, references));
            // Progress on a terminal: a long sweep shows it is alive; scripts get the table alone.
            const SweepRow& row = rows.back();
            if (showProgress)
                std::fprintf(stderr, "[%zu/%zu] %s, %d slices, MSAA %d, %s%s%s: %.2f ms, RMSE %.3g\n", rows.size(),
                             settings.size(), sizeName(setting.size).c_str(), setting.slices, setting.msaa,
                             intraSlabOrderName(setting.order), setting.attenuationCorrection ? "" : ", correction off",
                             setting.preintegration
                                 ? (", pre-integrated, " + std::to_string(setting.substeps) + " ramps").c_str()
                                 : "",
                             row.time.median, row.error.rmse);
        }
        markParetoFront(rows);
        std::printf("%s", sweepTable(rows).c_str());
        writeOutputs(options, rows);
    } catch (const InputError& error) {
        std::cerr << "dovetail sweep: " << error.what() << "\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << "dovetail sweep: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace dovetail
