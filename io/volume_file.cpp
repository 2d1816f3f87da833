#include "io/volume_file.h"

#include <filesystem>
#include <fstream>

#include <zlib.h>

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

// The first bytes of a gzip file's content (zlib reads plain files as they are).
std::string firstBytesUncompressed(const std::string& path, size_t count) {
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file) return "";
    std::string bytes(count, '\0');
    int got = gzread(file, bytes.data(), static_cast<unsigned>(count));
    gzclose(file);
    bytes.resize(got > 0 ? static_cast<size_t>(got) : 0);
    return bytes;
}

bool isDicom(const std::string& bytes) { return bytes.size() >= 132 && bytes.compare(128, 4, "DICM") == 0; }
bool isGzip(const std::string& bytes) {
    return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}
bool isNifti(const std::string& bytes) {
    bool nifti1 = bytes.size() >= 348 && (bytes.compare(344, 4, std::string("n+1\0", 4)) == 0 ||
                                          bytes.compare(344, 4, std::string("ni1\0", 4)) == 0);
    bool nifti2 = bytes.size() >= 8 && (bytes.compare(4, 4, std::string("n+2\0", 4)) == 0 ||
                                          bytes.compare(4, 4, std::string("ni2\0", 4)) == 0);
    return nifti1 || nifti2;
}
// FreeSurfer's MGH (and gzipped, MGZ): big-endian int32 version 1, width,
// height, depth, frames, then the type (0 uchar, 1 int, 3 float, 4 short).
bool isMgh(const std::string& bytes) {
    if (bytes.size() < 24) return false;
    auto integer = [&](size_t at) {
        const auto* b = reinterpret_cast<const unsigned char*>(bytes.data() + at);
        return static_cast<int32_t>((uint32_t(b[0]) << 24) | (uint32_t(b[1]) << 16) | (uint32_t(b[2]) << 8) | b[3]);
    };
    int type = integer(20);
    return integer(0) == 1 && integer(4) > 0 && integer(8) > 0 && integer(12) > 0 && integer(16) > 0 &&
           (type == 0 || type == 1 || type == 3 || type == 4);
}
bool hasNiftiName(const std::string& path) {
    std::string name = fs::path(path).filename().string();
    auto endsWith = [&](const std::string& end) {
        return name.size() >= end.size() && name.compare(name.size() - end.size(), end.size(), end) == 0;
    };
    return endsWith(".nii") || endsWith(".nii.gz");
}
bool isTar(const std::string& bytes) { return bytes.size() >= 262 && bytes.compare(257, 5, "ustar") == 0; }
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
    std::string bytes = firstBytes(path, 544);  // a NIfTI-2 header is 540 bytes
    if (isDicom(bytes)) return readDicomVolume(path, options);
    if (isNifti(bytes)) return readNiftiVolume(path);
    if (isTiff(bytes)) return readImageStack(path, options);
    if (isGzip(bytes)) {
        // NIfTI compressed, an InVesalius project (a gzip tar), or FreeSurfer's MGZ.
        std::string content = firstBytesUncompressed(path, 544);
        if (fs::path(path).extension() == ".inv3" || isTar(content)) return readInvesaliusProject(path);
        if (isMgh(content))
            throw InputError(path, "", "a FreeSurfer MGH volume (gzipped: MGZ): not supported (convert it to NIfTI, e.g. with "
                                       "FreeSurfer's mri_convert or nibabel)");
        return readNiftiVolume(path);
    }
    if (isMgh(bytes))
        throw InputError(path, "", "a FreeSurfer MGH volume: not supported (convert it to NIfTI, e.g. with "
                                   "FreeSurfer's mri_convert or nibabel)");
    // Named as NIfTI but without its magic (or cut short): its header check names the field.
    if (hasNiftiName(path)) return readNiftiVolume(path);
    size_t start = bytes.find_first_not_of(" \t\r\n");
    if (start != std::string::npos && bytes[start] == '{') return readRawVolume(path);
    throw InputError(path, "", "not a volume format Dovetail reads (DICOM, NIfTI-1 or -2, InVesalius 3, TIFF, "
                               "an image folder, or a raw file's JSON sidecar)");
}

}  // namespace dovetail
