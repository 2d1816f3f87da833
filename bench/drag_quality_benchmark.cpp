// How well a drag's frames hold the viewer's target time: the interactive
// quality on the learned time model (ui/interactive_quality.h) against the
// proportional estimate it replaced (the last frame's ms over its slices x
// pixel share, halfway towards the newest; written out below), on one GL
// context, in alternated rounds so a slow moment of the machine falls on both.
// Each drag starts after one idle frame at the plan's quality and turns the
// camera 1 degree a frame about the scene's centre, as an orbit does; the
// controllers keep what they learned from one drag to the next, as the viewer does.
//
//   drag_quality_benchmark SCENE.json [--target-ms T] [--frames N] [--rounds R] [--msaa S]
//
// Prints, per controller: the frames' ms (median, 90th percentile), the share
// over the target by more than 25%, the median slices and resolution scale.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "io/scene_file.h"
#include "render/gl_context.h"
#include "render/slab_renderer.h"
#include "ui/interactive_quality.h"

using namespace dovetail;

namespace {

// The viewer's controller before the time model (main at ee75826).
class ProportionalQuality {
public:
    explicit ProportionalQuality(double targetMs) : targetMs_(targetMs) {}
    Quality choose(int fullSlices) const {
        Quality quality{false, std::min(fullSlices, InteractiveQuality::minimumSlices), 1, 1.0};
        if (msPerSlicePixelShare_ <= 0.0) return quality;
        double slices = targetMs_ / msPerSlicePixelShare_;
        if (slices >= InteractiveQuality::minimumSlices) {
            quality.slices = std::min(fullSlices, static_cast<int>(slices));
            return quality;
        }
        double scale = std::sqrt(targetMs_ / (msPerSlicePixelShare_ * quality.slices));
        quality.resolutionScale = std::clamp(scale, InteractiveQuality::lowestScale, 1.0);
        if (scale < InteractiveQuality::lowestScale) {
            const double lowest = InteractiveQuality::lowestScale;
            double slicesAtLowest = targetMs_ / (msPerSlicePixelShare_ * lowest * lowest);
            quality.slices = std::min(fullSlices, std::max(InteractiveQuality::fewestSlices, static_cast<int>(slicesAtLowest)));
        }
        return quality;
    }
    void record(const Quality& quality, double frameMs) {
        double share = quality.slices * quality.resolutionScale * quality.resolutionScale;
        double perShare = frameMs / share / std::max(1, quality.msaa);
        msPerSlicePixelShare_ = msPerSlicePixelShare_ > 0.0 ? 0.5 * (msPerSlicePixelShare_ + perShare) : perShare;
    }

private:
    double targetMs_;
    double msPerSlicePixelShare_ = 0.0;
};

struct Frame {
    double ms = 0.0;
    int slices = 0;
    double scale = 1.0;
    int ofDrag = 0;  // 0: the drag's first frame
};

double percentile(std::vector<double> values, double share) {
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, static_cast<size_t>(share * (values.size() - 1) + 0.5))];
}

