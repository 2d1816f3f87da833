#include "ui/transfer_editing.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dovetail {

std::optional<TransferFunction> withPointAdded(const TransferFunction& function, double scalar) {
    if (!std::isfinite(scalar) || function.points.size() >= static_cast<size_t>(kMaxTransferPoints))
        return std::nullopt;
    auto after = std::find_if(function.points.begin(), function.points.end(),
                              [&](const TransferPoint& p) { return p.scalar >= scalar; });
    if (after != function.points.end() && after->scalar == scalar) return std::nullopt;
    TransferFunction result = function;
    TransferPoint point{scalar, function.evaluate(scalar)};
    result.points.insert(result.points.begin() + (after - function.points.begin()), point);
    return result;
}

std::optional<TransferFunction> withPointRemoved(const TransferFunction& function, size_t index) {
    if (function.points.size() <= 1 || index >= function.points.size()) return std::nullopt;
    TransferFunction result = function;
    result.points.erase(result.points.begin() + static_cast<std::ptrdiff_t>(index));
    return result;
}

TransferFunction withPointMoved(const TransferFunction& function, size_t index, double scalar, double opacity,
                                double minimumGap) {
    TransferFunction result = function;
    if (index >= result.points.size()) return result;
    std::vector<TransferPoint>& points = result.points;
    double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
    if (index > 0) low = points[index - 1].scalar + minimumGap;
    if (index + 1 < points.size()) high = points[index + 1].scalar - minimumGap;
    if (std::isfinite(scalar)) {
        // Neighbours closer than two gaps leave no room: the point stays where it is.
        if (low <= high) points[index].scalar = std::clamp(scalar, low, high);
    }
    if (std::isfinite(opacity)) points[index].rgba.a = std::clamp(opacity, 0.0, 1.0);
    return result;
}

TransferFunction withPointColor(const TransferFunction& function, size_t index, const glm::dvec3& rgb) {
    TransferFunction result = function;
    if (index >= result.points.size()) return result;
    for (int c = 0; c < 3; ++c)
        result.points[index].rgba[c] = std::isfinite(rgb[c]) ? std::clamp(rgb[c], 0.0, 1.0)
                                                             : result.points[index].rgba[c];
    return result;
}

glm::dvec2 TransferCanvas::toPixel(double scalar, double opacity) const {
    double across = (scalar - scalarLow) / (scalarHigh - scalarLow);
    double up = std::sqrt(std::clamp(opacity, 0.0, 1.0));
    return origin + glm::dvec2(across * size.x, (1.0 - up) * size.y);
}

glm::dvec2 TransferCanvas::fromPixel(const glm::dvec2& pixel) const {
    glm::dvec2 share = (pixel - origin) / size;
    double scalar = scalarLow + share.x * (scalarHigh - scalarLow);
    double up = std::clamp(1.0 - share.y, 0.0, 1.0);
    return {scalar, up * up};
}

TransferCanvas canvasFor(const TransferFunction& function, double volumeLow, double volumeHigh) {
    TransferCanvas canvas;
    double low = volumeLow, high = volumeHigh;
    for (const TransferPoint& point : function.points) {
        low = std::min(low, point.scalar);
        high = std::max(high, point.scalar);
    }
    if (!(high > low)) {  // one value everywhere: a unit span around it
        low -= 0.5;
        high += 0.5;
    }
    canvas.scalarLow = low;
    canvas.scalarHigh = high;
    return canvas;
}

std::optional<size_t> pointNear(const TransferFunction& function, const TransferCanvas& canvas,
                                const glm::dvec2& cursor, double radiusPixels) {
    std::optional<size_t> nearest;
    double best = radiusPixels;
    for (size_t i = 0; i < function.points.size(); ++i) {
        double distance = glm::length(canvas.toPixel(function.points[i].scalar, function.points[i].rgba.a) - cursor);
        if (distance <= best) {
            best = distance;
            nearest = i;
        }
    }
    return nearest;
}

}  // namespace dovetail
