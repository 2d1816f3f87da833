#include "scene/transfer_presets.h"

#include <cmath>
#include <stdexcept>

namespace dovetail {
namespace {

TransferFunction fromPoints(std::vector<TransferPoint> points) {
    TransferFunction function;
    function.points = std::move(points);
    function.unitDistance = 1.0;
    return function;
}

}  // namespace

const std::vector<TransferPresetInfo>& transferPresets() {
    static const std::vector<TransferPresetInfo> presets = {
        {TransferPreset::CtBone, "CT bone"},
        {TransferPreset::CtSoftTissue, "CT soft tissue"},
        {TransferPreset::CtSkin, "CT skin"},
        {TransferPreset::MrT1Head, "MR T1 head"},
        {TransferPreset::FileWindow, "file's window"},
        {TransferPreset::CtBoneShaded, "CT bone, shaded"},
        {TransferPreset::MrT1HeadShaded, "MR T1 head, shaded"},
    };
    return presets;
}

// Hounsfield landmarks: air -1000, fat about -100, water 0, soft tissue and
// brain 20 to 80, trabecular bone from about 200, cortical bone 700 to 2000.
TransferFunction transferPreset(TransferPreset preset, const glm::dvec2& scalarRange) {
    switch (preset) {
        case TransferPreset::CtBoneShaded: return transferPreset(TransferPreset::CtBone, scalarRange);
        case TransferPreset::MrT1HeadShaded: return transferPreset(TransferPreset::MrT1Head, scalarRange);
        case TransferPreset::CtBone:
            // Everything below trabecular bone clear; cortical bone dense and ivory.
            return fromPoints({{-1024, {0, 0, 0, 0}},
                               {150, {0.9, 0.8, 0.7, 0}},
                               {300, {0.95, 0.85, 0.7, 0.03}},
                               {700, {1.0, 0.95, 0.85, 0.2}},
                               {1500, {1.0, 1.0, 1.0, 0.6}}});
        case TransferPreset::CtSoftTissue:
            // Fat faint and yellow, muscle and organs red, bone a little whiter and fainter than in the bone preset.
            return fromPoints({{-1024, {0, 0, 0, 0}},
                               {-200, {0.9, 0.8, 0.4, 0}},
                               {-80, {0.9, 0.8, 0.4, 0.004}},
                               {20, {0.8, 0.3, 0.25, 0.01}},
                               {80, {0.85, 0.35, 0.3, 0.03}},
                               {300, {0.95, 0.9, 0.85, 0.05}},
                               {1500, {1.0, 1.0, 1.0, 0.1}}});
        case TransferPreset::CtSkin:
            // The air-to-skin step made a thin opaque surface; everything inside hidden.
            return fromPoints({{-1024, {0, 0, 0, 0}},
                               {-600, {0.9, 0.7, 0.6, 0}},
                               {-400, {0.9, 0.7, 0.6, 0.5}},
                               {-200, {0.95, 0.75, 0.65, 0.5}},
                               {-100, {0.95, 0.75, 0.65, 0}},
                               {3000, {0.95, 0.75, 0.65, 0}}});
        case TransferPreset::MrT1Head: {
            // On T1 the background and CSF are dark, grey matter brighter and
            // white matter and fat the brightest: shares of the volume's range.
            double low = scalarRange.x, span = scalarRange.y - scalarRange.x;
            if (!(span > 0.0) || !std::isfinite(span))
                throw std::invalid_argument("MR T1 head preset: the volume's value range is empty");
            auto at = [&](double share) { return low + share * span; };
            return fromPoints({{at(0.0), {0, 0, 0, 0}},
                               {at(0.15), {0.5, 0.45, 0.45, 0}},
                               {at(0.35), {0.75, 0.65, 0.6, 0.01}},
                               {at(0.6), {0.95, 0.9, 0.85, 0.04}},
                               {at(1.0), {1.0, 1.0, 0.95, 0.08}}});
        }
        case TransferPreset::FileWindow:
            break;
    }
    throw std::invalid_argument("the file's window preset is built from a window: use windowTransfer");
}

VolumeShading presetShading(TransferPreset preset) {
    VolumeShading shading;
    if (preset == TransferPreset::CtBoneShaded) shading = {true, 0.25, 0.75, 0.35, 30.0};
    if (preset == TransferPreset::MrT1HeadShaded) shading = {true, 0.4, 0.6, 0.15, 10.0};
    return shading;
}

TransferFunction windowTransfer(double center, double width, double topOpacity) {
    if (!std::isfinite(center) || !std::isfinite(width) || !(width > 0.0))
        throw std::invalid_argument("window preset: the file gives no window (centre " + std::to_string(center) +
                                    ", width " + std::to_string(width) + ")");
    return fromPoints({{center - 0.5 * width, {0, 0, 0, 0}}, {center + 0.5 * width, {1, 1, 1, topOpacity}}});
}

}  // namespace dovetail
