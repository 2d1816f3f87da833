// OBJ and OFF, and PLY (ASCII and binary), read by Dovetail itself: OpenMesh's
// readers loop for minutes on some truncated files and merge or drop faces, so
// they could not meet "every bad file is rejected at once, naming what is wrong".
// Polygons are fanned into triangles.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.h"
#include "io/mesh_file.h"

namespace dovetail {
namespace {

std::string wholeFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the mesh file");
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

void addPolygon(Mesh& mesh, const std::vector<glm::dvec3>& vertices, const std::vector<long>& indices,
                const std::string& path, size_t face) {
    if (indices.size() < 3) throw InputError(path, "face " + std::to_string(face), "fewer than 3 vertices");
    for (long i : indices)
        if (i < 0 || i >= static_cast<long>(vertices.size()))
            throw InputError(path, "face " + std::to_string(face), "vertex index " + std::to_string(i) + " out of range");
    for (size_t k = 1; k + 1 < indices.size(); ++k)
        mesh.positions.insert(mesh.positions.end(), {vertices[indices[0]], vertices[indices[k]], vertices[indices[k + 1]]});
}

glm::dvec3 finiteVertex(double x, double y, double z, const std::string& path, size_t index) {
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw InputError(path, "vertex " + std::to_string(index), "non-finite coordinate");
    return {x, y, z};
}

Mesh readObj(const std::string& path) {
    std::istringstream in(wholeFile(path));
    Mesh mesh;
    std::vector<glm::dvec3> vertices;
    std::string line;
    size_t faces = 0;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        std::string kind;
        words >> kind;
        if (kind == "v") {
            double x, y, z;
            if (!(words >> x >> y >> z)) throw InputError(path, "vertex " + std::to_string(vertices.size()), "expected 3 numbers");
            vertices.push_back(finiteVertex(x, y, z, path, vertices.size()));
        } else if (kind == "f") {
            std::vector<long> indices;
            std::string item;
            while (words >> item) {
                char* end = nullptr;
                long i = std::strtol(item.c_str(), &end, 10);  // "7/2/3": the vertex is the first number
                if (end == item.c_str()) throw InputError(path, "face " + std::to_string(faces), "bad index '" + item + "'");
                indices.push_back(i < 0 ? static_cast<long>(vertices.size()) + i : i - 1);
            }
            addPolygon(mesh, vertices, indices, path, faces++);
        }
    }
    return mesh;
}

Mesh readOff(const std::string& path) {
    std::istringstream in(wholeFile(path));
    std::string magic;
    in >> magic;
    if (magic != "OFF") throw InputError(path, "header", "not an OFF file");
    double vertexCount = 0, faceCount = 0, edges = 0;
    if (!(in >> vertexCount >> faceCount >> edges) || vertexCount < 0 || faceCount < 0 || vertexCount > 1e8 || faceCount > 1e8)
        throw InputError(path, "header", "bad vertex or face count");
    Mesh mesh;
    std::vector<glm::dvec3> vertices;
    for (size_t v = 0; v < static_cast<size_t>(vertexCount); ++v) {
        double x, y, z;
        if (!(in >> x >> y >> z)) throw InputError(path, "vertex " + std::to_string(v), "truncated");
        vertices.push_back(finiteVertex(x, y, z, path, v));
    }
    for (size_t f = 0; f < static_cast<size_t>(faceCount); ++f) {
        long n = 0;
        if (!(in >> n) || n < 3 || n > 1000) throw InputError(path, "face " + std::to_string(f), "truncated or bad size");
        std::vector<long> indices(static_cast<size_t>(n));
        for (long& i : indices)
            if (!(in >> i)) throw InputError(path, "face " + std::to_string(f), "truncated");
        std::string rest;
        std::getline(in, rest);  // colours may follow
        addPolygon(mesh, vertices, indices, path, f);
    }
    return mesh;
}

// PLY: the x, y, z properties of "vertex" and the index list of "face".
struct PlyProperty {
    std::string name, type, countType;  // countType: lists only
};
struct PlyElement {
    std::string name;
    size_t count = 0;
    std::vector<PlyProperty> properties;
};

size_t plyTypeSize(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32") return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

double plyBinaryValue(const std::string& type, const char* p, bool bigEndian) {
    char b[8];
    size_t size = plyTypeSize(type);
    std::memcpy(b, p, size);
    if (bigEndian) std::reverse(b, b + size);
    if (type == "char" || type == "int8") return *reinterpret_cast<int8_t*>(b);
    if (type == "uchar" || type == "uint8") return *reinterpret_cast<uint8_t*>(b);
    if (type == "short" || type == "int16") { int16_t v; std::memcpy(&v, b, 2); return v; }
    if (type == "ushort" || type == "uint16") { uint16_t v; std::memcpy(&v, b, 2); return v; }
    if (type == "int" || type == "int32") { int32_t v; std::memcpy(&v, b, 4); return v; }
    if (type == "uint" || type == "uint32") { uint32_t v; std::memcpy(&v, b, 4); return v; }
    if (type == "float" || type == "float32") { float v; std::memcpy(&v, b, 4); return v; }
    double v;
    std::memcpy(&v, b, 8);
    return v;
}

Mesh readPly(const std::string& path) {
    std::string bytes = wholeFile(path);
    size_t headerEnd = bytes.find("end_header");
    if (bytes.compare(0, 3, "ply") != 0 || headerEnd == std::string::npos)
        throw InputError(path, "header", "not a PLY file (or its header is cut)");
    std::istringstream header(bytes.substr(0, headerEnd));
    size_t dataStart = bytes.find('\n', headerEnd);
    dataStart = dataStart == std::string::npos ? bytes.size() : dataStart + 1;
    std::string line, format;
    std::vector<PlyElement> elements;
    while (std::getline(header, line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        if (keyword == "format") words >> format;
        else if (keyword == "element") {
            PlyElement e;
            double count = -1;
            words >> e.name >> count;
            if (!(count >= 0 && count <= 1e9)) throw InputError(path, "element " + e.name, "bad count");
            e.count = static_cast<size_t>(count);
            elements.push_back(e);
        } else if (keyword == "property") {
            if (elements.empty()) throw InputError(path, "header", "a property before any element");
            PlyProperty p;
            words >> p.type;
            if (p.type == "list") words >> p.countType >> p.type;
            words >> p.name;
            if (!plyTypeSize(p.type) || (!p.countType.empty() && !plyTypeSize(p.countType)))
                throw InputError(path, "property " + p.name, "unknown type");
            elements.back().properties.push_back(p);
        }
    }
    bool ascii = format == "ascii", bigEndian = format == "binary_big_endian";
    if (!ascii && format != "binary_little_endian" && !bigEndian) throw InputError(path, "format", "unknown PLY format '" + format + "'");
    Mesh mesh;
    std::vector<glm::dvec3> vertices;
    std::istringstream text(ascii ? bytes.substr(dataStart) : std::string());
    size_t at = dataStart, faces = 0;
    auto next = [&](const std::string& type, const std::string& what) {
        if (ascii) {
            double v;
            if (!(text >> v)) throw InputError(path, what, "truncated");
            return v;
        }
        size_t size = plyTypeSize(type);
        if (at + size > bytes.size()) throw InputError(path, what, "truncated");
        double v = plyBinaryValue(type, bytes.data() + at, bigEndian);
        at += size;
        return v;
    };
    for (const PlyElement& e : elements)
        for (size_t i = 0; i < e.count; ++i) {
            std::string what = e.name + " " + std::to_string(i);
            glm::dvec3 p(0.0);
            std::vector<long> indices;
            for (const PlyProperty& property : e.properties) {
                if (!property.countType.empty()) {
                    double n = next(property.countType, what);
                    if (!(n >= 0 && n <= 1000)) throw InputError(path, what, "bad list size");
                    for (int k = 0; k < static_cast<int>(n); ++k) indices.push_back(static_cast<long>(next(property.type, what)));
                } else {
                    double v = next(property.type, what);
                    if (property.name == "x") p.x = v;
                    else if (property.name == "y") p.y = v;
                    else if (property.name == "z") p.z = v;
                }
            }
            if (e.name == "vertex") vertices.push_back(finiteVertex(p.x, p.y, p.z, path, i));
            else if (e.name == "face") addPolygon(mesh, vertices, indices, path, faces++);
        }
    return mesh;
}

}  // namespace

Mesh readPolygonFile(const std::string& path, const std::string& extension) {
    Mesh mesh = extension == ".obj" ? readObj(path) : extension == ".off" ? readOff(path) : readPly(path);
    if (mesh.positions.empty()) throw InputError(path, "", "the mesh has no triangles");
    return mesh;
}

}  // namespace dovetail
