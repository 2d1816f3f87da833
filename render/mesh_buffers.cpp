#include "render/mesh_buffers.h"

#include <algorithm>
#include <stdexcept>
#include <string>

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

// Vertex in polygon.vert: two vec4 a corner, three corners a triangle.
constexpr size_t kVerticesPerTriangle = 6;
constexpr size_t kTriangleBytes = kVerticesPerTriangle * sizeof(glm::vec4);

// A mesh's triangles relative to `origin`, as the buffers hold them.
void appendMesh(const Mesh& mesh, const glm::dvec3& origin, uint32_t index, std::vector<glm::vec3>& positions,
                std::vector<glm::vec4>& vertices) {
    for (size_t i = 0; i < 3 * mesh.triangleCount(); ++i) {
        glm::vec3 p(mesh.positions[i] - origin);  // subtracted in double
        glm::vec3 n = mesh.normals.empty() ? glm::vec3(0, 0, 1) : mesh.normals[i];
        positions.push_back(p);
        vertices.push_back(glm::vec4(p, static_cast<float>(index)));
        vertices.push_back(glm::vec4(n, 0.0f));
    }
}

void copyBytes(GLuint from, size_t fromOffset, GLuint to, size_t toOffset, size_t bytes) {
    if (bytes == 0) return;
    gl::BindBuffer(GL_COPY_READ_BUFFER, from);
    gl::BindBuffer(GL_COPY_WRITE_BUFFER, to);
    gl::CopyBufferSubData(GL_COPY_READ_BUFFER, GL_COPY_WRITE_BUFFER, static_cast<GLintptr>(fromOffset),
                          static_cast<GLintptr>(toOffset), static_cast<GLsizeiptr>(bytes));
}

GLuint newBuffer(size_t bytes) {
    GLuint buffer = 0;
    gl::GenBuffers(1, &buffer);
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, buffer);
    gl::BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_DRAW);
    return buffer;
}
}  // namespace

MeshBuffers::MeshBuffers() {
    GLuint buffers[4];
    gl::GenBuffers(4, buffers);
    vertexBuffer_ = buffers[0];
    entryBuffer_ = buffers[1];
    recordBuffer_ = buffers[2];
    valueBuffer_ = buffers[3];
}

MeshBuffers::~MeshBuffers() {
    GLuint buffers[4] = {vertexBuffer_, entryBuffer_, recordBuffer_, valueBuffer_};
    gl::DeleteBuffers(4, buffers);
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
        appendMesh(mesh, origins_.back(), static_cast<uint32_t>(m), positions_, baseVertices_);
    }
    baseTriangles_ = static_cast<uint32_t>(positions_.size() / 3);
    extraMeshes_.clear();
    extraSources_.clear();
    // A buffer of exactly the meshes' size: nothing in it is kept.
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, vertexBuffer_);
    vertexCapacity_ = std::max<size_t>(1, baseTriangles_) * kTriangleBytes;
    gl::BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(vertexCapacity_), nullptr, GL_DYNAMIC_DRAW);
    sendVertices(0, baseTriangles_);
    bands_.assign(meshes.size(), VertexBands{});
    resendValues();
}

bool MeshBuffers::uploadChanged(const std::vector<Mesh>& meshes, const ChangeReport& changes) {
    // (objects() only, inline: render/ does not link edit/.)
    bool any = false;
    for (const auto& [id, change] : changes.objects()) {
        if (!contains(change, Change::Geometry)) continue;
        for (size_t m = 0; m < meshes.size(); ++m)
            if (meshes[m].id == id) {
                uploadMesh(meshes, m);
                any = true;
            }
    }
    return any;
}

