#include "render/mesh_buffers.h"

#include <algorithm>

#include "render/mesh_origin.h"

namespace dovetail {
namespace {
// Grows a storage buffer geometrically so steady-state frames never reallocate.
void uploadGrowing(GLuint buffer, size_t& capacity, const void* data, size_t bytes) {
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
    if (bytes > capacity || capacity == 0) {
        capacity = std::max({bytes, capacity * 2, size_t(256)});
        gl::BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(capacity), nullptr, GL_DYNAMIC_DRAW);
    }
    if (bytes) gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(bytes), data);
}
}  // namespace

MeshBuffers::MeshBuffers() {
    GLuint buffers[3];
    gl::GenBuffers(3, buffers);
    vertexBuffer_ = buffers[0];
    entryBuffer_ = buffers[1];
    recordBuffer_ = buffers[2];
}

MeshBuffers::~MeshBuffers() {
    GLuint buffers[3] = {vertexBuffer_, entryBuffer_, recordBuffer_};
    gl::DeleteBuffers(3, buffers);
}

void MeshBuffers::upload(const std::vector<Mesh>& meshes) {
    baseVertices_.clear();
    positions_.clear();
    firstTriangle_.clear();
    triangleCount_.clear();
    origins_.clear();
    for (size_t m = 0; m < meshes.size(); ++m) {
        const Mesh& mesh = meshes[m];
        firstTriangle_.push_back(static_cast<uint32_t>(positions_.size() / 3));
        triangleCount_.push_back(static_cast<uint32_t>(mesh.triangleCount()));
        origins_.push_back(meshOrigin(mesh));
        for (size_t i = 0; i < 3 * mesh.triangleCount(); ++i) {
            glm::vec3 p(mesh.positions[i] - origins_.back());  // subtracted in double
            glm::vec3 n = mesh.normals.empty() ? glm::vec3(0, 0, 1) : mesh.normals[i];
            positions_.push_back(p);
            baseVertices_.push_back(glm::vec4(p, static_cast<float>(m)));
            baseVertices_.push_back(glm::vec4(n, 0.0f));
        }
    }
    baseTriangles_ = static_cast<uint32_t>(positions_.size() / 3);
    uploadVertices();
}

void MeshBuffers::uploadVertices() {
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, vertexBuffer_);
    gl::BufferData(GL_SHADER_STORAGE_BUFFER,
                   static_cast<GLsizeiptr>(std::max<size_t>(1, baseVertices_.size()) * sizeof(glm::vec4)),
                   baseVertices_.empty() ? nullptr : baseVertices_.data(), GL_STATIC_DRAW);
}

void MeshBuffers::setExtraTriangles(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                    const std::vector<uint32_t>& meshIndex) {
    positions_.resize(3 * static_cast<size_t>(baseTriangles_));
    baseVertices_.resize(6 * static_cast<size_t>(baseTriangles_));
    positions_.reserve(positions_.size() + positions.size());
    baseVertices_.reserve(baseVertices_.size() + 2 * positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        positions_.push_back(positions[i]);
        baseVertices_.push_back(glm::vec4(positions[i], static_cast<float>(meshIndex[i / 3])));
        baseVertices_.push_back(glm::vec4(normals[i], 0.0f));
    }
    uploadVertices();
}

void MeshBuffers::uploadRecords(const std::vector<MeshRecord>& records) {
    uploadGrowing(recordBuffer_, recordCapacity_, records.data(), records.size() * sizeof(MeshRecord));
}

void MeshBuffers::uploadEntries(const std::vector<uint32_t>& entries) {
    uploadGrowing(entryBuffer_, entryCapacity_, entries.data(), entries.size() * sizeof(uint32_t));
}

void MeshBuffers::bind() const {
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, vertexBuffer_);
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, entryBuffer_);
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, recordBuffer_);
}

}  // namespace dovetail
