// A raw voxel file described by a JSON sidecar:
//   {"raw": "ct.raw", "dims": [nx, ny, nz], "type": "int16", "spacing": [sx, sy, sz],
//    "endianness": "little" | "big", "affine": 4x4 row-major (optional, index to mm),
//    "modality": "CT", "offset": bytes to skip}
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "io/input_error.h"
#include "io/json_fields.h"
#include "io/volume_file.h"
#include "scene/transform.h"

namespace dovetail {

VolumeReadResult readRawVolume(const std::string& sidecarPath) {
    std::ifstream in(sidecarPath, std::ios::binary);
    if (!in) throw InputError(sidecarPath, "", "cannot open the sidecar");
    std::stringstream text;
    text << in.rdbuf();
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(text.str());
    } catch (const nlohmann::json::exception& error) {
        throw InputError(sidecarPath, "", std::string("not valid JSON: ") + error.what());
    }
    JsonFields node(root, "", sidecarPath);
    node.expectObject({"raw", "dims", "type", "spacing", "endianness", "affine", "modality", "offset"});
    VolumeReadResult result;
    result.format = "raw";
    Volume& volume = result.volume;
    JsonFields dims = node.child("dims");
    if (dims.arraySize() != 3) dims.fail("expected 3 integers");
    glm::dvec3 size;
    for (int a = 0; a < 3; ++a) size[a] = dims.element(a).number();
    for (int a = 0; a < 3; ++a)
        if (size[a] != std::floor(size[a]) || size[a] < 1) dims.element(a).fail("expected a positive integer");
    checkDimensions(sidecarPath, "dims", size);
    volume.dims = glm::ivec3(size);
    ScalarType type;
    JsonFields typeField = node.child("type");
    if (!parseScalarType(typeField.string(), type))
        typeField.fail("unsupported type '" + typeField.string() +
                       "' (expected uint8, int8, uint16, int16, uint32, int32, float32 or float64)");
    bool bigEndian = false;
    if (node.has("endianness")) {
        std::string e = node.child("endianness").string();
        if (e != "little" && e != "big") node.child("endianness").fail("expected little or big");
        bigEndian = e == "big";
    }
    glm::dvec3 spacing = node.vec3Or("spacing", glm::dvec3(1.0));
    for (int a = 0; a < 3; ++a)
        if (!(spacing[a] > 0)) node.child("spacing").element(a).fail("expected a number greater than 0");
    if (node.has("affine")) {
        JsonFields affine = node.child("affine");
        if (affine.arraySize() != 16) affine.fail("expected 16 numbers, row-major");
        double m[16];
        for (int i = 0; i < 16; ++i) m[i] = affine.element(i).number();
        volume.indexToLocal = matrixFromRowMajor(m);
        if (std::abs(glm::determinant(volume.indexToLocal)) < 1e-12) affine.fail("matrix is singular");
    } else {
        volume.indexToLocal = indexToLocalFromSpacing(spacing);
    }
    if (node.has("modality")) volume.modality = node.child("modality").string();
    double offset = node.has("offset") ? node.child("offset").number() : 0.0;
    if (offset < 0) node.child("offset").fail("expected a number of bytes, at least 0");

    std::filesystem::path raw = std::filesystem::path(sidecarPath).parent_path() / node.child("raw").string();
    size_t count = static_cast<size_t>(volume.dims.x) * volume.dims.y * volume.dims.z;
    size_t bytes = count * scalarSize(type);
    std::error_code error;
    uintmax_t fileSize = std::filesystem::file_size(raw, error);
    if (error) throw InputError(raw.string(), "", "cannot open the raw file");
    if (fileSize < offset + bytes)
        throw InputError(raw.string(), "", "truncated: " + std::to_string(fileSize) + " bytes, the sidecar's dims and type need " +
                                               std::to_string(static_cast<uintmax_t>(offset) + bytes));
    volume.voxels.allocate(type, count);
    std::ifstream data(raw, std::ios::binary);
    data.seekg(static_cast<std::streamoff>(offset));
    data.read(reinterpret_cast<char*>(volume.voxels.bytes()), static_cast<std::streamsize>(bytes));
    if (!data) throw InputError(raw.string(), "", "cannot read the voxels");
    size_t width = scalarSize(type);
    if (bigEndian && width > 1)
        for (size_t i = 0; i < count; ++i) std::reverse(volume.voxels.bytes() + i * width, volume.voxels.bytes() + (i + 1) * width);
    if (type == ScalarType::Float32 || type == ScalarType::Float64)
        for (size_t i = 0; i < count; ++i)
            if (!std::isfinite(volume.voxels.at(i)))
                throw InputError(raw.string(), "voxel " + std::to_string(i), "not a finite number");
    return result;
}

}  // namespace dovetail
