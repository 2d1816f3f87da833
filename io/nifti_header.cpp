#include "io/nifti_header.h"

#include <cstdint>

#include <nifti2_io.h>
#include <zlib.h>

#include "io/input_error.h"

namespace dovetail {
namespace {

constexpr size_t kNifti1HeaderBytes = 348, kNifti2HeaderBytes = 540;

// The header's integers, little- or big-endian as the file was written.
struct HeaderBytes {
    std::string bytes;
    bool bigEndian = false;

    uint64_t unsignedAt(size_t at, size_t size) const {
        uint64_t value = 0;
        for (size_t i = 0; i < size; ++i) {
            size_t byte = bigEndian ? i : size - 1 - i;  // most significant first
            value = (value << 8) | static_cast<unsigned char>(bytes[at + byte]);
        }
        return value;
    }
    int64_t signedAt(size_t at, size_t size) const {
        uint64_t value = unsignedAt(at, size);
        if (size < 8 && (value >> (8 * size - 1)) != 0) value |= ~uint64_t(0) << (8 * size);  // sign extension
        return static_cast<int64_t>(value);
    }
};

std::string uncompressedStart(const std::string& path, size_t count) {
    gzFile file = gzopen(path.c_str(), "rb");  // zlib reads a plain file as it is
    if (!file) throw InputError(path, "", "cannot be opened");
    std::string bytes(count, '\0');
    int got = gzread(file, bytes.data(), static_cast<unsigned>(count));
    gzclose(file);
    bytes.resize(got > 0 ? static_cast<size_t>(got) : 0);
    return bytes;
}

}  // namespace

void checkNiftiHeader(const std::string& path) {
    HeaderBytes header{uncompressedStart(path, kNifti2HeaderBytes), false};
    const size_t size = header.bytes.size();
    if (size < 4)
        throw InputError(path, "header", "truncated: " + std::to_string(size) + " bytes, a NIfTI-1 header is 348");
    // sizeof_hdr (the first int32) tells the version and the byte order.
    int version = 0;
    for (bool bigEndian : {false, true}) {
        header.bigEndian = bigEndian;
        int64_t sizeOfHeader = header.signedAt(0, 4);
        if (sizeOfHeader == int64_t(kNifti1HeaderBytes)) version = 1;
        if (sizeOfHeader == int64_t(kNifti2HeaderBytes)) version = 2;
        if (version != 0) break;
    }
    if (version == 0) {
        header.bigEndian = false;
        throw InputError(path, "sizeof_hdr",
                         "is " + std::to_string(header.signedAt(0, 4)) + ", expected 348 (NIfTI-1) or 540 (NIfTI-2)");
    }
    const size_t needed = version == 1 ? kNifti1HeaderBytes : kNifti2HeaderBytes;
    if (size < needed)
        throw InputError(path, "header",
                         "truncated: " + std::to_string(size) + " bytes, a NIfTI-" + std::to_string(version) +
                             " header is " + std::to_string(needed));
    // Field offsets of nifti1.h and nifti2.h.
    const size_t magicAt = version == 1 ? 344 : 4;
    const std::string magic = header.bytes.substr(magicAt, 4);
    const std::string plain = version == 1 ? std::string("n+1\0", 4) : std::string("n+2\0", 4);
    const std::string pair = version == 1 ? std::string("ni1\0", 4) : std::string("ni2\0", 4);
    if (magic != plain && magic != pair)
        throw InputError(path, "magic", "not \"n+" + std::to_string(version) + "\" or \"ni" + std::to_string(version) +
                                            "\": not a NIfTI-" + std::to_string(version) + " file, or its header is corrupt");
    const size_t dimAt = version == 1 ? 40 : 16, dimSize = version == 1 ? 2 : 8;
    const int64_t dimensions = header.signedAt(dimAt, dimSize);
    if (dimensions < 1 || dimensions > 7)
        throw InputError(path, "dim[0]", "is " + std::to_string(dimensions) + ", expected 1 to 7 (the number of dimensions)");
    for (int64_t k = 1; k <= dimensions; ++k) {
        int64_t extent = header.signedAt(dimAt + size_t(k) * dimSize, dimSize);
        if (extent < 1)
            throw InputError(path, "dim[" + std::to_string(k) + "]", "is " + std::to_string(extent) + ", expected at least 1");
    }
    const int64_t datatype = header.signedAt(version == 1 ? 70 : 12, 2);
    if (!nifti_is_valid_datatype(static_cast<int>(datatype)))
        throw InputError(path, "datatype", "unknown code " + std::to_string(datatype));
}

}  // namespace dovetail
