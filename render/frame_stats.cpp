#include "render/frame_stats.h"

namespace dovetail {

std::string fragmentListReport(const FrameStats& stats) {
    const int defaultLayers = 32;  // fragment_resolve.frag before any growth
    auto nodes = [](int count) { return std::to_string(count) + (count == 1 ? " node" : " nodes") + " a pixel"; };
    bool grown = stats.fragmentBudgetUsed > stats.fragmentBudgetAsked || stats.fragmentLayersUsed > defaultLayers;
    if (!stats.fragmentOverflow && !grown && !stats.fragmentFallbackToBsp) return "";
    std::string text = "per-pixel: ";
    if (!stats.fragmentOverflow)
        return text + "the lists hold " + nodes(stats.fragmentBudgetUsed) + " and " +
               std::to_string(stats.fragmentLayersUsed) + " layers, grown from a budget of " +
               nodes(stats.fragmentBudgetAsked) + " for an earlier frame";
    text += "the lists overflowed (" + std::to_string(stats.fragmentOverflow) + " fragments, or pixels over " +
            std::to_string(defaultLayers) + " layers, beyond a budget of " + nodes(stats.fragmentBudgetAsked) + "); ";
    if (stats.fragmentFallbackToBsp) return text + "more than they can hold: the frame was drawn in the bsp order";
    return text + "grown to " + nodes(stats.fragmentBudgetUsed) + " and " + std::to_string(stats.fragmentLayersUsed) +
           " layers, the frame was drawn again: it is complete";
}

}  // namespace dovetail
