#include "scene/render_settings.h"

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
