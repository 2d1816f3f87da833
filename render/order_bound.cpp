#include "render/order_bound.h"

#include <algorithm>
#include <limits>

#include "render/shown_objects.h"

namespace dovetail {

MediumBounds mediumBounds(const std::vector<Volume>& volumes, const std::vector<glm::dvec2>& scalarRanges) {
    MediumBounds bounds;
    bounds.color.low = glm::dvec3(std::numeric_limits<double>::max());
    bounds.color.high = glm::dvec3(-std::numeric_limits<double>::max());
    for (size_t v = 0; v < volumes.size(); ++v) {
        if (!contributes(volumes[v])) continue;
        const TransferFunction& transfer = volumes[v].transfer;
        const double low = scalarRanges[v].x, high = scalarRanges[v].y;
        // Overlapping volumes add their extinctions.
        bounds.extinction += extinctionFromOpacity(transfer.maxOpacity(low, high), transfer.unitDistance) *
                             extinctionScale(volumes[v]);
        // Piecewise linear: the colours lie between those at the ends and at the points between.
        auto include = [&](const glm::dvec4& rgba) {
            bounds.color.low = glm::min(bounds.color.low, glm::dvec3(rgba));
            bounds.color.high = glm::max(bounds.color.high, glm::dvec3(rgba));
        };
        include(transfer.evaluate(low));
        include(transfer.evaluate(high));
        for (const TransferPoint& p : transfer.points)
            if (p.scalar > low && p.scalar < high) include(p.rgba);
    }
    if (bounds.color.low.x > bounds.color.high.x) bounds.color = {};  // no volume contributes
    return bounds;
}

ColorRange shadedRange(const Mesh& mesh) {
    glm::dvec3 color(mesh.color);
    return {mesh.lit ? 0.3 * color : color, color};
}

ColorRange bandedRange(const Mesh& mesh, const BandColors& colors) {
    glm::dvec3 low = glm::min(glm::min(glm::dvec3(colors.red), glm::dvec3(colors.amber)), glm::dvec3(colors.green));
    glm::dvec3 high = glm::max(glm::max(glm::dvec3(colors.red), glm::dvec3(colors.amber)), glm::dvec3(colors.green));
    return {mesh.lit ? 0.3 * low : low, high};
}

ColorRange correctedRange(const ColorRange& shaded, const MediumBounds& medium, double mediumOpacity) {
    if (mediumOpacity <= 0.0) return shaded;
    ColorRange range = shaded;
    // The shader divides by at least 1e-4 (polygon.frag).
    const double kept = std::max(1.0 - mediumOpacity, 1e-4);
    for (int c = 0; c < 3; ++c)
        for (double color : {shaded.low[c], shaded.high[c]})
            for (double emission : {medium.color.low[c], medium.color.high[c]}) {
                double mediumDrawnInFront = (color - mediumOpacity * emission) / kept;
                double mediumDrawnBehind = (1.0 - mediumOpacity) * color + mediumOpacity * emission;
                range.low[c] = std::min({range.low[c], mediumDrawnInFront, mediumDrawnBehind});
                range.high[c] = std::max({range.high[c], mediumDrawnInFront, mediumDrawnBehind});
            }
    return range;
}

double pairBound(double alphaI, const ColorRange& i, double alphaJ, const ColorRange& j) {
    double worst = 0.0;
    for (int c = 0; c < 3; ++c) worst = std::max({worst, i.high[c] - j.low[c], j.high[c] - i.low[c]});
    return alphaI * alphaJ * worst;
}

}  // namespace dovetail
