#include "render/volume_sampling.h"

#include <algorithm>
#include <stdexcept>

#include "render/shown_objects.h"
#include "render/slice_shader.h"

namespace dovetail {

void MediumUniforms::locate(const ShaderProgram& program, const std::vector<size_t>& volumes, int tableUnit) {
    transferSegment = program.location("transferSegment");
    transferDelta = program.location("transferDelta");
    preintegrationSubsteps = program.location("preintegrationSubsteps");
    textureFromEye.clear();
    valueToScalar.clear();
    unitDistance.clear();
    extinctionScale.clear();
    tableFromValue.clear();
    program.use();
    for (size_t i = 0; i < volumes.size(); ++i) {
        std::string index = "[" + std::to_string(i) + "]";
        textureFromEye.push_back(program.location(("textureFromEye" + index).c_str()));
        valueToScalar.push_back(program.location(("valueToScalar" + index).c_str()));
        unitDistance.push_back(program.location(("unitDistance" + index).c_str()));
        extinctionScale.push_back(program.location(("extinctionScale" + index).c_str()));
        setUniform(program.location(("voxels" + index).c_str()), static_cast<int>(volumes[i]));  // its texture unit
        tableFromValue.push_back(program.location(("tableFromValue" + index).c_str()));
        setUniform(program.location(("preintegrationTable" + index).c_str()), tableUnit + static_cast<int>(i));
    }
}

void VolumeSampling::configure(const Scene& scene, const std::vector<size_t>& volumes,
                               const std::vector<int>& capacities, bool preintegrated) {
    volumes_ = volumes;
    pointCapacities_.clear();
    shaded_.clear();
    stride_ = 1;
    preintegrated_ = preintegrated;
    tableUnit_ = static_cast<int>(scene.volumes.size());
    if (!preintegrated_) tables_.release();
    for (size_t v : volumes) {
        pointCapacities_.push_back(std::max(capacities.at(v), static_cast<int>(scene.volumes[v].transfer.points.size())));
        stride_ = std::max(stride_, pointCapacities_.back());
        shaded_.push_back(!preintegrated && scene.volumes[v].shading.enabled);
    }
}

std::string VolumeSampling::sliceVertexPrelude() const {
    return "#define VOLUME_COUNT " + std::to_string(std::max<size_t>(1, pointCapacities_.size())) + "\n";
}
std::string VolumeSampling::slicePrelude() const { return sliceShaderPrelude(pointCapacities_, preintegrated_, shaded_); }
std::string VolumeSampling::polygonPrelude() const { return polygonShaderPrelude(pointCapacities_, preintegrated_, shaded_); }

void VolumeSampling::attach(std::initializer_list<const ShaderProgram*> programs) {
    programs_.clear();
    for (const ShaderProgram* program : programs) {
        programs_.push_back({program, {}, {}});
        programs_.back().uniforms.locate(*program, volumes_, tableUnit_);
        programs_.back().shading.locate(*program, shaded_, tableUnit_);
    }
}

void VolumeSampling::setTransferFunctions(const Scene& scene, const VolumeTextures& textures) {
    std::vector<glm::vec2> segments(volumes_.size() * stride_, glm::vec2(0.0f));
    std::vector<glm::vec4> deltas(segments.size(), glm::vec4(0.0f));
    std::vector<TransferUniforms> functions;
    for (size_t i = 0; i < volumes_.size(); ++i) {
        const Volume& volume = scene.volumes[volumes_[i]];
        functions.push_back(transferUniforms(volume.transfer));
        const TransferUniforms& u = functions.back();
        if (u.pointCount > pointCapacities_[i])
            throw std::runtime_error("transfer function of '" + volume.name + "' outgrew the points its shaders hold: call setScene again");
        std::copy(u.segments.begin(), u.segments.end(), segments.begin() + i * stride_);
        std::copy(u.deltas.begin(), u.deltas.end(), deltas.begin() + i * stride_);
    }
    if (preintegrated_) tables_.upload(scene, volumes_, textures);  // a transfer function changed: its table too
    if (!gradients_.uploaded() &&
        std::find(shaded_.begin(), shaded_.end(), true) != shaded_.end())
        gradients_.upload(scene, volumes_, shaded_);
    for (const Attached& attached : programs_) {
        attached.program->use();
        const MediumUniforms& medium = attached.uniforms;
        for (size_t i = 0; i < volumes_.size(); ++i) {
            setUniform(medium.unitDistance[i], functions[i].unitDistance);
            setUniform(medium.valueToScalar[i], textures.valueToScalar(volumes_[i]));
            if (preintegrated_) setUniform(medium.tableFromValue[i], tables_.tableFromValue(i));
        }
        if (!segments.empty()) {
            gl::Uniform2fv(medium.transferSegment, static_cast<GLsizei>(segments.size()), &segments[0].x);
            gl::Uniform4fv(medium.transferDelta, static_cast<GLsizei>(deltas.size()), &deltas[0].x);
        }
        attached.shading.setVolumes(scene, volumes_);
    }
}

void VolumeSampling::setFrame(const Scene& scene, const FrameView& view, const VolumeTextures& textures) {
    // Where each volume is, for the slice shader and for the polygon shader's
    // slab correction.
    glm::dmat4 worldFromEye = glm::inverse(view.eyeFromWorld);
    textureFromEye_.resize(volumes_.size());
    for (size_t i = 0; i < volumes_.size(); ++i) {
        const size_t v = volumes_[i];
        textureFromEye_[i] =
            glm::mat4(textures.textureFromIndex(v) * glm::inverse(scene.volumes[v].indexToWorld()) * worldFromEye);
    }
    if (preintegrated_) tables_.bind(tableUnit_);
    if (gradients_.uploaded()) gradients_.bind(tableUnit_);
    // Opacity scales: read each frame, like the placements.
    for (const Attached& attached : programs_) {
        attached.program->use();
        for (size_t i = 0; i < volumes_.size(); ++i) {
            setUniform(attached.uniforms.extinctionScale[i], static_cast<float>(extinctionScale(scene.volumes[volumes_[i]])));
            setUniform(attached.uniforms.textureFromEye[i], textureFromEye_[i]);
        }
        attached.shading.setFrame(scene, volumes_, view);
    }
}

void VolumeSampling::setPreintegrationSubsteps(int substeps) {
    if (!preintegrated_) return;
    for (const Attached& attached : programs_) {
        attached.program->use();
        setUniform(attached.uniforms.preintegrationSubsteps, substeps);
    }
}

}  // namespace dovetail
