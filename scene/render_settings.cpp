#include "scene/render_settings.h"

#include <algorithm>

namespace dovetail {

const char* intraSlabOrderName(IntraSlabOrder order) {
    switch (order) {
        case IntraSlabOrder::None: return "none";
        case IntraSlabOrder::Bsp: return "bsp";
        case IntraSlabOrder::Adaptive: return "adaptive";
        case IntraSlabOrder::PerPixel: return "per-pixel";
    }
    return "none";
}

const char* slabAssignmentName(SlabAssignment assignment) {
    switch (assignment) {
        case SlabAssignment::Buckets: return "buckets";
        case SlabAssignment::Naive: return "naive";
        case SlabAssignment::ActiveList: return "active-list";
        case SlabAssignment::CpuClip: return "cpu-clip";
    }
    return "buckets";
}

bool parseSlabAssignment(const std::string& name, SlabAssignment& assignment) {
    for (SlabAssignment a : {SlabAssignment::Buckets, SlabAssignment::Naive, SlabAssignment::ActiveList,
                             SlabAssignment::CpuClip})
        if (name == slabAssignmentName(a)) {
            assignment = a;
            return true;
        }
    return false;
}

std::string settingsConflict(const RenderSettings& settings) {
    if (settings.intraSlabOrder == IntraSlabOrder::PerPixel && settings.msaa > 1)
        return "intra_slab_order per-pixel needs msaa 1 (its lists are per pixel), not " + std::to_string(settings.msaa);
    double samples = double(settings.width) * settings.height * std::max(1, settings.msaa);
    if (samples > kMaxSamplesInAll)
        return std::to_string(settings.width) + " x " + std::to_string(settings.height) + " pixels x " +
               std::to_string(settings.msaa) + " samples is more than " +
               std::to_string(static_cast<long long>(kMaxSamplesInAll)) +
               " samples in all (the float target takes 20 bytes a sample)";
    return "";
}

bool parseIntraSlabOrder(const std::string& name, IntraSlabOrder& order) {
    if (name == "none") {
        order = IntraSlabOrder::None;
        return true;
    }
    if (name == "bsp") {
        order = IntraSlabOrder::Bsp;
        return true;
    }
    if (name == "per-pixel") {
        order = IntraSlabOrder::PerPixel;
        return true;
    }
    if (name == "adaptive") {
        order = IntraSlabOrder::Adaptive;
        return true;
    }
    return false;
}

}  // namespace dovetail
