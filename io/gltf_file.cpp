#include "io/gltf_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <tiny_gltf.h>

#include "io/input_error.h"

namespace dovetail {
namespace {

struct GltfReader {
    const tinygltf::Model& model;
    const std::string& path;
    double unitScale;
    Mesh& mesh;
    int depth = 0;

    // An accessor's element i as doubles, bounds checked against its buffer.
    void element(const tinygltf::Accessor& accessor, size_t i, int components, double* out) const {
        if (accessor.bufferView < 0 || accessor.bufferView >= static_cast<int>(model.bufferViews.size()))
            throw InputError(path, "accessors", "accessor without a valid bufferView");
        const tinygltf::BufferView& view = model.bufferViews[accessor.bufferView];
        if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size()))
            throw InputError(path, "bufferViews", "bufferView without a valid buffer");
        const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
        size_t size = tinygltf::GetComponentSizeInBytes(accessor.componentType);
        if (size == static_cast<size_t>(-1) || size == 0) throw InputError(path, "accessors", "bad component type");
        size_t stride = view.byteStride ? view.byteStride : size * components;
        size_t offset = view.byteOffset + accessor.byteOffset + i * stride;
        if (offset + size * components > data.size() || accessor.byteOffset + i * stride + size * components > view.byteLength)
            throw InputError(path, "accessors", "an accessor reaches beyond its buffer (truncated file?)");
        for (int c = 0; c < components; ++c) {
            const unsigned char* p = &data[offset + c * size];
            switch (accessor.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); out[c] = v; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[c] = *p; break;
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); out[c] = v; break; }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); out[c] = v; break; }
                default: throw InputError(path, "accessors", "unsupported component type");
            }
        }
    }

    void primitive(const tinygltf::Primitive& primitive, const glm::dmat4& transform) {
        int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
        if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
            return;  // points and lines are not surfaces
        auto found = primitive.attributes.find("POSITION");
        if (found == primitive.attributes.end() || found->second < 0 || found->second >= static_cast<int>(model.accessors.size()))
            throw InputError(path, "meshes", "a primitive without POSITION");
        const tinygltf::Accessor& positions = model.accessors[found->second];
        if (positions.type != TINYGLTF_TYPE_VEC3 || positions.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
            throw InputError(path, "accessors", "POSITION must be float VEC3");
        std::vector<uint32_t> indices;
        if (primitive.indices >= 0) {
            if (primitive.indices >= static_cast<int>(model.accessors.size()))
                throw InputError(path, "meshes", "indices name no accessor");
            const tinygltf::Accessor& accessor = model.accessors[primitive.indices];
            for (size_t i = 0; i < accessor.count; ++i) {
                double v;
                element(accessor, i, 1, &v);
                if (v >= positions.count) throw InputError(path, "accessors", "an index beyond the vertices");
                indices.push_back(static_cast<uint32_t>(v));
            }
        } else {
            for (size_t i = 0; i < positions.count; ++i) indices.push_back(static_cast<uint32_t>(i));
        }
        auto vertex = [&](uint32_t index) {
            double p[3];
            element(positions, index, 3, p);
            glm::dvec3 world(transform * glm::dvec4(p[0], p[1], p[2], 1.0));
            if (!std::isfinite(world.x) || !std::isfinite(world.y) || !std::isfinite(world.z))
                throw InputError(path, "triangle " + std::to_string(mesh.triangleCount()), "non-finite vertex");
            mesh.positions.push_back(world * unitScale);
        };
        for (size_t t = 0; t + 2 < indices.size();) {
            if (mode == TINYGLTF_MODE_TRIANGLES) {
                vertex(indices[t]), vertex(indices[t + 1]), vertex(indices[t + 2]);
                t += 3;
            } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
                bool odd = t % 2;
                vertex(indices[t + (odd ? 1 : 0)]), vertex(indices[t + (odd ? 0 : 1)]), vertex(indices[t + 2]);
                t += 1;
            } else {
                vertex(indices[0]), vertex(indices[t + 1]), vertex(indices[t + 2]);
                t += 1;
            }
        }
    }

    void node(int index, const glm::dmat4& parent) {
        if (index < 0 || index >= static_cast<int>(model.nodes.size())) throw InputError(path, "nodes", "a bad node index");
        if (++depth > 64) throw InputError(path, "nodes", "node hierarchy too deep (a cycle?)");
        const tinygltf::Node& n = model.nodes[index];
        glm::dmat4 local(1.0);
        if (n.matrix.size() == 16) {
            for (int i = 0; i < 16; ++i) local[i / 4][i % 4] = n.matrix[i];  // column-major
        } else {
            glm::dmat4 t(1.0), r(1.0), s(1.0);
            if (n.translation.size() == 3) t[3] = glm::dvec4(n.translation[0], n.translation[1], n.translation[2], 1.0);
            if (n.rotation.size() == 4) {
                glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
                r = glm::mat4_cast(q);
            }
            if (n.scale.size() == 3) s = glm::scale(glm::dmat4(1.0), glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
            local = t * r * s;
        }
        glm::dmat4 world = parent * local;
        if (n.mesh >= 0) {
            if (n.mesh >= static_cast<int>(model.meshes.size())) throw InputError(path, "nodes", "a bad mesh index");
            for (const tinygltf::Primitive& p : model.meshes[n.mesh].primitives) primitive(p, world);
        }
        for (int child : n.children) node(child, world);
        --depth;
    }
};

}  // namespace

Mesh readGltfFile(const std::string& path, double unitScale) {
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string errors, warnings;
    bool binary = std::filesystem::path(path).extension() == ".glb";
    bool ok = binary ? loader.LoadBinaryFromFile(&model, &errors, &warnings, path)
                     : loader.LoadASCIIFromFile(&model, &errors, &warnings, path);
    if (!ok) throw InputError(path, "", "cannot read the glTF file: " + (errors.empty() ? std::string("corrupt") : errors));
    Mesh mesh;
    mesh.name = std::filesystem::path(path).stem().string();
    GltfReader reader{model, path, unitScale, mesh};
    int sceneIndex = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (sceneIndex < static_cast<int>(model.scenes.size())) {
        for (int n : model.scenes[sceneIndex].nodes) reader.node(n, glm::dmat4(1.0));
    } else {
        for (size_t m = 0; m < model.meshes.size(); ++m)
            for (const tinygltf::Primitive& p : model.meshes[m].primitives) reader.primitive(p, glm::dmat4(1.0));
    }
    if (mesh.positions.empty()) throw InputError(path, "meshes", "no triangles");
    computeSmoothNormals(mesh);
    return mesh;
}

}  // namespace dovetail
