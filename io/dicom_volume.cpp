// DICOM through GDCM: a folder (searched recursively) or one file. Slices are
// grouped by SeriesInstanceUID, then by ImageOrientationPatient (slices of
// different orientations are never stacked), sorted by ImagePositionPatient
// projected on the slice normal (not by file name or InstanceNumber); the
// slice step is a least-squares fit of the positions and the axes come from
// ImageOrientationPatient. Mismatched slice sizes, gaps, uneven spacing and
// gantry tilt are reported with what was done about each; Siemens mosaics
// are refused.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gdcmDicts.h>
#include <gdcmGlobal.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmReader.h>
#include <gdcmStringFilter.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>
#include <gdcmTransferSyntax.h>

#include "io/dicom_orientation.h"
#include "io/input_error.h"
#include "io/rescale.h"
#include "io/slice_grid.h"
#include "io/volume_file.h"

namespace dovetail {
extern const size_t kProgressBytes;
namespace fs = std::filesystem;
namespace {

struct SliceHeader {
    std::string path, seriesUid, description, modality, imageType;
    bool hasPosition = false, hasOrientation = false;
    glm::dvec3 position{0.0}, row{1, 0, 0}, column{0, 1, 0};
    glm::dvec2 pixelSpacing{1.0};  // between rows (y), between columns (x)
    int rows = 0, columns = 0, frames = 1, instance = 0;
    int imagesInMosaic = 0;  // Siemens' NumberOfImagesInMosaic (0019,100A), 0 when absent
    double windowCenter = 0, windowWidth = 0, sliceThickness = 0;
    double along = 0.0;  // position projected on the slice normal
};

std::vector<double> numbers(const std::string& text) {
    std::vector<double> values;
    std::string item;
    std::stringstream stream(text);
    while (std::getline(stream, item, '\\')) {
        char* end = nullptr;
        double v = std::strtod(item.c_str(), &end);
        if (end != item.c_str() && std::isfinite(v)) values.push_back(v);
    }
    return values;
}

std::string trimmed(std::string text) {
    while (!text.empty() && (text.back() == ' ' || text.back() == '\0')) text.pop_back();
    return text;
}

// Only DICOM Part 10 files (the DICM preamble) go to GDCM: it aborts on an
// assertion for some files without one.
bool hasPreamble(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    char bytes[132];
    return in.read(bytes, 132) && std::memcmp(bytes + 128, "DICM", 4) == 0;
}

// Siemens' private NumberOfImagesInMosaic (0019,100A, US), under its private
// creator "SIEMENS MR HEADER" (0019,0010); 0 when absent.
int siemensImagesInMosaic(const gdcm::DataSet& data) {
    const gdcm::Tag creator(0x0019, 0x0010), count(0x0019, 0x100a);
    if (!data.FindDataElement(creator) || !data.FindDataElement(count)) return 0;
    const gdcm::ByteValue* name = data.GetDataElement(creator).GetByteValue();
    const gdcm::ByteValue* value = data.GetDataElement(count).GetByteValue();
    if (!name || !value || value->GetLength() != 2) return 0;
    if (std::string(name->GetPointer(), name->GetLength()).find("SIEMENS MR HEADER") == std::string::npos) return 0;
    const auto* bytes = reinterpret_cast<const unsigned char*>(value->GetPointer());
    return bytes[0] | (bytes[1] << 8);  // Siemens mosaics are little endian
}

bool readHeader(const std::string& path, SliceHeader& header) {
    if (!hasPreamble(path)) return false;
    gdcm::Reader reader;
    reader.SetFileName(path.c_str());
    std::set<gdcm::Tag> skip;
    if (!reader.ReadUpToTag(gdcm::Tag(0x7fe0, 0x0010), skip)) return false;
    gdcm::StringFilter filter;
    filter.SetFile(reader.GetFile());
    const gdcm::DataSet& data = reader.GetFile().GetDataSet();
    auto get = [&](uint16_t group, uint16_t element) {
        gdcm::Tag tag(group, element);
        return data.FindDataElement(tag) ? trimmed(filter.ToString(tag)) : std::string();
    };
    header.path = path;
    // An image without SeriesInstanceUID (anonymised away) is a series of its
    // own kind, ""; objects without Rows and Columns (a DICOMDIR) are no image.
    header.seriesUid = get(0x0020, 0x000e);
    header.imageType = get(0x0008, 0x0008);
    header.imagesInMosaic = siemensImagesInMosaic(data);
    header.description = get(0x0008, 0x103e);
    header.modality = get(0x0008, 0x0060);
    header.rows = std::atoi(get(0x0028, 0x0010).c_str());
    header.columns = std::atoi(get(0x0028, 0x0011).c_str());
    std::string frames = get(0x0028, 0x0008);
    header.frames = frames.empty() ? 1 : std::max(1, std::atoi(frames.c_str()));
    header.instance = std::atoi(get(0x0020, 0x0013).c_str());
    std::vector<double> position = numbers(get(0x0020, 0x0032));
    if (position.size() == 3) {
        header.hasPosition = true;
        header.position = {position[0], position[1], position[2]};
    }
    std::vector<double> orientation = numbers(get(0x0020, 0x0037));
    if (orientation.size() == 6) {
        glm::dvec3 row(orientation[0], orientation[1], orientation[2]), column(orientation[3], orientation[4], orientation[5]);
        if (glm::length(row) > 0.5 && glm::length(column) > 0.5 && std::abs(glm::dot(glm::normalize(row), glm::normalize(column))) < 0.01) {
            header.hasOrientation = true;
            header.row = glm::normalize(row);
            header.column = glm::normalize(column);
        }
    }
    std::vector<double> spacing = numbers(get(0x0028, 0x0030));
    if (spacing.size() == 2 && spacing[0] > 0 && spacing[1] > 0) header.pixelSpacing = {spacing[0], spacing[1]};
    std::vector<double> center = numbers(get(0x0028, 0x1050)), width = numbers(get(0x0028, 0x1051));
    if (!center.empty() && !width.empty()) {
        header.windowCenter = center[0];
        header.windowWidth = width[0];
    }
    std::vector<double> thickness = numbers(get(0x0018, 0x0050));
    if (!thickness.empty()) header.sliceThickness = thickness[0];
    return header.rows > 0 && header.columns > 0;
}

bool scalarTypeOf(const gdcm::PixelFormat& format, ScalarType& type) {
    switch (format.GetScalarType()) {
        case gdcm::PixelFormat::UINT8: type = ScalarType::UInt8; return true;
        case gdcm::PixelFormat::INT8: type = ScalarType::Int8; return true;
        case gdcm::PixelFormat::UINT12:
        case gdcm::PixelFormat::UINT16: type = ScalarType::UInt16; return true;
        case gdcm::PixelFormat::INT12:
        case gdcm::PixelFormat::INT16: type = ScalarType::Int16; return true;
        case gdcm::PixelFormat::UINT32: type = ScalarType::UInt32; return true;
        case gdcm::PixelFormat::INT32: type = ScalarType::Int32; return true;
        case gdcm::PixelFormat::FLOAT32: type = ScalarType::Float32; return true;
        case gdcm::PixelFormat::FLOAT64: type = ScalarType::Float64; return true;
        default: return false;
    }
}

// Bytes from the start of the last PixelData value to the end of the file
// (uncompressed syntaxes), found by its tag in either byte order. Most files
// end with exactly `expected` bytes of pixels after the tag: that is checked
// by reading a few bytes; only other files are searched whole.
size_t uncompressedPixelBytes(const std::string& path, size_t expected) {
    std::ifstream in(path, std::ios::binary);
    in.seekg(0, std::ios::end);
    size_t size = static_cast<size_t>(in.tellg());
    if (size >= expected + 12) {
        char head[12];
        in.seekg(static_cast<std::streamoff>(size - expected - 12));
        in.read(head, 12);
        bool explicitTag = std::memcmp(head, "\xe0\x7f\x10\x00", 4) == 0 || std::memcmp(head, "\x7f\xe0\x00\x10", 4) == 0;
        bool implicitTag = std::memcmp(head + 4, "\xe0\x7f\x10\x00", 4) == 0 || std::memcmp(head + 4, "\x7f\xe0\x00\x10", 4) == 0;
        if (explicitTag || implicitTag) return expected;
    }
    in.seekg(0);
    std::string bytes((std::istreambuf_iterator<char>(in)), {});
    const std::string little("\xe0\x7f\x10\x00", 4), big("\x7f\xe0\x00\x10", 4);
    size_t at = std::max(bytes.rfind(little) == std::string::npos ? 0 : bytes.rfind(little) + 1,
                         bytes.rfind(big) == std::string::npos ? 0 : bytes.rfind(big) + 1);
    if (at == 0) return SIZE_MAX;  // not found: nothing to check
    at -= 1;
    // Explicit VR: tag, VR (OB/OW), 2 reserved bytes, 4-byte length; implicit: tag, 4-byte length.
    bool explicitVr = bytes.size() >= at + 6 && (bytes.compare(at + 4, 2, "OW") == 0 || bytes.compare(at + 4, 2, "OB") == 0);
    size_t start = at + (explicitVr ? 12 : 8);
    return bytes.size() > start ? bytes.size() - start : 0;
}

// Decodes one file's pixels (every frame) into `target` at `offset` voxels.
void decodePixels(const SliceHeader& slice, ScalarType expected, size_t voxels, VoxelData& target, size_t offset,
                  double& slope, double& intercept) {
    gdcm::ImageReader reader;
    reader.SetFileName(slice.path.c_str());
    if (!reader.Read()) throw InputError(slice.path, "", "cannot read the DICOM image (truncated or corrupt)");
    const gdcm::Image& image = reader.GetImage();
    const gdcm::PixelFormat& format = image.GetPixelFormat();
    if (format.GetSamplesPerPixel() != 1)
        throw InputError(slice.path, "SamplesPerPixel", "colour images are not volumes (" +
                                                            std::to_string(format.GetSamplesPerPixel()) + " samples per pixel)");
    ScalarType type;
    if (!scalarTypeOf(format, type) || type != expected)
        throw InputError(slice.path, "BitsAllocated", "pixel type differs from the series' first slice");
    size_t bytes = voxels * scalarSize(type);
    if (image.GetBufferLength() != bytes)
        throw InputError(slice.path, "PixelData", "holds " + std::to_string(image.GetBufferLength()) +
                                                      " bytes where rows, columns and frames need " + std::to_string(bytes));
    // Uncompressed pixel data shorter than the image needs is a truncated file
    // (GDCM would hand back the missing part as zeros).
    // (Deflated files hold the whole data set compressed: GDCM checks those.)
    if (!image.GetTransferSyntax().IsEncapsulated() &&
        image.GetTransferSyntax() != gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian) {
        size_t available = uncompressedPixelBytes(slice.path, bytes);
        if (available < bytes)
            throw InputError(slice.path, "PixelData", "truncated: " + std::to_string(available) + " bytes of " +
                                                          std::to_string(bytes));
    }
    // Decoded straight into the volume (the length was checked above).
    if (!image.GetBuffer(reinterpret_cast<char*>(target.bytes() + offset * scalarSize(type)))) {
        const gdcm::TransferSyntax& syntax = image.GetTransferSyntax();
        throw InputError(slice.path, "TransferSyntaxUID",
                         std::string("cannot decode the pixels in transfer syntax ") + syntax.GetString() + " (" +
                             gdcm::TransferSyntax::GetTSString(syntax) + ")");
    }
    slope = image.GetSlope();
    intercept = image.GetIntercept();
}

ScalarType firstSliceType(const SliceHeader& slice) {
    gdcm::ImageReader reader;
    reader.SetFileName(slice.path.c_str());
    if (!reader.Read()) throw InputError(slice.path, "", "cannot read the DICOM image (truncated or corrupt)");
    ScalarType type;
    const gdcm::PixelFormat& format = reader.GetImage().GetPixelFormat();
    if (format.GetSamplesPerPixel() != 1)
        throw InputError(slice.path, "SamplesPerPixel", "colour images are not volumes");
    if (!scalarTypeOf(format, type))
        throw InputError(slice.path, "BitsAllocated", "unsupported pixel type");
    return type;
}

// Tells the guarding parent which file is being parsed (dicom_guard.cpp):
// `progress` is memory shared with it.
void reportProgress(char* progress, const std::string& file) {
    if (!progress) return;
    size_t size = std::min<size_t>(file.size(), kProgressBytes - 1);
    std::memcpy(progress, file.data(), size);
    progress[size] = '\0';
}

std::string describe(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.4g", value);
    return text;
}

}  // namespace

// Loads GDCM's data dictionary once, in the parent, so that each guarded
// child inherits it instead of building it again (a tenth of a second).
void prepareDicomParser() {
    static const bool loaded = [] {
        gdcm::Trace::SetWarning(false);
        gdcm::Trace::SetDebug(false);
        gdcm::Trace::SetError(false);
        const gdcm::Dicts& dicts = gdcm::Global::GetInstance().GetDicts();
        return dicts.GetPublicDict().GetDictEntry(gdcm::Tag(0x0010, 0x0010)).GetName() != nullptr;
    }();
    (void)loaded;
}

VolumeReadResult readDicomVolumeInProcess(const std::string& path, const VolumeReadOptions& options,
                                          const std::vector<std::string>& excluded, char* progress) {
    gdcm::Trace::SetWarning(false);  // problems are reported as InputError or warnings
    gdcm::Trace::SetDebug(false);
    gdcm::Trace::SetError(false);
    std::vector<std::string> files;
    std::error_code error;
    if (fs::is_directory(path, error)) {
        for (const auto& entry : fs::recursive_directory_iterator(path, error))
            if (entry.is_regular_file()) files.push_back(entry.path().string());
    } else {
        files.push_back(path);
    }
    std::sort(files.begin(), files.end());
    std::map<std::string, std::vector<SliceHeader>> bySeries;
    std::vector<std::string> seriesOrder;
    for (size_t i = 0; i < files.size(); ++i) {
        const std::string& file = files[i];
        if (std::find(excluded.begin(), excluded.end(), file) != excluded.end()) continue;
        reportProgress(progress, file);
        SliceHeader header;
        if (!readHeader(file, header)) continue;
        if (!bySeries.count(header.seriesUid)) seriesOrder.push_back(header.seriesUid);
        bySeries[header.seriesUid].push_back(header);
    }
    if (bySeries.empty()) throw InputError(path, "", "no DICOM image (a file with Rows, Columns and pixels) found");

    VolumeReadResult result;
    result.format = "dicom";
    // Each series' orientations, in the order of the files' names.
    std::map<std::string, std::vector<std::vector<SliceHeader>>> byOrientation;
    for (const std::string& uid : seriesOrder) {
        auto& groups = byOrientation[uid];
        for (const SliceHeader& slice : bySeries[uid]) {
            auto same = [&](const std::vector<SliceHeader>& group) {
                const SliceHeader& g = group.front();
                return g.hasOrientation == slice.hasOrientation &&
                       sameOrientation(g.row, g.column, slice.row, slice.column);
            };
            auto group = std::find_if(groups.begin(), groups.end(), same);
            if (group == groups.end()) groups.push_back({slice});
            else group->push_back(slice);
        }
        const auto& slices = bySeries[uid];
        DicomSeriesSummary summary{uid, slices.front().description, slices.front().modality, slices.size(), {}};
        for (const auto& group : groups)
            summary.orientations.push_back({group.front().hasOrientation
                                                ? orientationLabel(group.front().row, group.front().column)
                                                : "unknown",
                                            group.front().row, group.front().column, group.size()});
        result.series.push_back(summary);
    }
    // "series": a UID or an index, then "/K" for the K-th orientation.
    std::string seriesText = options.series, orientationText;
    if (size_t slash = seriesText.rfind('/'); slash != std::string::npos) {
        orientationText = seriesText.substr(slash + 1);
        seriesText = seriesText.substr(0, slash);
    }
    long chosenIndex = -1;
    if (!seriesText.empty()) {
        auto byUid = std::find(seriesOrder.begin(), seriesOrder.end(), seriesText);
        if (byUid != seriesOrder.end()) chosenIndex = byUid - seriesOrder.begin();
        else {
            char* end = nullptr;
            long index = std::strtol(seriesText.c_str(), &end, 10);
            if (*end == '\0' && index >= 0 && index < static_cast<long>(seriesOrder.size())) chosenIndex = index;
        }
        if (chosenIndex < 0) throw InputError(path, "series", "no series '" + options.series + "' here");
    } else if (seriesOrder.size() == 1) {
        chosenIndex = 0;
    } else {
        std::string list;
        for (size_t i = 0; i < result.series.size(); ++i) {
            const DicomSeriesSummary& s = result.series[i];
            list += "\n  [" + std::to_string(i) + "] " + s.uid + " (" + s.modality + ", " + s.description + ", " +
                    std::to_string(s.files) + " files" +
                    (s.orientations.size() > 1 ? ", " + std::to_string(s.orientations.size()) + " orientations" : "") +
                    ")";
        }
        throw InputError(path, "series", "the folder holds " + std::to_string(seriesOrder.size()) +
                                             " series; choose one by UID or index with \"series\":" + list);
    }
    const auto& groups = byOrientation[seriesOrder[chosenIndex]];
    const DicomSeriesSummary& chosenSeries = result.series[chosenIndex];
    size_t chosenOrientation = 0;
    if (!orientationText.empty()) {
        char* end = nullptr;
        long k = std::strtol(orientationText.c_str(), &end, 10);
        if (*end != '\0' || k < 0 || k >= static_cast<long>(groups.size()))
            throw InputError(path, "series", "no orientation '" + orientationText + "' in series " +
                                                 std::to_string(chosenIndex) + " (it holds " +
                                                 std::to_string(groups.size()) + ", from 0)");
        chosenOrientation = static_cast<size_t>(k);
    } else if (groups.size() > 1) {
        std::string list;
        for (size_t k = 0; k < groups.size(); ++k)
            list += "\n  \"" + std::to_string(chosenIndex) + "/" + std::to_string(k) + "\" (" +
                    describeOrientation(chosenSeries.orientations[k]) + ")";
        throw InputError(path, "series", "series " + std::to_string(chosenIndex) + " (" + chosenSeries.description +
                                             ") holds slices in " + std::to_string(groups.size()) +
                                             " orientations, which are never stacked into one volume; choose one "
                                             "with \"series\":" + list);
    }
    std::vector<SliceHeader> slices = groups[chosenOrientation];
    Volume& volume = result.volume;

    // A Siemens mosaic tiles a whole volume into one image: refused, not read as one slice.
    for (const SliceHeader& s : slices) {
        if (s.imagesInMosaic > 0)
            throw InputError(s.path, "NumberOfImagesInMosaic (0019,100A)",
                             "a Siemens mosaic: " + std::to_string(s.imagesInMosaic) + " images tiled in one " +
                                 std::to_string(s.columns) + "x" + std::to_string(s.rows) +
                                 " frame; Dovetail does not split mosaics (convert the series to NIfTI first, "
                                 "e.g. with dcm2niix)");
        if (("\\" + s.imageType + "\\").find("\\MOSAIC\\") != std::string::npos)
            throw InputError(s.path, "ImageType",
                             "a Siemens mosaic (ImageType " + s.imageType + "): several images tiled in one " +
                                 std::to_string(s.columns) + "x" + std::to_string(s.rows) +
                                 " frame; Dovetail does not split mosaics (convert the series to NIfTI first, "
                                 "e.g. with dcm2niix)");
    }

    // Slices of another size than the most common one are left out.
    std::map<std::pair<int, int>, int> sizes;
    for (const SliceHeader& s : slices) ++sizes[{s.rows, s.columns}];
    auto common = std::max_element(sizes.begin(), sizes.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    size_t before = slices.size();
    slices.erase(std::remove_if(slices.begin(), slices.end(),
                                [&](const SliceHeader& s) { return std::make_pair(s.rows, s.columns) != common; }),
                 slices.end());
    if (slices.size() != before)
        result.warnings.push_back(std::to_string(before - slices.size()) + " slices of a different size than " +
                                  std::to_string(common.first) + "x" + std::to_string(common.second) + " were left out");

    const SliceHeader& first = slices.front();
    glm::dvec3 normal = glm::cross(first.row, first.column);
    bool positioned = std::all_of(slices.begin(), slices.end(), [](const SliceHeader& s) { return s.hasPosition; });
    if (slices.size() > 1) {
        if (positioned) {
            for (SliceHeader& s : slices) s.along = glm::dot(s.position, normal);
            std::stable_sort(slices.begin(), slices.end(), [](auto& a, auto& b) { return a.along < b.along; });
        } else {
            std::stable_sort(slices.begin(), slices.end(), [](auto& a, auto& b) { return a.instance < b.instance; });
            result.warnings.push_back("slices without ImagePositionPatient: sorted by InstanceNumber, 1 mm apart");
        }
    }
    // Two files at one position: the first is kept.
    if (positioned && slices.size() > 1) {
        size_t count = slices.size();
        slices.erase(std::unique(slices.begin(), slices.end(),
                                 [](auto& a, auto& b) { return std::abs(a.along - b.along) < 1e-4; }),
                     slices.end());
        if (slices.size() != count)
            result.warnings.push_back(std::to_string(count - slices.size()) + " slices repeat a position and were left out");
    }

    // The slice step: a least-squares fit of the positions against the slice
    // indices, each slice's index counted from the median gap so that missing
    // slices do not bend the fit.
    glm::dvec3 step = normal * (first.sliceThickness > 0 ? first.sliceThickness : 1.0);
    glm::dvec3 origin = first.hasPosition ? slices.front().position : glm::dvec3(0.0);
    if (slices.size() > 1 && positioned) {
        std::vector<double> gaps;
        for (size_t i = 1; i < slices.size(); ++i) gaps.push_back(slices[i].along - slices[i - 1].along);
        std::vector<double> sorted = gaps;
        std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
        double median = sorted[sorted.size() / 2];
        double low = *std::min_element(gaps.begin(), gaps.end()), high = *std::max_element(gaps.begin(), gaps.end());
        std::vector<glm::dvec3> positions{slices.front().position};
        std::vector<double> indices{0.0};
        for (size_t i = 0; i < gaps.size(); ++i) {
            if (gaps[i] > 1.5 * median)
                result.warnings.push_back("missing slices: a gap of " + describe(gaps[i]) + " mm after slice " +
                                          std::to_string(i) + " (about " + std::to_string(std::lround(gaps[i] / median) - 1) +
                                          " missing); the volume assumes even spacing, so slices beyond it sit too near");
            positions.push_back(slices[i + 1].position);
            indices.push_back(indices.back() + std::max(1.0, std::round(gaps[i] / median)));
        }
        SliceGrid grid = fitSliceGrid(positions, indices);
        step = grid.step;
        origin = grid.origin;
        result.sliceGridDeviation = grid.deviation;
        if (high - low > 0.01 * median + 1e-3 && high <= 1.5 * median)
            result.warnings.push_back("non-uniform slice spacing (" + describe(low) + " to " + describe(high) +
                                      " mm): the least-squares step of " + describe(glm::length(step)) +
                                      " mm is used; the farthest slice lies " + describe(grid.deviation) +
                                      " mm off its grid");
        // A step off the normal: a tilted gantry shears the grid.
        double tilt = glm::degrees(std::acos(std::min(1.0, std::abs(glm::dot(glm::normalize(step), normal)))));
        if (tilt > 0.1)
            result.warnings.push_back("gantry tilt of " + describe(tilt) +
                                      " degrees: the affine follows the slice positions (sheared), so the volume is not resampled");
    }
    if (!first.hasOrientation) result.warnings.push_back("no ImageOrientationPatient: axial orientation assumed");

    int depth = first.frames > 1 && slices.size() == 1 ? first.frames : static_cast<int>(slices.size());
    glm::dvec3 dims(first.columns, first.rows, depth);
    checkDimensions(path, "Rows/Columns", dims);
    volume.dims = glm::ivec3(dims);
    size_t perSlice = static_cast<size_t>(first.columns) * first.rows;
    ScalarType type = firstSliceType(first);
    volume.voxels.allocate(type, perSlice * depth);
    double slope = 1.0, intercept = 0.0;
    if (depth == static_cast<int>(slices.size())) {
        for (size_t i = 0; i < slices.size(); ++i) {
            reportProgress(progress, slices[i].path);
            double s, b;
            decodePixels(slices[i], type, perSlice, volume.voxels, i * perSlice, s, b);
            if (i == 0) {
                slope = s;
                intercept = b;
            } else if (s != slope || b != intercept) {
                throw InputError(slices[i].path, "RescaleSlope", "rescale differs from slice to slice (not supported)");
            }
        }
    } else {
        decodePixels(first, type, perSlice * depth, volume.voxels, 0, slope, intercept);
    }
    // Index (column i, row j, slice k) to patient coordinates: the first slice's
    // place on the fitted grid (its IPP, for one slice) is the centre of voxel 0.
    // PixelSpacing is the spacing between rows, then between columns.
    glm::dmat4 affine(1.0);
    affine[0] = glm::dvec4(first.row * first.pixelSpacing[1], 0.0);
    affine[1] = glm::dvec4(first.column * first.pixelSpacing[0], 0.0);
    affine[2] = glm::dvec4(step, 0.0);
    affine[3] = glm::dvec4(origin, 1.0);
    volume.indexToLocal = affine;
    applyRescale(volume, slope, intercept);
    volume.modality = first.modality;
    volume.windowCenter = first.windowCenter;
    volume.windowWidth = first.windowWidth;
    volume.name = first.description;
    return result;
}

}  // namespace dovetail

