#include "io/stl_file.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.h"
#include "io/whole_file.h"

namespace dovetail {
namespace {

void addVertex(Mesh& mesh, const std::string& path, size_t triangle, double x, double y, double z, double scale) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw InputError(path, "triangle " + std::to_string(triangle), "non-finite vertex");
    mesh.positions.emplace_back(x * scale, y * scale, z * scale);
}

void readBinary(const std::string& bytes, const std::string& path, double scale, Mesh& mesh) {
    uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    for (uint32_t t = 0; t < count; ++t) {
        const char* record = bytes.data() + 84 + 50 * static_cast<size_t>(t);
        float v[9];
        std::memcpy(v, record + 12, sizeof(v));  // after the 12-byte normal
        for (int c = 0; c < 3; ++c) addVertex(mesh, path, t, v[3 * c], v[3 * c + 1], v[3 * c + 2], scale);
    }
}

void readAscii(const std::string& bytes, const std::string& path, double scale, Mesh& mesh) {
    std::istringstream in(bytes);
    std::string word;
    size_t vertices = 0;
    while (in >> word) {
        if (word != "vertex") continue;
        std::string text[3];
        in >> text[0] >> text[1] >> text[2];
        double p[3];
        for (int c = 0; c < 3; ++c) {
            char* end = nullptr;
            p[c] = std::strtod(text[c].c_str(), &end);
            if (text[c].empty() || *end != '\0')
                throw InputError(path, "triangle " + std::to_string(vertices / 3), "bad vertex '" + text[c] + "'");
        }
        addVertex(mesh, path, vertices / 3, p[0], p[1], p[2], scale);
        ++vertices;
    }
    if (vertices % 3 != 0) throw InputError(path, "", "truncated: vertex count is not a multiple of 3");
}

}  // namespace

Mesh readStlFile(const std::string& path, double unitScale) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the mesh file");
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    Mesh mesh;
    mesh.name = std::filesystem::path(path).stem().string();
    bool binary = false;
    if (bytes.size() >= 84) {
        uint32_t count = 0;
        std::memcpy(&count, bytes.data() + 80, 4);
        binary = bytes.size() == 84 + 50 * static_cast<uint64_t>(count);
    }
    bool ascii = bytes.compare(0, 5, "solid") == 0;
    if (binary) readBinary(bytes, path, unitScale, mesh);
    else if (ascii) readAscii(bytes, path, unitScale, mesh);
    else throw InputError(path, "", "not an STL file, or a truncated binary one (size does not match its triangle count)");
    if (mesh.positions.empty()) throw InputError(path, "", "the mesh has no triangles");
    computeSmoothNormals(mesh);
    return mesh;
}

void writeStlFile(const Mesh& mesh, const std::string& path) {
    std::string bytes(80, '\0');
    std::string title = "Dovetail " + mesh.name;
    bytes.replace(0, std::min<size_t>(title.size(), 80), title.substr(0, 80));
    uint32_t count = static_cast<uint32_t>(mesh.triangleCount());
    bytes.append(reinterpret_cast<const char*>(&count), 4);
    for (size_t t = 0; t < count; ++t) {
        const glm::dvec3* p = &mesh.positions[3 * t];
        glm::dvec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        double length = glm::length(n);
        float values[12];
        glm::vec3 normal = length > 0 ? glm::vec3(n / length) : glm::vec3(0.0f);
        for (int c = 0; c < 3; ++c) values[c] = normal[c];
        for (int v = 0; v < 3; ++v)
            for (int c = 0; c < 3; ++c) values[3 + 3 * v + c] = static_cast<float>(p[v][c]);
        bytes.append(reinterpret_cast<const char*>(values), sizeof(values));
        bytes.append(2, '\0');
    }
    writeWholeFile(path, bytes, "mesh");
}

}  // namespace dovetail
