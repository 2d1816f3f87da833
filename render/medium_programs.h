#pragma once
// The programs that sample the medium (slices, polygons, per-pixel lists),
// built for one set of contributing volumes (shown_objects.h): a volume that
// cannot contribute is left out of their code, so a scene renders as it would
// without it. Kept per set, so hiding and showing a volume again rebuilds
// nothing.
#include <cstdint>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "render/shader_program.h"
#include "render/transfer_capacity.h"
#include "render/volume_sampling.h"
#include "render/volume_textures.h"
#include "scene/scene.h"

namespace dovetail {

struct PolygonUniforms {
    GLint projection, useEntries, clipToSlab, slabRange, opaquePass, clipMargin, viewportSize, inverseProjection;
    GLint correctAttenuation, sliceSpacing, orthographic, sliceExtent, piecesClippedOnCpu, unclippedSlabs;
};
struct SliceUniforms {
    GLint projection = -1, sliceSpacing = -1, orthographic = -1;
};

struct MediumPrograms {
    // `volumes`: the scene's volumes the code samples, in slot order;
    // `capacities`: the transfer points its code holds per scene volume;
    // `preintegrated`: render.preintegration (other code, and its tables).
    MediumPrograms(const Scene& scene, const std::vector<size_t>& volumes, const std::vector<int>& capacities,
                   bool preintegrated);
    ShaderProgram slice, polygon, list;  // list: polygon.frag storing per-pixel lists
    SliceUniforms sliceUniforms;
    PolygonUniforms polygonUniforms{}, listUniforms{};
    VolumeSampling sampling;
    uint64_t transferVersion = 0;  // of the transfer functions its uniforms hold
};

class MediumProgramCache {
public:
    // A new scene: every program is dropped, the capacities set anew.
    void reset(const Scene& scene);
    // Spare transfer points the programs hold per volume (transfer_capacity.h):
    // another number rebuilds the programs at the next forScene, once.
    void setTransferHeadroom(int points);
    // Transfer functions that gained points past their capacity (the code
    // unrolls them), or shading turned on or off: capacities grow and every
    // program is dropped; otherwise, nothing. Whether the programs were dropped.
    bool makeRoom(const Scene& scene);
    // The transfer functions changed (within their capacities): set in the
    // programs of this frame's set now (they throw if a function outgrew
    // its capacity), in the others when next used.
    void transferFunctionsChanged(const Scene& scene, const VolumeTextures& textures);
    // The programs for the scene's contributing volumes and `preintegrated`
    // (render.preintegration of the settings rendered), built on the set's
    // first use, their transfer functions up to date.
    MediumPrograms& forScene(const Scene& scene, const VolumeTextures& textures, bool preintegrated);
    // Sets built since the renderer was made.
    int built() const { return built_; }
    // The contributing volumes of the last forScene.
    const std::vector<size_t>& volumes() const { return key_; }

private:
    // Keyed by render.preintegration and the set: the code differs in both.
    std::map<std::pair<bool, std::vector<size_t>>, std::unique_ptr<MediumPrograms>> programs_;
    TransferCapacities capacities_;  // every volume's, as the programs were built
    bool headroomChanged_ = false;
    std::vector<bool> shading_;      // every volume's shading.enabled, as the programs were built
    std::vector<size_t> key_;       // per frame, kept for its capacity
    MediumPrograms* current_ = nullptr;
    uint64_t transferVersion_ = 1;
    int built_ = 0;
};

}  // namespace dovetail
