#include "io/volume_file.h"

#include <filesystem>
#include <fstream>

#include "io/input_error.h"

namespace dovetail {
namespace fs = std::filesystem;

void checkDimensions(const std::string& path, const std::string& field, const glm::dvec3& dims) {
    for (int a = 0; a < 3; ++a)
        if (!(dims[a] >= 1)) throw InputError(path, field, "dimensions must be at least 1");
    if (dims.x * dims.y * dims.z > kMaxFileVoxels)
        throw InputError(path, field, "absurd dimensions (more than 2^30 voxels)");
}

namespace {

std::string firstBytes(const std::string& path, size_t count) {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(count, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(count));
    bytes.resize(static_cast<size_t>(in.gcount()));
    return bytes;
}

bool isDicom(const std::string& bytes) { return bytes.size() >= 132 && bytes.compare(128, 4, "DICM") == 0; }
bool isGzip(const std::string& bytes) {
    return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}
bool isNifti(const std::string& bytes) {
    return bytes.size() >= 348 && (bytes.compare(344, 4, std::string("n+1\0", 4)) == 0 ||
                                   bytes.compare(344, 4, std::string("ni1\0", 4)) == 0);
}
bool isTiff(const std::string& bytes) {
    return bytes.size() >= 4 && (bytes.compare(0, 4, "II*\0", 4) == 0 || bytes.compare(0, 4, "MM\0*", 4) == 0);
}

}  // namespace

VolumeReadResult readVolumeFile(const std::string& path, const VolumeReadOptions& options) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
        // A folder: DICOM if any file in it says DICM, else an image stack.
        for (const auto& entry : fs::directory_iterator(path, error))
            if (entry.is_regular_file() && isDicom(firstBytes(entry.path().string(), 132)))
                return readDicomVolume(path, options);
        return readImageStack(path, options);
    }
    if (!fs::is_regular_file(path, error)) throw InputError(path, "", "no such volume file or folder");
    std::string bytes = firstBytes(path, 512);
    if (isDicom(bytes)) return readDicomVolume(path, options);
    if (isNifti(bytes)) return readNiftiVolume(path);
    if (isTiff(bytes)) return readImageStack(path, options);
    if (isGzip(bytes)) {
        // NIfTI compressed, or an InVesalius project (a gzip tar).
        std::string extension = fs::path(path).extension().string();
        if (extension == ".inv3") return readInvesaliusProject(path);
        return readNiftiVolume(path);
    }
    size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start != std::string::npos && bytes[start] == '{') return readRawVolume(path);
    throw InputError(path, "", "not a volume format Dovetail reads (DICOM, NIfTI-1, InVesalius 3, TIFF, "
                               "an image folder, or a raw file's JSON sidecar)");
}

}  // namespace dovetail
