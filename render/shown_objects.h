#pragma once
// What of the scene the renderers draw: a hidden mesh is not drawn at all; a
// hidden volume, one whose opacity is scaled to 0, or one whose transfer
// function has zero opacity everywhere, adds no medium and does not set the
// slices' depth range (so it renders as if it were not there; the GL
// renderer leaves it out of its shaders).
#include "scene/mesh.h"
#include "scene/volume.h"

namespace dovetail {

inline bool drawn(const Mesh& mesh) { return mesh.visible; }
// The factor on the volume's extinction: its opacity scale, or 0 when hidden.
inline double extinctionScale(const Volume& volume) { return volume.visible ? volume.opacityScale : 0.0; }
// Piecewise linear between its points and constant beyond them, a transfer
// function is transparent everywhere when every point is.
inline bool opaqueSomewhere(const TransferFunction& function) {
    for (const TransferPoint& point : function.points)
        if (point.rgba.a > 0.0) return true;
    return false;
}
inline bool contributes(const Volume& volume) { return extinctionScale(volume) > 0.0 && opaqueSomewhere(volume.transfer); }

}  // namespace dovetail
