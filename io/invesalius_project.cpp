// InVesalius 3 projects (.inv3): a gzip tar holding main.plist (an XML property
// list naming the matrix file, its numpy dtype and shape (z, y, x), the
// spacing, the orientation it was acquired in, modality and window) and the
// raw matrix itself.
//
// The matrix keeps no patient position, only the orientation code; its axes
// follow InVesalius' DICOM import (dcm2memmap): every image's rows are
// flipped (VTK's bottom-up order) and the slices sorted along their normal
// (gdcm::IPPSorter), so for an axial study (code 1) the matrix rows run from
// the patient's back to the front and the slices from the feet up; a coronal
// study (2) is stored in the same layout; a sagittal one (3) keeps its image
// columns front to back and its slices right to left. The volume is placed
// in LPS accordingly, in the box [0, dims * spacing] the project always had.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>

#include <zlib.h>

#include "io/input_error.h"
#include "io/volume_file.h"

namespace dovetail {
namespace {

// The text of the element after <key>name</key> inside `text`, or "".
std::string plistValue(const std::string& text, const std::string& name) {
    size_t key = text.find("<key>" + name + "</key>");
    if (key == std::string::npos) return "";
    size_t open = text.find('<', key + name.size() + 11);
    if (open == std::string::npos) return "";
    size_t tagEnd = text.find('>', open);
    std::string tag = text.substr(open + 1, tagEnd - open - 1);
    if (!tag.empty() && tag.back() == '/') return "";
    size_t close = text.find("</" + tag + ">", tagEnd);
    if (close == std::string::npos) return "";
    return text.substr(tagEnd + 1, close - tagEnd - 1);
}

std::vector<double> plistNumbers(const std::string& array) {
    std::vector<double> values;
    size_t at = 0;
    while ((at = array.find('<', at)) != std::string::npos) {
        size_t end = array.find('>', at);
        std::string tag = array.substr(at + 1, end - at - 1);
        if (tag == "integer" || tag == "real") {
            size_t close = array.find("</", end);
            values.push_back(std::strtod(array.substr(end + 1, close - end - 1).c_str(), nullptr));
            at = close;
        } else {
            at = end;
        }
    }
    return values;
}

// Every tar entry whose base name is in `wanted`, read whole.
std::map<std::string, std::string> readTarEntries(const std::string& path, const std::vector<std::string>& wanted) {
    gzFile file = gzopen(path.c_str(), "rb");
    if (!file) throw InputError(path, "", "cannot open the project");
    std::map<std::string, std::string> entries;
    char header[512];
    while (true) {
        int got = gzread(file, header, 512);
        if (got == 0) break;
        if (got != 512) {
            gzclose(file);
            throw InputError(path, "tar", "truncated archive");
        }
        if (header[0] == '\0') break;  // the end-of-archive block
        std::string name(header, strnlen(header, 100));
        std::string sizeText(header + 124, strnlen(header + 124, 12));
        char* end = nullptr;
        unsigned long long size = std::strtoull(sizeText.c_str(), &end, 8);
        if (end == sizeText.c_str() || size > (1ull << 34)) {
            gzclose(file);
            throw InputError(path, "tar", "corrupt entry header for '" + name + "'");
        }
        std::string base = std::filesystem::path(name).filename().string();
        unsigned long long padded = (size + 511) / 512 * 512;
        if (std::find(wanted.begin(), wanted.end(), base) != wanted.end() && header[156] != '5') {
            std::string data(size, '\0');
            if (size && gzread(file, data.data(), static_cast<unsigned>(size)) != static_cast<int>(size)) {
                gzclose(file);
                throw InputError(path, name, "truncated archive entry");
            }
            entries[base] = std::move(data);
            padded -= size;
        }
        std::vector<char> skip(65536);
        while (padded > 0) {
            unsigned chunk = static_cast<unsigned>(std::min<unsigned long long>(padded, skip.size()));
            if (gzread(file, skip.data(), chunk) != static_cast<int>(chunk)) {
                gzclose(file);
                throw InputError(path, name, "truncated archive entry");
            }
            padded -= chunk;
        }
    }
    gzclose(file);
    return entries;
}

// InVesalius' orientation codes (its constants.py).
enum InvesaliusOrientation { kAxial = 1, kCoronal = 2, kSagittal = 3 };

// The LPS direction of each matrix axis (x: numpy's last).
glm::dmat3 patientAxes(int orientation) {
    if (orientation == kSagittal)  // slices right to left, image columns front to back, rows flipped: up
        return glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
    // Axial and coronal: x to the left, y to the front, z up.
    return glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
}

// The numbers of a key's whole value, nested arrays included (InVesalius 3.1
// writes an "affine" as 4 arrays of 4).
std::vector<double> plistAllNumbers(const std::string& text, const std::string& name) {
    size_t key = text.find("<key>" + name + "</key>");
    if (key == std::string::npos) return {};
    size_t start = key + name.size() + 11, end = std::min(text.find("<key>", start), text.find("</dict>", start));
    return plistNumbers(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
}

// Index to LPS for the matrix in its box [0, dims * spacing]: an axis that
// runs against its patient direction starts from the far end of the box.
glm::dmat4 indexToPatient(const glm::dmat3& axes, const glm::dvec3& dims, const glm::dvec3& spacing) {
    glm::dmat4 affine(1.0);
    glm::dvec3 origin(0.0);
    for (int a = 0; a < 3; ++a) {
        affine[a] = glm::dvec4(axes[a] * spacing[a], 0.0);
        double sign = axes[a][a];  // each axis runs along one patient axis, a
        origin[a] = sign > 0 ? 0.5 * spacing[a] : (dims[a] - 0.5) * spacing[a];
    }
    affine[3] = glm::dvec4(origin, 1.0);
    return affine;
}

}  // namespace

VolumeReadResult readInvesaliusProject(const std::string& path) {
    auto entries = readTarEntries(path, {"main.plist"});
    if (!entries.count("main.plist")) throw InputError(path, "main.plist", "not an InVesalius 3 project (no main.plist)");
    const std::string& plist = entries["main.plist"];
    std::string matrix = plistValue(plist, "matrix");
    std::string fileName = plistValue(matrix, "filename"), dtype = plistValue(matrix, "dtype");
    std::vector<double> shape = plistNumbers(plistValue(matrix, "shape"));
    std::vector<double> spacing = plistNumbers(plistValue(plist, "spacing"));
    if (fileName.empty()) throw InputError(path, "main.plist: matrix.filename", "missing");
    if (shape.size() != 3) throw InputError(path, "main.plist: matrix.shape", "expected 3 integers");
    ScalarType type;
    std::map<std::string, ScalarType> types = {{"int16", ScalarType::Int16}, {"uint16", ScalarType::UInt16},
                                               {"uint8", ScalarType::UInt8}, {"int8", ScalarType::Int8},
                                               {"float32", ScalarType::Float32}, {"int32", ScalarType::Int32}};
    if (!types.count(dtype)) throw InputError(path, "main.plist: matrix.dtype", "unsupported type '" + dtype + "'");
    type = types[dtype];
    glm::dvec3 dims(shape[2], shape[1], shape[0]);  // numpy (z, y, x)
    checkDimensions(path, "main.plist: matrix.shape", dims);
    size_t count = static_cast<size_t>(dims.x) * static_cast<size_t>(dims.y) * static_cast<size_t>(dims.z);
    auto data = readTarEntries(path, {fileName});
    if (!data.count(fileName)) throw InputError(path, fileName, "missing from the project");
    if (data[fileName].size() != count * scalarSize(type))
        throw InputError(path, fileName, "holds " + std::to_string(data[fileName].size()) + " bytes, the shape needs " +
                                             std::to_string(count * scalarSize(type)));
    VolumeReadResult result;
    result.format = "invesalius";
    Volume& volume = result.volume;
    volume.dims = glm::ivec3(dims);
    volume.voxels.allocate(type, count);
    std::memcpy(volume.voxels.bytes(), data[fileName].data(), data[fileName].size());
    glm::dvec3 s = spacing.size() == 3 ? glm::dvec3(spacing[0], spacing[1], spacing[2]) : glm::dvec3(1.0);
    if (spacing.size() != 3 || !(s.x > 0 && s.y > 0 && s.z > 0)) {
        result.warnings.push_back("no valid spacing in main.plist: 1 mm assumed");
        s = glm::dvec3(1.0);
    }
    std::string orientationText = plistValue(plist, "orientation");
    int orientation = orientationText.empty() ? 0 : std::atoi(orientationText.c_str());
    if (orientation < kAxial || orientation > kSagittal) {
        result.warnings.push_back("main.plist: orientation " +
                                  (orientationText.empty() ? std::string("missing") : "'" + orientationText + "' unknown") +
                                  ": read as axial (InVesalius' default); check the face is anterior");
        orientation = kAxial;
    } else if (orientation != kAxial) {
        result.warnings.push_back(std::string("a ") + (orientation == kCoronal ? "coronal" : "sagittal") +
                                  " InVesalius project: placed by InVesalius' import layout, which only axial "
                                  "projects have confirmed here; check left and right on the anatomy");
    }
    volume.indexToLocal = indexToPatient(patientAxes(orientation), dims, s);
    std::vector<double> affine = plistAllNumbers(plist, "affine");
    for (size_t i = 0; i < affine.size(); ++i)
        if (affine.size() != 16 || std::abs(affine[i] - (i % 5 == 0 ? 1.0 : 0.0)) > 1e-9) {
            result.warnings.push_back("main.plist: an affine other than the identity (from an imported NIfTI?) is "
                                      "not applied");
            break;
        }
    volume.modality = plistValue(plist, "modality");
    volume.name = plistValue(plist, "name");
    std::string level = plistValue(plist, "window_level"), width = plistValue(plist, "window_width");
    if (!level.empty() && !width.empty()) {
        volume.windowCenter = std::strtod(level.c_str(), nullptr);
        volume.windowWidth = std::strtod(width.c_str(), nullptr);
    }
    return result;
}

}  // namespace dovetail