void report(const char* name, const std::vector<Frame>& frames, double targetMs) {
    std::vector<double> ms, slices, scales;
    int over = 0;
    for (const Frame& frame : frames) {
        ms.push_back(frame.ms);
        slices.push_back(frame.slices);
        scales.push_back(frame.scale);
        over += frame.ms > 1.25 * targetMs;
    }
    // The drags' first frames: where a model carried over from the last drag
    // differs most from an estimate made from the idle frame.
    std::vector<double> first;
    for (const Frame& frame : frames)
        if (frame.ofDrag < 3) first.push_back(frame.ms);
    std::printf("%-14s frames %3zu  ms median %7.1f  p90 %7.1f  over 1.25 x target %5.1f%%  slices median %4.0f  "
                "scale median %.2f  first 3 of each drag: median %7.1f max %7.1f ms\n",
                name, frames.size(), percentile(ms, 0.5), percentile(ms, 0.9), 100.0 * over / frames.size(),
                percentile(slices, 0.5), percentile(scales, 0.5), percentile(first, 0.5), percentile(first, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: drag_quality_benchmark SCENE.json [--target-ms T] [--frames N] [--rounds R] [--msaa S]\n");
        return 2;
    }
    double targetMs = 60.0;
    int framesPerDrag = 30, rounds = 3, msaa = 0;
    for (int i = 2; i + 1 < argc; i += 2) {
        if (!std::strcmp(argv[i], "--target-ms")) targetMs = std::atof(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--frames")) framesPerDrag = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--rounds")) rounds = std::atoi(argv[i + 1]);
        else if (!std::strcmp(argv[i], "--msaa")) msaa = std::atoi(argv[i + 1]);
        else {
            std::fprintf(stderr, "drag_quality_benchmark: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    Scene scene = loadSceneFile(argv[1]);
    if (msaa > 0) scene.render.msaa = msaa;
    std::unique_ptr<GLContext> context = createContext("auto");
    SlabRenderer renderer;
    renderer.setScene(scene);
    const RenderSettings plan = scene.render;
    const double viewPixels = double(plan.width) * plan.height;

    auto renderAt = [&](const Quality& quality) {
        RenderSettings display = plan;
        display.width = std::max(1, static_cast<int>(std::lround(plan.width * quality.resolutionScale)));
        display.height = std::max(1, static_cast<int>(std::lround(plan.height * quality.resolutionScale)));
        display.slices = quality.slices;
        display.msaa = quality.msaa;
        renderer.render(scene, display);
        return std::pair{renderer.stats().frameMs(), double(display.width) * display.height};
    };
    auto orbit = [&] {
        const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(1.0), scene.camera.up);
        scene.camera.eye = scene.camera.center + glm::dvec3(turn * glm::dvec4(scene.camera.eye - scene.camera.center, 0.0));
    };
    renderAt(Quality{true, plan.slices, plan.msaa, 1.0});  // uploads and shaders, untimed
    // Render targets at the drag's smaller sizes are made on first use: one
    // untimed pass over the sizes a drag visits, so neither controller pays them.
    for (double scale = 1.0; scale >= InteractiveQuality::lowestScale - 1e-9; scale -= 0.01)
        renderAt(Quality{false, InteractiveQuality::fewestSlices, 1, scale});

    InteractiveQuality learned(targetMs);
    ProportionalQuality proportional(targetMs);
    std::vector<Frame> learnedFrames, proportionalFrames;
    for (int round = 0; round < rounds; ++round)
        for (int turn = 0; turn < 2; ++turn) {
            const int which = (turn + round) % 2;  // each goes first in every other round
            const Quality full{true, plan.slices, plan.msaa, 1.0};
            auto [idleMs, idlePixels] = renderAt(full);
            if (which == 0) learned.record(full, idlePixels, idleMs);
            else proportional.record(full, idleMs);
            for (int frame = 0; frame < framesPerDrag; ++frame) {
                orbit();
                const Quality quality =
                    which == 0 ? learned.choose(true, plan.slices, plan.msaa, viewPixels) : proportional.choose(plan.slices);
                auto [ms, pixels] = renderAt(quality);
                if (which == 0) learned.record(quality, pixels, ms);
                else proportional.record(quality, ms);
                (which == 0 ? learnedFrames : proportionalFrames).push_back({ms, quality.slices, quality.resolutionScale, frame});
                if (frame < 3)
                    std::printf("round %d %-12s frame %d: %3d slices at %.2f, %6.1f ms\n", round,
                                which == 0 ? "time model" : "proportional", frame, quality.slices,
                                quality.resolutionScale, ms);
            }
        }
    std::printf("%s, %dx%d, plan %d slices msaa %d, target %.0f ms, %d rounds of %d drag frames each\n", argv[1],
                plan.width, plan.height, plan.slices, plan.msaa, targetMs, rounds, framesPerDrag);
    report("time model", learnedFrames, targetMs);
    report("proportional", proportionalFrames, targetMs);
    const TimeModel& model = learned.model();
    std::printf("learned: %.2f ms + %.4g ms per slice x megapixel%s\n", model.a, model.b * 1e6,
                learned.fixedPartLearned() ? "" : " (fixed part not learned: through the origin)");
    return 0;
}