void MeshBuffers::uploadMesh(const std::vector<Mesh>& meshes, size_t index) {
    const Mesh& mesh = meshes[index];
    origins_[index] = meshOrigin(mesh);
    std::vector<glm::vec3> positions;
    std::vector<glm::vec4> vertices;
    appendMesh(mesh, origins_[index], static_cast<uint32_t>(index), positions, vertices);

    const size_t first = firstTriangle_[index], before = triangleCount_[index], after = mesh.triangleCount();
    const size_t tail = baseTriangles_ - (first + before);  // the triangles of the meshes after it
    positions_.resize(3 * static_cast<size_t>(baseTriangles_));  // the extra triangles go
    extraMeshes_.clear();
    extraSources_.clear();
    baseVertices_.resize(kVerticesPerTriangle * baseTriangles_);
    positions_.erase(positions_.begin() + 3 * first, positions_.begin() + 3 * (first + before));
    positions_.insert(positions_.begin() + 3 * first, positions.begin(), positions.end());
    baseVertices_.erase(baseVertices_.begin() + kVerticesPerTriangle * first,
                        baseVertices_.begin() + kVerticesPerTriangle * (first + before));
    baseVertices_.insert(baseVertices_.begin() + kVerticesPerTriangle * first, vertices.begin(), vertices.end());
    for (size_t m = index + 1; m < firstTriangle_.size(); ++m)
        firstTriangle_[m] = static_cast<uint32_t>(firstTriangle_[m] - before + after);
    triangleCount_[index] = static_cast<uint32_t>(after);
    baseTriangles_ = static_cast<uint32_t>(positions_.size() / 3);

    if (after != before) {
        // The meshes after it move: copied on the GPU into a new buffer (a
        // buffer cannot copy onto itself where the ranges overlap).
        const size_t bytes = std::max<size_t>(1, baseTriangles_) * kTriangleBytes;
        const size_t capacity = std::max(bytes, vertexCapacity_);
        GLuint moved = newBuffer(capacity);
        copyBytes(vertexBuffer_, 0, moved, 0, first * kTriangleBytes);
        copyBytes(vertexBuffer_, (first + before) * kTriangleBytes, moved, (first + after) * kTriangleBytes,
                  tail * kTriangleBytes);
        gl::DeleteBuffers(1, &vertexBuffer_);
        vertexBuffer_ = moved;
        vertexCapacity_ = capacity;
    }
    sendVertices(first, after);
    // Its values were for the old triangles; where the others moved, all go again.
    bands_.resize(meshes.size());
    bands_[index] = VertexBands{};
    if (after != before) {
        resendValues();
    } else {
        std::fill(values_.begin() + 3 * first, values_.begin() + 3 * (first + after), 0.0f);
        gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, valueBuffer_);
        if (after)
            gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(3 * first * sizeof(float)),
                              static_cast<GLsizeiptr>(3 * after * sizeof(float)), values_.data() + 3 * first);
    }
}

// Every vertex's value from bands_ (the base's and the extra triangles'), in
// a buffer of exactly their size (the shader tells a vertex past it by its length).
void MeshBuffers::resendValues() {
    values_.assign(3 * (static_cast<size_t>(baseTriangles_) + extraSources_.size()), 0.0f);
    for (size_t m = 0; m < bands_.size() && m < firstTriangle_.size(); ++m)
        if (bands_[m].values.size() == 3 * size_t(triangleCount_[m]))
            std::copy(bands_[m].values.begin(), bands_[m].values.end(), values_.begin() + 3 * size_t(firstTriangle_[m]));
    fillExtraValues();
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, valueBuffer_);
    const size_t bytes = std::max<size_t>(1, values_.size()) * sizeof(float);
    gl::BufferData(GL_SHADER_STORAGE_BUFFER, static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_DRAW);
    if (!values_.empty())
        gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, 0, static_cast<GLsizeiptr>(values_.size() * sizeof(float)),
                          values_.data());
    valuesUploaded_ += values_.size();
}

// The extra triangles' values, from their source triangles' in values_: the
// value at a corner is the source's interpolated at it, as the GPU does
// across the source, so a piece bands every pixel as its source would.
void MeshBuffers::fillExtraValues() {
    const size_t base = 3 * static_cast<size_t>(baseTriangles_);
    for (size_t k = 0; k < extraSources_.size(); ++k) {
        const uint32_t m = extraMeshes_[k];
        const PieceSource& source = extraSources_[k];
        const bool banded = m < bands_.size() && bands_[m].values.size() == 3 * size_t(triangleCount_[m]);
        const size_t from = 3 * (size_t(firstTriangle_[m]) + source.triangle);
        for (int c = 0; c < 3; ++c) {
            const glm::vec3& w = source.weights[c];
            values_[base + 3 * k + c] =
                banded ? w.x * values_[from] + w.y * values_[from + 1] + w.z * values_[from + 2] : 0.0f;
        }
    }
}

