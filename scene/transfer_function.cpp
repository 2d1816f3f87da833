#include "scene/transfer_function.h"

#include <algorithm>
#include <cmath>

namespace dovetail {

glm::dvec4 TransferFunction::evaluate(double scalar) const {
    if (points.empty()) return glm::dvec4(0.0);
    if (scalar <= points.front().scalar) return points.front().rgba;
    if (scalar >= points.back().scalar) return points.back().rgba;
    auto upper = std::upper_bound(points.begin(), points.end(), scalar,
                                  [](double s, const TransferPoint& p) { return s < p.scalar; });
    const TransferPoint& b = *upper;
    const TransferPoint& a = *(upper - 1);
    double t = (scalar - a.scalar) / (b.scalar - a.scalar);
    return a.rgba + (b.rgba - a.rgba) * t;
}

TransferTable buildTransferTable(const TransferFunction& function) {
    TransferTable table;
    if (!function.points.empty()) {
        table.scalarMin = function.points.front().scalar;
        table.scalarMax = function.points.back().scalar;
    }
    if (table.scalarMax <= table.scalarMin) {
        // A single point (or all at one scalar): a constant function over any range.
        table.scalarMin -= 0.5;
        table.scalarMax += 0.5;
    }
    table.entries.resize(TransferTable::kSize);
    for (int i = 0; i < TransferTable::kSize; ++i) {
        double scalar = table.scalarMin +
                        (table.scalarMax - table.scalarMin) * i / (TransferTable::kSize - 1);
        glm::dvec4 rgba = function.evaluate(scalar);
        double alpha = std::clamp(rgba.a, 0.0, kMaxOpacity);
        double sigma = -std::log1p(-alpha) / function.unitDistance;
        table.entries[i] = glm::vec4(glm::dvec3(rgba), sigma);
    }
    return table;
}

double TransferTable::textureCoordinate(double scalar) const {
    double u = std::clamp((scalar - scalarMin) / (scalarMax - scalarMin), 0.0, 1.0);
    return (0.5 + u * (kSize - 1)) / kSize;
}

glm::dvec4 TransferTable::lookup(double scalar) const {
    double position = std::clamp((scalar - scalarMin) / (scalarMax - scalarMin), 0.0, 1.0) *
                      (kSize - 1);
    int index = std::min(static_cast<int>(position), kSize - 2);
    double t = position - index;
    return glm::dvec4(entries[index]) * (1.0 - t) + glm::dvec4(entries[index + 1]) * t;
}

}  // namespace dovetail
