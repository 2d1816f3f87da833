// What replay adds to a frame (the issue: under 5% of `render`'s frame time):
// a session's frames rendered twice in one process, on one GL context,
//   replay:  SessionPlayer::advanceTo the frame's time, RendererUpdate, render, read back
//   render:  the same state set beforehand (untimed), then render and read back
// interleaved over ROUNDS rounds, so a slow moment of the machine falls on both.
// Every frame of the two passes must be the same image (same states).
//
//   replay_overhead_benchmark SESSION.jsonl [--fps F] [--width W --height H] [--slices N] [--rounds R]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "render/renderer_update.h"
#include "edit/command_registry.h"
#include "edit/document.h"
#include "edit/session_player.h"
#include "io/image_file.h"
#include "io/scene_file.h"
#include "io/session_file.h"
#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "ui/replay_timeline.h"

using namespace dovetail;
using Clock = std::chrono::steady_clock;

namespace {

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: %s SESSION.jsonl [--fps F] [--width W --height H] [--slices N] [--rounds R]\n", argv[0]);
        return 2;
    }
    const std::string sessionPath = argv[1];
    double fps = 30.0;
    int width = 256, height = 256, slices = 0, rounds = 5;
    for (int i = 2; i + 1 < argc; i += 2) {
        std::string name = argv[i], value = argv[i + 1];
        if (name == "--fps") fps = std::atof(value.c_str());
        else if (name == "--width") width = std::atoi(value.c_str());
        else if (name == "--height") height = std::atoi(value.c_str());
        else if (name == "--slices") slices = std::atoi(value.c_str());
        else if (name == "--rounds") rounds = std::atoi(value.c_str());
        else {
            std::fprintf(stderr, "unknown option %s\n", name.c_str());
            return 2;
        }
    }
    try {
        const SessionFile session = readSessionFile(sessionPath);
        const std::string scenePath = (std::filesystem::path(session.directory) / session.header.scene).string();
        Scene scene = loadSceneFile(scenePath);
        scene.render.width = width;
        scene.render.height = height;
        if (slices > 0) scene.render.slices = slices;
        std::set<std::string> pinned = {"width", "height"};
        if (slices > 0) pinned.insert("slices");

        // The frames' times, as `replay --fps` samples them, and each one's state.
        const double end = session.events.empty() ? 0.0 : session.events.back().t;
        std::vector<double> times;
        for (long k = 0;; ++k) {
            times.push_back(double(k) / fps);
            if (times.back() >= end) break;
        }
        std::vector<std::vector<nlohmann::json>> states;
        {
            Document document{Scene(scene)};
            SessionPlayer player(document, session, pinned);
            for (double t : times) {
                player.advanceTo(t);
                states.push_back(stateChanges(document.scene()));
            }
        }

        std::unique_ptr<GLContext> context = createContext("auto");
        std::vector<double> replayMs, renderMs;
        Image replayed, rendered;
        size_t differing = 0;
        for (int round = 0; round < rounds; ++round) {
            Document replayDocument{Scene(scene)}, renderDocument{Scene(scene)};
            SlabRenderer replayRenderer, renderRenderer;
            RendererUpdate replayUpdate, renderUpdate;
            // The uploads, once per process in both commands: not per frame.
            replayUpdate.apply(replayRenderer, replayDocument.scene(), replayDocument.changes());
            replayDocument.clearChanges();
            renderUpdate.apply(renderRenderer, renderDocument.scene(), renderDocument.changes());
            renderDocument.clearChanges();
            SessionPlayer player(replayDocument, session, pinned);
            double replayTotal = 0.0, renderTotal = 0.0;
            for (size_t frame = 0; frame < times.size(); ++frame) {
                Clock::time_point start = Clock::now();
                player.advanceTo(times[frame]);
                replayUpdate.apply(replayRenderer, replayDocument.scene(), replayDocument.changes());
                replayDocument.clearChanges();
                replayRenderer.render(replayDocument.scene());
                replayRenderer.readImage(replayed);
                replayTotal += millisecondsSince(start);

                for (const nlohmann::json& change : states[frame])
                    renderDocument.execute(CommandRegistry::standard().fromJson(change, renderDocument.scene(), "state"));
                renderUpdate.apply(renderRenderer, renderDocument.scene(), renderDocument.changes());
                renderDocument.clearChanges();
                start = Clock::now();
                renderRenderer.render(renderDocument.scene());
                renderRenderer.readImage(rendered);
                renderTotal += millisecondsSince(start);
                differing += !(replayed.width == rendered.width && replayed.height == rendered.height &&
                               replayed.pixels == rendered.pixels);
            }
            replayMs.push_back(replayTotal / double(times.size()));
            renderMs.push_back(renderTotal / double(times.size()));
        }
        const double replay = median(replayMs), render = median(renderMs);
        std::printf("session %s: %zu frames at %g fps, %dx%d, %d slices, %d rounds\n", sessionPath.c_str(), times.size(),
                    fps, width, height, scene.render.slices, rounds);
        std::printf("replay  %.3f ms a frame (median of the rounds' means)\n", replay);
        std::printf("render  %.3f ms a frame\n", render);
        std::printf("overhead %+.2f%%\n", 100.0 * (replay / render - 1.0));
        if (differing) {
            std::fprintf(stderr, "%zu frames differ between the passes: not the same states\n", differing);
            return 1;
        }
        return 0;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "replay_overhead_benchmark: %s\n", error.what());
        return 2;
    }
}
