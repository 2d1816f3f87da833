#include "planning/measurements.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace dovetail {

double measurementValue(const Measurement& measurement) {
    const std::vector<glm::dvec3>& p = measurement.points;
    if (p.size() == 2) return glm::length(p[1] - p[0]);
    if (p.size() != 3) return std::numeric_limits<double>::quiet_NaN();
    const glm::dvec3 u = p[0] - p[1], v = p[2] - p[1];
    if (glm::length(u) == 0.0 || glm::length(v) == 0.0) return std::numeric_limits<double>::quiet_NaN();
    // atan2 of the sine and cosine parts: accurate near 0 and 180 degrees,
    // where acos of the normalised dot product loses half its digits.
    return glm::degrees(std::atan2(glm::length(glm::cross(u, v)), glm::dot(u, v)));
}

const char* measurementUnit(const Measurement& measurement) { return measurement.isAngle() ? "deg" : "mm"; }

std::string measurementText(const Measurement& measurement) {
    double value = measurementValue(measurement);
    if (std::isnan(value)) return measurement.name + ": undefined (an arm of zero length)";
    char text[64];
    std::snprintf(text, sizeof text, ": %.2f %s", value, measurementUnit(measurement));
    return measurement.name + text;
}

}  // namespace dovetail
