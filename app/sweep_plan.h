#pragma once
// What `dovetail sweep` measures: the lists given on its command line and
// every combination of them, in the order they are run.
#include <string>
#include <vector>

#include "app/command_line.h"
#include "scene/render_settings.h"

namespace dovetail {

struct ImageSize {
    int width = 0, height = 0;
    bool operator==(const ImageSize&) const = default;
};

// One GL run of the sweep: the render settings it changes.
struct SweepSetting {
    ImageSize size;
    int slices = 0;
    int msaa = 1;
    IntraSlabOrder order = IntraSlabOrder::None;
    bool attenuationCorrection = true;
    bool preintegration = false;
    int substeps = 0;  // ramps per share with pre-integration (render.preintegration_substeps); 0 without
};

struct SweepPlan {
    std::vector<ImageSize> sizes;
    std::vector<int> slices, msaa;
    std::vector<IntraSlabOrder> orders;
    std::vector<bool> corrections;
    std::vector<bool> preintegrations;
    std::vector<int> substeps;  // used by the settings with pre-integration on

    // Each list from its option, or the scene's own value when the option is
    // absent. Throws UsageError naming the option for a bad or repeated item.
    static SweepPlan parse(const CommandLine& line, const RenderSettings& scene);
    // Size outermost, then MSAA, order, correction, pre-integration (off, then
    // on with each substep count) and slice count. The
    // per-pixel order with MSAA above 1 is left out (the renderer refuses
    // it: its lists are per pixel); `skipped` says which were.
    std::vector<SweepSetting> settings(std::vector<std::string>& skipped) const;
    int largestSliceCount() const;
};

// "1,2,4": every item an integer in [low, high], none twice.
std::vector<int> parseIntegerList(const std::string& option, const std::string& text, int low, int high);
// "300,512x256": a square side or WIDTHxHEIGHT per item.
std::vector<ImageSize> parseSizeList(const std::string& option, const std::string& text);
// The comma-separated items, empty ones kept (so they can be refused).
std::vector<std::string> splitList(const std::string& text);

}  // namespace dovetail
