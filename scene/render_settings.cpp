#include "scene/render_settings.h"

namespace dovetail {

const char* intraSlabOrderName(IntraSlabOrder order) {
    switch (order) {
        case IntraSlabOrder::None: return "none";
        case IntraSlabOrder::Bsp: return "bsp";
        case IntraSlabOrder::Adaptive: return "adaptive";
    }
    return "none";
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
    if (name == "adaptive") {
        order = IntraSlabOrder::Adaptive;
        return true;
    }
    return false;
}

}  // namespace dovetail
