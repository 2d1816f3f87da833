#pragma once
// What of the scene the renderers draw: a hidden mesh is not drawn at all; a
// hidden volume, or one whose opacity is scaled to 0, adds no medium and does
// not set the slices' depth range (so it renders as if it were not there).
#include "scene/mesh.h"
#include "scene/volume.h"

namespace dovetail {

inline bool drawn(const Mesh& mesh) { return mesh.visible; }
// The factor on the volume's extinction: its opacity scale, or 0 when hidden.
inline double extinctionScale(const Volume& volume) { return volume.visible ? volume.opacityScale : 0.0; }
inline bool contributes(const Volume& volume) { return extinctionScale(volume) > 0.0; }

}  // namespace dovetail
