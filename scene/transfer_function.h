#pragma once
#include <vector>

#include <glm/glm.hpp>

namespace dovetail {

// One control point: at `scalar`, emission colour rgb and opacity a of a layer
// `unitDistance` mm thick.
struct TransferPoint {
    double scalar = 0.0;
    glm::dvec4 rgba{0.0};
};

// Piecewise linear in scalar between the points (sorted), clamped beyond them.
struct TransferFunction {
    std::vector<TransferPoint> points;
    double unitDistance = 1.0;

    glm::dvec4 evaluate(double scalar) const;
};

// The canonical form every renderer uses: the function resampled at `kSize`
// equally spaced scalars, each entry holding emission rgb and extinction per mm
// (sigma = -ln(1 - a) / unitDistance). Between entries all four are linear.
struct TransferTable {
    static constexpr int kSize = 4096;
    double scalarMin = 0.0;
    double scalarMax = 1.0;
    std::vector<glm::vec4> entries;

    // rgb emission and extinction per mm at `scalar`.
    glm::dvec4 lookup(double scalar) const;
    // Where `scalar` falls in texture coordinates of a kSize texel 1D texture.
    double textureCoordinate(double scalar) const;
};

// Largest extinction a fully opaque point is given: alpha is capped at 1 - 1e-7
// so that sigma stays finite (a unit layer then passes 1e-7 of the light).
constexpr double kMaxOpacity = 1.0 - 1e-7;

TransferTable buildTransferTable(const TransferFunction& function);

}  // namespace dovetail
