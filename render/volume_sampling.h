#pragma once
// The volumes as the shaders sample them: the code generated for the scene's
// volumes and transfer point counts (slice_shader.h), and the uniforms that
// code reads in every program built with it (transfer functions, value maps,
// placements, opacity scales). What is drawn when and how it is blended, the
// compositing, is the renderer's (slab_renderer.h).
#include <initializer_list>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render/frame_view.h"
#include "render/preintegration_textures.h"
#include "render/shader_program.h"
#include "render/volume_textures.h"
#include "scene/scene.h"

namespace dovetail {

// The uniforms through which a program samples the scene's volumes.
struct MediumUniforms {
    GLint transferSegment = -1, transferDelta = -1;
    std::vector<GLint> textureFromEye, valueToScalar, unitDistance, extinctionScale;
    std::vector<GLint> tableFromValue;  // pre-integration (absent otherwise: -1)
    void locate(const ShaderProgram& program, int count);
};

class VolumeSampling {
public:
    // The code samples the scene's volumes, each unrolled for its point count.
    void configure(const Scene& scene);
    // Whether the code built by configure() still fits the scene's transfer
    // functions (the same point counts) and its render.preintegration.
    bool fits(const Scene& scene) const;
    bool preintegrated() const { return preintegrated_; }
    // Preludes for the programs (right after #version): the slice vertex
    // shader's VOLUME_COUNT, and the fragment code for slices and polygons.
    std::string sliceVertexPrelude() const;
    std::string slicePrelude() const;
    std::string polygonPrelude() const;
    // Programs built with these preludes: their uniforms are located and set
    // from here on. Replaces the programs attached before.
    void attach(std::initializer_list<const ShaderProgram*> programs);
    // The transfer functions and value maps (after configure, and after a
    // transfer function changed with the same point count).
    void setTransferFunctions(const Scene& scene, const VolumeTextures& textures);
    // Each frame: where the volumes are, and their opacity scales.
    void setFrame(const Scene& scene, const FrameView& view, const VolumeTextures& textures);

private:
    struct Attached {
        const ShaderProgram* program;
        MediumUniforms uniforms;
    };
    bool preintegrated_ = false;    // render.preintegration, as the code was generated
    PreintegrationTextures tables_;  // when preintegrated_, on the units after the volumes'
    std::vector<int> pointCounts_;  // each volume's transfer points, as the code was generated
    int pointCapacity_ = 1;         // the most of any volume: the uniform arrays' stride
    std::vector<Attached> programs_;
    std::vector<glm::mat4> textureFromEye_;  // per frame, kept for its capacity
};

}  // namespace dovetail