void MeshBuffers::setVertexBands(const std::vector<Mesh>& meshes, const MeshVertexBands& bands) {
    bands_.resize(meshes.size());
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, valueBuffer_);
    bool anyChanged = false;
    for (size_t m = 0; m < meshes.size() && m < firstTriangle_.size(); ++m) {
        auto found = bands.find(meshes[m].id);
        const VertexBands none;
        const VertexBands& wanted = found == bands.end() ? none : found->second;
        if (!wanted.values.empty() && wanted.values.size() != meshes[m].positions.size())
            throw std::invalid_argument("mesh '" + meshes[m].name + "': " + std::to_string(wanted.values.size()) +
                                        " band values for " + std::to_string(meshes[m].positions.size()) +
                                        " vertices");
        const bool valuesChanged = wanted.values != bands_[m].values;
        bands_[m] = wanted;  // limits and colours go with the records, each frame
        anyChanged |= valuesChanged;
        if (!valuesChanged || wanted.values.empty()) continue;
        const size_t first = 3 * size_t(firstTriangle_[m]), count = wanted.values.size();
        std::copy(wanted.values.begin(), wanted.values.end(), values_.begin() + first);
        gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(first * sizeof(float)),
                          static_cast<GLsizeiptr>(count * sizeof(float)), values_.data() + first);
        valuesUploaded_ += count;
    }
    // The extra triangles' values follow their sources' (all of them: a
    // mesh's pieces are spread over its group's range).
    if (!anyChanged || extraSources_.empty()) return;
    fillExtraValues();
    const size_t first = 3 * static_cast<size_t>(baseTriangles_), count = 3 * extraSources_.size();
    gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(first * sizeof(float)),
                      static_cast<GLsizeiptr>(count * sizeof(float)), values_.data() + first);
    valuesUploaded_ += count;
}

// Grows the vertex buffer to hold `bytes`, keeping its first `keptBytes`.
void MeshBuffers::growVertexBuffer(size_t bytes, size_t keptBytes) {
    if (bytes <= vertexCapacity_) return;
    const size_t capacity = std::max({bytes, 2 * vertexCapacity_, size_t(256)});
    GLuint grown = newBuffer(capacity);
    copyBytes(vertexBuffer_, 0, grown, 0, std::min(keptBytes, vertexCapacity_));
    gl::DeleteBuffers(1, &vertexBuffer_);
    vertexBuffer_ = grown;
    vertexCapacity_ = capacity;
}

// Sends triangles [firstTriangle, firstTriangle + triangles) of baseVertices_.
void MeshBuffers::sendVertices(size_t firstTriangle, size_t triangles) {
    if (triangles == 0) return;
    gl::BindBuffer(GL_SHADER_STORAGE_BUFFER, vertexBuffer_);
    gl::BufferSubData(GL_SHADER_STORAGE_BUFFER, static_cast<GLintptr>(firstTriangle * kTriangleBytes),
                      static_cast<GLsizeiptr>(triangles * kTriangleBytes),
                      baseVertices_.data() + kVerticesPerTriangle * firstTriangle);
    trianglesUploaded_ += triangles;
}

void MeshBuffers::setExtraTriangles(const std::vector<glm::vec3>& positions, const std::vector<glm::vec3>& normals,
                                    const std::vector<uint32_t>& meshIndex, const std::vector<PieceSource>& sources) {
    positions_.resize(3 * static_cast<size_t>(baseTriangles_));
    baseVertices_.resize(kVerticesPerTriangle * baseTriangles_);
    positions_.reserve(positions_.size() + positions.size());
    baseVertices_.reserve(baseVertices_.size() + 2 * positions.size());
    for (size_t i = 0; i < positions.size(); ++i) {
        positions_.push_back(positions[i]);
        baseVertices_.push_back(glm::vec4(positions[i], static_cast<float>(meshIndex[i / 3])));
        baseVertices_.push_back(glm::vec4(normals[i], 0.0f));
    }
    // Only the extra triangles are sent; the meshes' own stay.
    const size_t extra = positions.size() / 3;
    growVertexBuffer((baseTriangles_ + extra) * kTriangleBytes, baseTriangles_ * kTriangleBytes);
    sendVertices(baseTriangles_, extra);
    // Their values, when their sources are known (else none: past the buffer's end).
    extraMeshes_.clear();
    extraSources_.clear();
    if (sources.size() == extra) {
        extraMeshes_.assign(meshIndex.begin(), meshIndex.begin() + extra);
        extraSources_ = sources;
    }
    resendValues();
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
    gl::BindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, valueBuffer_);
}

}  // namespace dovetail
