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

double extinctionFromOpacity(double alpha, double unitDistance) {
    return -std::log1p(-std::clamp(alpha, 0.0, kMaxOpacity)) / unitDistance;
}

double TransferFunction::maxOpacity(double low, double high) const {
    double most = std::max(evaluate(low).a, evaluate(high).a);
    for (const TransferPoint& p : points)
        if (p.scalar > low && p.scalar < high) most = std::max(most, p.rgba.a);
    return most;
}

double TransferFunction::extinction(double scalar) const {
    return extinctionFromOpacity(evaluate(scalar).a, unitDistance);
}

}  // namespace dovetail
