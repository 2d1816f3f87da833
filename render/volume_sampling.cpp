#include "render/volume_sampling.h"

#include <algorithm>
#include <stdexcept>

#include "render/shown_objects.h"
#include "render/slice_shader.h"

namespace dovetail {

void MediumUniforms::locate(const ShaderProgram& program, int count) {
    transferSegment = program.location("transferSegment");
    transferDelta = program.location("transferDelta");
    textureFromEye.clear();
    valueToScalar.clear();
    unitDistance.clear();
    extinctionScale.clear();
    tableFromValue.clear();
    program.use();
    for (int i = 0; i < count; ++i) {
        std::string index = "[" + std::to_string(i) + "]";
        textureFromEye.push_back(program.location(("textureFromEye" + index).c_str()));
        valueToScalar.push_back(program.location(("valueToScalar" + index).c_str()));
        unitDistance.push_back(program.location(("unitDistance" + index).c_str()));
        extinctionScale.push_back(program.location(("extinctionScale" + index).c_str()));
        setUniform(program.location(("voxels" + index).c_str()), i);
        tableFromValue.push_back(program.location(("tableFromValue" + index).c_str()));
        setUniform(program.location(("preintegrationTable" + index).c_str()), count + i);
    }
}

void VolumeSampling::configure(const Scene& scene) {
    pointCounts_.clear();
    pointCapacity_ = 1;
    preintegrated_ = scene.render.preintegration;
    if (!preintegrated_) tables_.release();
    for (const Volume& volume : scene.volumes) {
        pointCounts_.push_back(static_cast<int>(volume.transfer.points.size()));
        pointCapacity_ = std::max(pointCapacity_, pointCounts_.back());
    }
}

bool VolumeSampling::fits(const Scene& scene) const {
    if (scene.volumes.size() != pointCounts_.size() || scene.render.preintegration != preintegrated_) return false;
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (static_cast<int>(scene.volumes[v].transfer.points.size()) != pointCounts_[v]) return false;
    return true;
}

std::string VolumeSampling::sliceVertexPrelude() const {
    return "#define VOLUME_COUNT " + std::to_string(std::max<size_t>(1, pointCounts_.size())) + "\n";
}
std::string VolumeSampling::slicePrelude() const { return sliceShaderPrelude(pointCounts_, preintegrated_); }
std::string VolumeSampling::polygonPrelude() const { return polygonShaderPrelude(pointCounts_, preintegrated_); }

void VolumeSampling::attach(std::initializer_list<const ShaderProgram*> programs) {
    const int count = std::max<int>(1, static_cast<int>(pointCounts_.size()));
    programs_.clear();
    for (const ShaderProgram* program : programs) {
        programs_.push_back({program, {}});
        programs_.back().uniforms.locate(*program, count);
    }
}

void VolumeSampling::setTransferFunctions(const Scene& scene, const VolumeTextures& textures) {
    std::vector<glm::vec2> segments(scene.volumes.size() * pointCapacity_, glm::vec2(0.0f));
    std::vector<glm::vec4> deltas(segments.size(), glm::vec4(0.0f));
    std::vector<TransferUniforms> functions;
    for (size_t i = 0; i < scene.volumes.size(); ++i) {
        functions.push_back(transferUniforms(scene.volumes[i].transfer));
        const TransferUniforms& u = functions.back();
        if (u.pointCount > pointCapacity_)
            throw std::runtime_error("transfer function of '" + scene.volumes[i].name +
                                     "' gained points: call setScene again");
        std::copy(u.segments.begin(), u.segments.end(), segments.begin() + i * pointCapacity_);
        std::copy(u.deltas.begin(), u.deltas.end(), deltas.begin() + i * pointCapacity_);
    }
    if (preintegrated_) tables_.upload(scene, textures);  // a transfer function changed: its table too
    for (const Attached& attached : programs_) {
        attached.program->use();
        const MediumUniforms& medium = attached.uniforms;
        for (size_t i = 0; i < scene.volumes.size(); ++i) {
            setUniform(medium.unitDistance[i], functions[i].unitDistance);
            setUniform(medium.valueToScalar[i], textures.valueToScalar(i));
            if (preintegrated_) setUniform(medium.tableFromValue[i], tables_.tableFromValue(i));
        }
        if (!segments.empty()) {
            gl::Uniform2fv(medium.transferSegment, static_cast<GLsizei>(segments.size()), &segments[0].x);
            gl::Uniform4fv(medium.transferDelta, static_cast<GLsizei>(deltas.size()), &deltas[0].x);
        }
    }
}

void VolumeSampling::setFrame(const Scene& scene, const FrameView& view, const VolumeTextures& textures) {
    // Where each volume is, for the slice shader and for the polygon shader's
    // slab correction.
    glm::dmat4 worldFromEye = glm::inverse(view.eyeFromWorld);
    textureFromEye_.resize(scene.volumes.size());
    for (size_t i = 0; i < scene.volumes.size(); ++i)
        textureFromEye_[i] = glm::mat4(textures.textureFromIndex(i) * glm::inverse(scene.volumes[i].indexToWorld()) *
                                       worldFromEye);
    if (preintegrated_) tables_.bind(std::max<int>(1, static_cast<int>(scene.volumes.size())));
    // Opacity scales and visibility: read each frame, like the placements.
    for (const Attached& attached : programs_) {
        attached.program->use();
        for (size_t i = 0; i < scene.volumes.size(); ++i) {
            setUniform(attached.uniforms.extinctionScale[i], static_cast<float>(extinctionScale(scene.volumes[i])));
            setUniform(attached.uniforms.textureFromEye[i], textureFromEye_[i]);
        }
    }
}

}  // namespace dovetail
