#include "app/replay_command.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include <unistd.h>

#include "app/command_line.h"
#include "app/plot_script.h"
#include "app/session_video.h"
#include "app/stats_output.h"
#include "edit/document.h"
#include "edit/session_player.h"
#include "io/image_file.h"
#include "io/input_error.h"
#include "io/plan_file.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "io/session_scene.h"
#include "render/error_metrics.h"
#include "render/gl_context.h"
#include "render/reference/reference_renderer.h"
#include "render/renderer_update.h"
#include "render/sample_positions.h"
#include "render/slab_renderer.h"
#include "scene/scene_objects.h"

namespace dovetail {

const char* const kReplayUsage =
    "dovetail replay SESSION.jsonl -o DIR [options]\n"
    "  renders the session's frames, headless, to DIR/frame_000000.png ... (docs/session-format.md)\n"
    "  --fps F                sample the timeline F times a second (default 30): frame k shows every event\n"
    "                         with t <= k / F, up to the first sample at or after the last event\n"
    "  --every-event          one frame after each event instead\n"
    "  --until T              stop the timeline at T seconds (the state: every event with t <= T)\n"
    "  --format png|pfm       frame files (default png)\n"
    "  --video OUT.mp4        the frames as a video (OpenCV, mp4v), at F frames a second (30 with --every-event)\n"
    "  --stats FRAMES.csv     per-frame figures (time, stages, triangles, bsp, sort, overflow, error)\n"
    "  --error-vs exact|slab  error against the CPU reference in the CSV ...\n"
    "  --error-every N        ... every N frames (default 10; frame 0 always)\n"
    "  --plot OUT.png         frame time, triangles drawn and bucketing/sort time over the frames\n"
    "                         (bench/plot_session.py: python3 with matplotlib)\n"
    "  --width W --height H --slices N --msaa S --order O  override the scene's render settings for the whole\n"
    "                         replay (the session's render events keep their other keys)\n"
    "  --backend NAME         auto, osmesa or egl (default auto)\n"
    "  --save-plan PLAN.json  the state at the end as a plan\n"
    "  --force                replay on a scene file whose SHA-256 is not the recorded one (warns; only\n"
    "                         sessions of format 1: later ones carry their starting scene)\n"
    "Bad input exits 2 and writes nothing: DIR is filled under a temporary name and renamed at the end.\n";

namespace {

namespace fs = std::filesystem;

struct Options {
    std::string session, output;
    std::optional<double> fps;  // empty with --every-event
    std::optional<double> until;
    std::string format = "png";
    std::string video, stats, plot, plan;
    std::optional<ReferenceMode> errorVs;
    int errorEvery = 10;
    std::string backend = "auto";
    bool force = false;
};

double positiveNumber(const CommandLine& line, const std::string& name, bool zeroAllowed) {
    std::string text = *line.value(name);
    char* end = nullptr;
    double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(value) || value < 0 || (!zeroAllowed && value == 0))
        throw UsageError(name + ": expected a " + (zeroAllowed ? "finite number of at least 0" : "positive number") +
                         ", got '" + text + "'");
    return value;
}

// A folder for `path` must exist for it to be written at the end.
void expectFolderFor(const std::string& option, const std::string& path, const std::string& extension) {
    fs::path target(path);
    fs::path folder = target.parent_path().empty() ? fs::path(".") : target.parent_path();
    if (!fs::is_directory(folder)) throw InputError(option + " " + path, "", "the folder " + folder.string() + " does not exist");
    if (!extension.empty() && target.extension() != extension)
        throw UsageError(option + " " + path + ": expected a " + extension + " file");
}

Options parseOptions(const CommandLine& line) {
    Options options;
    if (line.positionals.size() != 1) throw UsageError("expected one session file");
    options.session = line.positionals[0];
    if (!line.value("--output")) throw UsageError("expected -o DIR (the folder for the frames)");
    options.output = *line.value("--output");
    if (line.has("--every-event") && line.value("--fps")) throw UsageError("--fps and --every-event exclude each other");
    if (!line.has("--every-event")) options.fps = line.value("--fps") ? positiveNumber(line, "--fps", false) : 30.0;
    if (line.value("--until")) options.until = positiveNumber(line, "--until", true);
    if (auto format = line.value("--format")) {
        if (*format != "png" && *format != "pfm") throw UsageError("--format: expected png or pfm");
        options.format = *format;
    }
    options.video = line.value("--video").value_or("");
    options.stats = line.value("--stats").value_or("");
    options.plot = line.value("--plot").value_or("");
    options.plan = line.value("--save-plan").value_or("");
    if (!options.video.empty()) expectFolderFor("--video", options.video, ".mp4");
    if (!options.stats.empty()) expectFolderFor("--stats", options.stats, ".csv");
    if (!options.plot.empty()) expectFolderFor("--plot", options.plot, ".png");
    if (!options.plan.empty()) expectFolderFor("--save-plan", options.plan, ".json");
    if (auto mode = line.value("--error-vs")) {
        ReferenceMode parsed;
        if (!parseReferenceMode(*mode, parsed)) throw UsageError("--error-vs: unknown reference '" + *mode + "' (valid: exact, slab)");
        options.errorVs = parsed;
    }
    if (line.value("--error-every") && !options.errorVs) throw UsageError("--error-every needs --error-vs");
    options.errorEvery = line.integer("--error-every", 1, 1000000).value_or(10);
    options.backend = line.value("--backend").value_or("auto");
    options.force = line.has("--force");
    fs::path output(options.output);
    fs::path parent = output.parent_path().empty() ? fs::path(".") : output.parent_path();
    // The file system's answers, not usage mistakes: the message alone, without the usage after it.
    if (!fs::is_directory(parent)) throw InputError("-o " + options.output, "", "the folder " + parent.string() + " does not exist");
    if (fs::exists(output) && !(fs::is_directory(output) && fs::is_empty(output)))
        throw InputError("-o " + options.output, "", "already exists (give a new or an empty folder)");
    return options;
}

// The command line's render settings, applied to the scene and pinned: the
// session's render events leave these keys as given.
std::set<std::string> applyOverrides(const CommandLine& line, RenderSettings& settings) {
    std::set<std::string> pinned;
    if (auto w = line.integer("--width", 1, 16384)) settings.width = *w, pinned.insert("width");
    if (auto h = line.integer("--height", 1, 16384)) settings.height = *h, pinned.insert("height");
    if (auto s = line.integer("--slices", 1, 16384)) settings.slices = *s, pinned.insert("slices");
    if (auto m = line.integer("--msaa", 1, 16)) {
        if (*m & (*m - 1)) throw UsageError("--msaa: expected 1, 2, 4, 8 or 16");
        settings.msaa = *m;
        pinned.insert("msaa");
    }
    if (auto order = line.value("--order")) {
        if (!parseIntraSlabOrder(*order, settings.intraSlabOrder))
            throw UsageError("--order: unknown order '" + *order + "' (valid: none, bsp, adaptive, per-pixel)");
        pinned.insert("intra_slab_order");
    }
    return pinned;
}

// The times the frames show: k / F up to the first at or after `end`.
std::vector<double> sampleTimes(double fps, double end) {
    std::vector<double> times;
    for (long k = 0;; ++k) {
        double t = static_cast<double>(k) / fps;
        times.push_back(t);
        if (t >= end) break;
    }
    return times;
}

class ProgressBar {
public:
    explicit ProgressBar(size_t total) : total_(total), shown_(isatty(STDERR_FILENO)) {}
    void update(size_t done) {
        if (!shown_) return;
        int width = 40, filled = total_ ? static_cast<int>(width * done / total_) : width;
        std::fprintf(stderr, "\rreplay [%s%s] %zu/%zu frames", std::string(filled, '#').c_str(),
                     std::string(width - filled, ' ').c_str(), done, total_);
        if (done == total_) std::fputc('\n', stderr);
        std::fflush(stderr);
    }

private:
    size_t total_;
    bool shown_;
};

std::string csvHeader() {
    return "frame,t,frame_ms,bucketing_ms,upload_ms,drawing_ms,triangles_drawn,drawn_ratio,bsp_trees_built,"
           "bsp_build_ms,slabs_sorted,largest_unsorted_bound,fragment_overflow,rmse,max_abs,share_over_1\n";
}

std::string csvRow(size_t frame, double t, const FrameStats& s, const std::optional<ErrorMetrics>& error) {
    char text[512];
    std::snprintf(text, sizeof text, "%zu,%s,%.4f,%.4f,%.4f,%.4f,%zu,%.6g,%d,%.4f,%d,%.6g,%llu,", frame,
                  nlohmann::json(t).dump().c_str(), s.frameMs(), s.bucketingMs, s.uploadMs, s.drawingMs,
                  s.trianglesDrawn, s.drawnRatio(), s.bspTreesBuilt, s.bspBuildMs, s.slabsSorted,
                  s.largestUnsortedBound, static_cast<unsigned long long>(s.fragmentOverflow));
    std::string row = text;
    if (error) {
        std::snprintf(text, sizeof text, "%.6g,%.6g,%.6g", error->rmse, error->maxAbs, error->shareOver1);
        row += text;
    } else {
        row += ",,";
    }
    return row + "\n";
}

std::string frameName(size_t frame, const std::string& format) {
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06zu.%s", frame, format.c_str());
    return name;
}

// A hidden folder beside the output, removed unless kept.
struct TemporaryFolder {
    fs::path path;
    bool kept = false;
    explicit TemporaryFolder(const fs::path& output) {
        fs::path parent = output.parent_path().empty() ? fs::path(".") : output.parent_path();
        path = parent / ("." + output.filename().string() + ".partial-" + std::to_string(::getpid()));
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TemporaryFolder() {
        std::error_code ignored;
        if (!kept) fs::remove_all(path, ignored);
    }
};

int replay(const Options& options, Document& document, SessionPlayer& player) {
    std::optional<PlotScript> plotTool;
    if (!options.plot.empty()) plotTool = findPlotScript("plot_session.py");
    std::unique_ptr<GLContext> context = createContext(options.backend);
    SlabRenderer renderer;
    RendererUpdate update;

    double end = options.until ? std::min(*options.until, player.duration()) : player.duration();
    std::vector<double> times;  // per frame
    if (options.fps) {
        times = sampleTimes(*options.fps, end);
    } else {
        for (size_t i = 0; i < player.eventCount() && player.eventTime(i) <= end; ++i) times.push_back(player.eventTime(i));
        if (times.empty()) times.push_back(0.0);  // no event: the scene as it is
    }

    TemporaryFolder frames(options.output);
    std::optional<SessionVideo> video;
    std::string csv = csvHeader();
    ReferenceOptions reference;
    if (options.errorVs) reference.mode = *options.errorVs;
    ProgressBar progress(times.size());
    Image image;
    for (size_t frame = 0; frame < times.size(); ++frame) {
        // --every-event: frame k after event k; --fps: every event up to the sample time.
        if (options.fps) player.advanceTo(times[frame]);
        else if (player.eventCount() > 0) player.step();
        update.apply(renderer, document.scene(), document.changes());
        document.clearChanges();
        renderer.render(document.scene());
        renderer.readImage(image);
        writeImage(image, (frames.path / frameName(frame, options.format)).string());
        if (!options.video.empty()) {
            if (!video) video.emplace(options.video, options.fps.value_or(30.0), image.width, image.height);
            video->add(image);
        }
        std::optional<ErrorMetrics> error;
        if (options.errorVs && frame % options.errorEvery == 0) {
            // With MSAA the reference traces the context's sample positions (as render --error-vs does);
            // asked per frame, since a session's render event may change the samples.
            reference.samplePositions = querySamplePattern(document.scene().render.msaa).positions;
            error = compareImages(image, renderReference(document.scene(), reference));
        }
        csv += csvRow(frame, times[frame], renderer.stats(), error);
        progress.update(frame + 1);
    }

    // Everything is rendered: now the outputs, each whole.
    std::string statsPath = options.stats;
    std::optional<fs::path> temporaryStats;
    if (statsPath.empty() && plotTool) {
        temporaryStats = frames.path / "frames.csv";  // the plot's input, not kept
        statsPath = temporaryStats->string();
    }
    if (!statsPath.empty()) writeTextFile(statsPath, csv);
    if (plotTool) runPlotScript(*plotTool, statsPath, options.plot, fs::path(options.session).filename().string());
    if (temporaryStats) fs::remove(*temporaryStats);
    if (video) video->finish();
    if (!options.plan.empty()) savePlanFile(document.scene(), options.plan);
    fs::path output(options.output);
    if (fs::exists(output)) fs::remove(output);  // empty (checked): replaced
    fs::rename(frames.path, output);
    frames.kept = true;
    std::fprintf(stderr, "replay: %zu frames (%zu of %zu events) to %s\n", times.size(), player.applied(),
                 player.eventCount(), options.output.c_str());
    return 0;
}

}  // namespace

int runReplayCommand(const std::vector<std::string>& arguments) {
    Options options;
    CommandLine line;
    try {
        line = CommandLine::parse(arguments,
                                  {"--output", "--fps", "--until", "--format", "--video", "--stats", "--plot",
                                   "--error-vs", "--error-every", "--width", "--height", "--slices", "--msaa",
                                   "--order", "--backend", "--save-plan"},
                                  {"--every-event", "--force"});
        options = parseOptions(line);
    } catch (const UsageError& error) {
        std::cerr << "dovetail replay: " << error.what() << "\n\n" << kReplayUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail replay: " << error.what() << "\n";
        return 2;
    }
    try {
        SessionFile session = readSessionFile(options.session);
        for (const std::string& warning : session.warnings) std::cerr << "dovetail replay: warning: " << warning << "\n";
        // The scene as recording started: the header's copy, or the file it names.
        std::vector<std::string> warnings;
        Scene scene = sessionStartScene(session, options.force, warnings);
        for (const std::string& warning : warnings) std::cerr << "dovetail replay: warning: " << warning << "\n";
        std::vector<std::string> clashes = nameClashes(scene);
        if (!clashes.empty())
            throw InputError(sessionScenePath(session), "name",
                             clashes.front() + ": a session names objects, so names must be unique");
        std::set<std::string> pinned = applyOverrides(line, scene.render);
        Document document(std::move(scene));
        SessionPlayer player(document, std::move(session), pinned);
        return replay(options, document, player);
    } catch (const UsageError& error) {
        std::cerr << "dovetail replay: " << error.what() << "\n\n" << kReplayUsage;
        return 2;
    } catch (const InputError& error) {
        std::cerr << "dovetail replay: " << error.what() << "\n";
        return 2;
    } catch (const BackendError& error) {
        std::cerr << "dovetail replay: " << error.what() << "\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << "dovetail replay: " << error.what() << "\n";
        return 1;
    }
}

}  // namespace dovetail
