#pragma once
// Ready-made transfer functions for the workstation's editor: CT bone, soft
// tissue and skin on the Hounsfield scale, an MR T1 head over the volume's own
// value range (MR intensities have no fixed unit), and a grey ramp over a
// file's display window (Volume::windowCenter and windowWidth).
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/transfer_function.h"
#include "scene/volume_shading.h"

namespace dovetail {

// The shaded presets set the same transfer function as their unshaded one,
// and gradient shading with it (presetShading).
enum class TransferPreset { CtBone, CtSoftTissue, CtSkin, MrT1Head, FileWindow, CtBoneShaded, MrT1HeadShaded };

struct TransferPresetInfo {
    TransferPreset preset;
    const char* name;  // for menus: "CT bone"
};
// Every preset, in menu order.
const std::vector<TransferPresetInfo>& transferPresets();

// The CT presets ignore `scalarRange`; MrT1Head spreads over it (the
// volume's smallest and largest voxel). Throws std::invalid_argument for
// FileWindow (it needs a window: windowTransfer) or an empty range.
TransferFunction transferPreset(TransferPreset preset, const glm::dvec2& scalarRange);

// The shading a preset sets: on for the shaded presets (bone: a strong
// diffuse term and a sharp highlight, for its surfaces; MR: more ambient and
// a softer highlight, its boundaries being gentler), off for the others.
VolumeShading presetShading(TransferPreset preset);

// A grey ramp: clear and black at or below center - width / 2, white with
// opacity `topOpacity` per mm at or above center + width / 2 (linear between),
// as a display window maps values to grey. Throws std::invalid_argument unless
// width > 0 and both are finite.
TransferFunction windowTransfer(double center, double width, double topOpacity = 0.05);

}  // namespace dovetail
