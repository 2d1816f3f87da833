#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

// One control point: at `scalar`, emission colour rgb and opacity a of a layer
// `unitDistance` mm thick.
struct TransferPoint {
    double scalar = 0.0;
    glm::dvec4 rgba{0.0};

    bool operator==(const TransferPoint&) const = default;
};

// Opacity is capped just below 1 so that extinction stays finite: a fully
// opaque layer of unit_distance then passes 1e-7 of the light.
constexpr double kMaxOpacity = 1.0 - 1e-7;
// Scene files may give at most this many points per transfer function.
constexpr int kMaxTransferPoints = 64;

// Piecewise linear in scalar between the points (sorted, increasing), clamped
// beyond them. Every renderer evaluates exactly this; the GPU in float.
struct TransferFunction {
    std::vector<TransferPoint> points;
    double unitDistance = 1.0;

    bool operator==(const TransferFunction&) const = default;

    glm::dvec4 evaluate(double scalar) const;
    // Extinction per mm at `scalar`: sigma = -ln(1 - a) / unitDistance.
    double extinction(double scalar) const;
    // The largest opacity over scalars in [low, high] (at an end or a point).
    double maxOpacity(double low, double high) const;
};

// Extinction per mm of a layer `unitDistance` mm thick with opacity `alpha`.
double extinctionFromOpacity(double alpha, double unitDistance);

}  // namespace dovetail
