#include "scene/render_settings.h"

namespace dovetail {

const char* intraSlabOrderName(IntraSlabOrder order) {
    switch (order) {
        case IntraSlabOrder::None: return "none";
    }
    return "none";
}

bool parseIntraSlabOrder(const std::string& name, IntraSlabOrder& order) {
    if (name == "none") {
        order = IntraSlabOrder::None;
        return true;
    }
    return false;
}

}  // namespace dovetail
