#include "render/medium_programs.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "shaders/polygon.frag.h"
#include "shaders/polygon.vert.h"
#include "shaders/slice.frag.h"
#include "shaders/slice.vert.h"
#include "render/shown_objects.h"

namespace dovetail {

MediumPrograms::MediumPrograms(const Scene& scene, const std::vector<size_t>& volumes,
                               const std::vector<int>& capacities, bool preintegrated) {
    bool shaded = false;
    for (size_t v : volumes) shaded = shaded || scene.volumes[v].shading.enabled;
    if (preintegrated || shaded) {  // a table (or normals) per slot, on the units after every volume's
        GLint units = 0;
        gl::GetIntegerv(GL_MAX_TEXTURE_IMAGE_UNITS, &units);
        if (static_cast<GLint>(scene.volumes.size() + volumes.size()) > units)
            throw std::runtime_error("this GL context can sample at most " + std::to_string(units) +
                                     " textures at once: too few for render.preintegration or shading with " +
                                     std::to_string(volumes.size()) + " of " + std::to_string(scene.volumes.size()) +
                                     " volumes shown");
    }
    sampling.configure(scene, volumes, capacities, preintegrated);
    slice = ShaderProgram(k_slice_vert, k_slice_frag, sampling.sliceVertexPrelude(), sampling.slicePrelude());
    polygon = ShaderProgram(k_polygon_vert, k_polygon_frag, "", sampling.polygonPrelude());
    list = ShaderProgram(k_polygon_vert, k_polygon_frag, "", sampling.polygonPrelude() + "#define FRAGMENT_LISTS 1\n");
    sampling.attach({&slice, &polygon, &list});
    sliceUniforms = {slice.location("projection"), slice.location("sliceSpacing"), slice.location("orthographic")};
    for (auto [program, uniforms] : {std::pair{&polygon, &polygonUniforms}, std::pair{&list, &listUniforms}}) {
        const ShaderProgram& p = *program;
        *uniforms = {p.location("projection"),        p.location("useEntries"),   p.location("clipToSlab"),
                     p.location("slabRange"),         p.location("opaquePass"),   p.location("clipMargin"),
                     p.location("viewportSize"),      p.location("inverseProjection"),
                     p.location("correctAttenuation"), p.location("sliceSpacing"), p.location("orthographic"),
                     p.location("sliceExtent"),       p.location("piecesClippedOnCpu"), p.location("unclippedSlabs")};
    }
}

void MediumProgramCache::reset(const Scene& scene) {
    programs_.clear();
    current_ = nullptr;
    capacities_.reset(scene);
    headroomChanged_ = false;
    shading_.clear();
    for (const Volume& volume : scene.volumes) shading_.push_back(volume.shading.enabled);
}

void MediumProgramCache::setTransferHeadroom(int points) {
    if (points == capacities_.headroom()) return;
    capacities_.setHeadroom(points);
    headroomChanged_ = true;
}

bool MediumProgramCache::makeRoom(const Scene& scene) {
    bool shadingChanged = scene.volumes.size() != shading_.size();
    for (size_t v = 0; !shadingChanged && v < scene.volumes.size(); ++v)
        shadingChanged = scene.volumes[v].shading.enabled != shading_[v];
    const bool grown = capacities_.grow(scene);
    if (!grown && !shadingChanged) return false;
    shading_.clear();
    for (const Volume& volume : scene.volumes) shading_.push_back(volume.shading.enabled);
    programs_.clear();
    current_ = nullptr;
    return true;
}

void MediumProgramCache::transferFunctionsChanged(const Scene& scene, const VolumeTextures& textures) {
    ++transferVersion_;
    forScene(scene, textures, current_ ? current_->sampling.preintegrated() : scene.render.preintegration);
}

MediumPrograms& MediumProgramCache::forScene(const Scene& scene, const VolumeTextures& textures, bool preintegrated) {
    if (headroomChanged_) reset(scene);  // capacities anew, up or down
    key_.clear();
    for (size_t v = 0; v < scene.volumes.size(); ++v)
        if (contributes(scene.volumes[v])) key_.push_back(v);
    if (!current_ || current_->sampling.volumes() != key_ || current_->sampling.preintegrated() != preintegrated) {
        auto found = programs_.find({preintegrated, key_});
        if (found == programs_.end()) {
            found = programs_.emplace(std::pair{preintegrated, key_},
                                      std::make_unique<MediumPrograms>(scene, key_, capacities_.perVolume(), preintegrated)).first;
            ++built_;
        }
        current_ = found->second.get();
    }
    if (current_->transferVersion != transferVersion_) {
        current_->sampling.setTransferFunctions(scene, textures);
        current_->transferVersion = transferVersion_;
    }
    return *current_;
}

}  // namespace dovetail
