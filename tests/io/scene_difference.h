#pragma once
// Which field two scenes differ in, for failure messages (Scene's == says only
// whether they do).
#include <string>

#include "scene/scene.h"

namespace dovetail::testing {

inline std::string sceneDifference(const Scene& a, const Scene& b) {
    if (a == b) return "";
    if (a.volumes.size() != b.volumes.size()) return "the number of volumes";
    if (a.meshes.size() != b.meshes.size()) return "the number of meshes";
    for (size_t i = 0; i < a.volumes.size(); ++i) {
        const Volume &x = a.volumes[i], &y = b.volumes[i];
        std::string at = "volumes[" + std::to_string(i) + "].";
        if (x.id != y.id) return at + "id";
        if (x.name != y.name) return at + "name";
        if (x.dims != y.dims || !(x.voxels == y.voxels)) return at + "voxels";
        if (x.indexToLocal != y.indexToLocal) return at + "indexToLocal";
        if (x.transform != y.transform) return at + "transform";
        if (!(x.transfer == y.transfer)) return at + "transfer";
        if (x.visible != y.visible) return at + "visible";
        if (x.opacityScale != y.opacityScale) return at + "opacityScale";
        if (!(x.shading == y.shading)) return at + "shading";
        if (!(x.source == y.source)) return at + "source";
        if (!(x == y)) return at + "(modality or window)";
    }
    for (size_t i = 0; i < a.meshes.size(); ++i) {
        const Mesh &x = a.meshes[i], &y = b.meshes[i];
        std::string at = "meshes[" + std::to_string(i) + "].";
        if (x.id != y.id) return at + "id";
        if (x.name != y.name) return at + "name";
        if (x.positions != y.positions) return at + "positions";
        if (x.normals != y.normals) return at + "normals";
        if (x.transform != y.transform) return at + "transform";
        if (x.color != y.color) return at + "color";
        if (x.lit != y.lit || x.visible != y.visible) return at + "lit or visible";
        if (!(x.source == y.source)) return at + "source";
    }
    if (!(a.camera == b.camera)) return "camera";
    if (a.background != b.background) return "background";
    if (!(a.render == b.render)) return "render";
    if (a.clearances != b.clearances) return "clearances";
    if (a.scalpelPaths != b.scalpelPaths) return "scalpelPaths";
    if (a.plan.landmarks != b.plan.landmarks) return "plan.landmarks";
    if (a.plan.measurements != b.plan.measurements) return "plan.measurements";
    return "a field sceneDifference does not name";
}

}  // namespace dovetail::testing
