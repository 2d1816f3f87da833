#pragma once
// The volumes as the shaders sample them: the code generated for the scene's
// volumes and transfer point capacities (slice_shader.h), and the uniforms that
// code reads in every program built with it (transfer functions, value maps,
// placements, opacity scales). What is drawn when and how it is blended, the
// compositing, is the renderer's (slab_renderer.h).
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_view.h"
#include "render/gradient_textures.h"
#include "render/preintegration_textures.h"
#include "render/shader_program.h"
#include "render/volume_shading.h"
#include "render/volume_textures.h"
#include "scene/scene.h"

namespace dovetail {

// The uniforms through which a program samples the scene's volumes.
struct MediumUniforms {
    GLint transferSegment = -1, transferDelta = -1;
    std::vector<GLint> textureFromEye, valueToScalar, unitDistance, extinctionScale;
    std::vector<GLint> tableFromValue;  // pre-integration (absent otherwise: -1)
    GLint preintegrationSubsteps = -1;  // pre-integration
    // `tableUnit`: the texture unit of slot 0's pre-integration table.
    void locate(const ShaderProgram& program, const std::vector<size_t>& volumes, int tableUnit);
};

class VolumeSampling {
public:
    // The code samples `volumes` of the scene (indices, in slot order), each
    // unrolled for `capacities[v]` points (scene volume v's, at least its
    // point count: the spare terms add exact zeros, transfer_capacity.h); the
    // others are not in it at all.
    // `preintegrated`: render.preintegration of the settings rendered (other code).
    void configure(const Scene& scene, const std::vector<size_t>& volumes, const std::vector<int>& capacities,
                   bool preintegrated);
    const std::vector<size_t>& volumes() const { return volumes_; }
    bool preintegrated() const { return preintegrated_; }
    // Whether each slot's code shades its emission (volume_shading.h).
    const std::vector<bool>& shaded() const { return shaded_; }
    // Preludes for the programs (right after #version): the slice vertex
    // shader's VOLUME_COUNT, and the fragment code for slices and polygons.
    std::string sliceVertexPrelude() const;
    std::string slicePrelude() const;
    std::string polygonPrelude() const;
    // Programs built with these preludes: their uniforms are located, each
    // slot's sampler set to its volume's texture unit (VolumeTextures::bind),
    // and set from here on. Replaces the programs attached before.
    void attach(std::initializer_list<const ShaderProgram*> programs);
    // The transfer functions and value maps (after configure, and after a
    // transfer function changed within its capacity).
    void setTransferFunctions(const Scene& scene, const VolumeTextures& textures);
    // Each frame: where the volumes are, and their opacity scales.
    void setFrame(const Scene& scene, const FrameView& view, const VolumeTextures& textures);
    // Each frame, when preintegrated: render.preintegration_substeps of the
    // settings rendered (a uniform: changing it builds nothing).
    void setPreintegrationSubsteps(int substeps);

private:
    struct Attached {
        const ShaderProgram* program;
        MediumUniforms uniforms;
        VolumeShadingUniforms shading;
    };
    std::vector<size_t> volumes_;   // the scene's volume in each slot
    bool preintegrated_ = false;    // render.preintegration, as the code was generated
    // When preintegrated_: slot i's table on unit tableUnit_ + i, after every
    // scene volume's unit (the volumes keep their scene index's unit).
    PreintegrationTextures tables_;
    // The shaded slots' gradients, on the same units as the tables (shading
    // is off with pre-integration), uploaded once: they depend on the voxels only.
    GradientTextures gradients_;
    int tableUnit_ = 0;
    std::vector<int> pointCapacities_;  // each slot's transfer points, as the code was generated
    int stride_ = 1;                    // the most of any slot: the uniform arrays' stride
    std::vector<bool> shaded_;          // each slot's shading, as the code was generated
    std::vector<Attached> programs_;
    std::vector<glm::mat4> textureFromEye_;  // per frame, kept for its capacity
};

}  // namespace dovetail
