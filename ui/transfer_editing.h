#pragma once
// Editing a transfer function's points, as the editor does, GL-free
// (tests/ui/transfer_editing_test.cpp). Each function returns the edited
// function; the editor executes it as a SetVolumeTransferFunction command
// (a drag inside one gesture). Results always satisfy the scene file's rules
// (scene-format.md): 1 to kMaxTransferPoints points, scalars strictly
// increasing, every channel in [0, 1].
#include <optional>

#include <glm/glm.hpp>

#include "scene/transfer_function.h"

namespace dovetail {

// A point added at `scalar` with the colour and opacity the function has
// there, so the curve is unchanged until the point is moved. Nothing is added
// (nullopt) at the scalar of an existing point, or when the function is full.
std::optional<TransferFunction> withPointAdded(const TransferFunction& function, double scalar);
// Without point `index`; nullopt for the last remaining point or a bad index.
std::optional<TransferFunction> withPointRemoved(const TransferFunction& function, size_t index);
// Point `index` moved to `scalar` and `opacity`: the scalar is kept strictly
// between its neighbours' (by `minimumGap`), the opacity clamped to [0, 1].
TransferFunction withPointMoved(const TransferFunction& function, size_t index, double scalar, double opacity,
                                double minimumGap);
// Point `index` with colour (rgb) set, each channel clamped to [0, 1].
TransferFunction withPointColor(const TransferFunction& function, size_t index, const glm::dvec3& rgb);

// The editor's canvas: scalar across (low at the left), opacity up on a
// square-root scale, so that the faint opacities of CT soft tissue (0.001 to
// 0.03 per mm) are as easy to grab as the dense ones of bone.
struct TransferCanvas {
    glm::dvec2 origin{0.0};  // top-left corner, pixels
    glm::dvec2 size{1.0};    // pixels
    double scalarLow = 0.0, scalarHigh = 1.0;

    glm::dvec2 toPixel(double scalar, double opacity) const;
    // The scalar and opacity at a pixel (opacity clamped to [0, 1]).
    glm::dvec2 fromPixel(const glm::dvec2& pixel) const;
    // The smallest scalar step the editor keeps between points: a thousandth of a pixel.
    double minimumGap() const { return (scalarHigh - scalarLow) / size.x * 1e-3; }
};

// The canvas span for a function over a volume: the volume's range, widened to hold every point.
TransferCanvas canvasFor(const TransferFunction& function, double volumeLow, double volumeHigh);

// The point drawn nearest the cursor within `radiusPixels`; nullopt when none.
std::optional<size_t> pointNear(const TransferFunction& function, const TransferCanvas& canvas,
                                const glm::dvec2& cursor, double radiusPixels);

}  // namespace dovetail
