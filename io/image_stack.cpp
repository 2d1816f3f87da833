// An image stack through OpenCV: a folder of PNG, TIFF or JPEG slices in
// natural name order (slice2 before slice10), or one multi-page TIFF. 8 and 16
// bit grey; the spacing comes from the scene (the images carry none).
#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "io/input_error.h"
#include "io/volume_file.h"

namespace dovetail {
namespace fs = std::filesystem;
namespace {

// Natural order: runs of digits compare as numbers.
bool naturalLess(const std::string& a, const std::string& b) {
    size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
            size_t i2 = i, j2 = j;
            while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
            while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
            std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
            na.erase(0, std::min(na.find_first_not_of('0'), na.size() - 1));
            nb.erase(0, std::min(nb.find_first_not_of('0'), nb.size() - 1));
            if (na.size() != nb.size()) return na.size() < nb.size();
            if (na != nb) return na < nb;
            i = i2;
            j = j2;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

bool isImageName(const fs::path& p) {
    std::string e = p.extension().string();
    std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
    return e == ".png" || e == ".tif" || e == ".tiff" || e == ".jpg" || e == ".jpeg";
}

}  // namespace

VolumeReadResult readImageStack(const std::string& path, const VolumeReadOptions& options) {
    VolumeReadResult result;
    result.format = "image stack";
    std::vector<cv::Mat> slices;
    std::vector<std::string> names;
    auto load = [&](const std::string& file, std::vector<cv::Mat>& into) {
        try {
            if (!cv::imreadmulti(file, into, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR) || into.empty())
                throw InputError(file, "", "cannot read the image (truncated or not an image)");
        } catch (const cv::Exception&) {
            throw InputError(file, "", "cannot read the image (truncated or not an image)");
        }
    };
    std::error_code error;
    if (fs::is_directory(path, error)) {
        std::vector<std::string> files;
        for (const auto& entry : fs::directory_iterator(path, error))
            if (entry.is_regular_file() && isImageName(entry.path())) files.push_back(entry.path().filename().string());
        std::sort(files.begin(), files.end(), naturalLess);
        if (files.empty()) throw InputError(path, "", "no DICOM files and no PNG, TIFF or JPEG images in the folder");
        for (const std::string& name : files) {
            std::vector<cv::Mat> pages;
            load((fs::path(path) / name).string(), pages);
            for (cv::Mat& page : pages) {
                slices.push_back(page);
                names.push_back(name);
            }
        }
    } else {
        load(path, slices);
        names.assign(slices.size(), fs::path(path).filename().string());
    }
    int depth = slices.front().depth();
    if (depth != CV_8U && depth != CV_16U)
        throw InputError(names.front(), "bit depth", "only 8 and 16 bit images make a stack");
    bool converted = false;
    for (size_t i = 0; i < slices.size(); ++i) {
        if (slices[i].channels() != 1) {
            cv::Mat grey;
            cv::cvtColor(slices[i], grey, slices[i].channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
            slices[i] = grey;
            converted = true;
        }
        if (slices[i].size() != slices.front().size() || slices[i].depth() != depth)
            throw InputError((fs::path(path) / names[i]).string(), "size",
                             "differs from the first slice (" + std::to_string(slices.front().cols) + "x" +
                                 std::to_string(slices.front().rows) + ", " + (depth == CV_8U ? "8" : "16") + " bit)");
    }
    if (converted) result.warnings.push_back("colour images were converted to grey");
    Volume& volume = result.volume;
    glm::dvec3 dims(slices.front().cols, slices.front().rows, slices.size());
    checkDimensions(path, "size", dims);
    volume.dims = glm::ivec3(dims);
    ScalarType type = depth == CV_8U ? ScalarType::UInt8 : ScalarType::UInt16;
    size_t perSlice = static_cast<size_t>(volume.dims.x) * volume.dims.y, width = scalarSize(type);
    volume.voxels.allocate(type, perSlice * slices.size());
    for (size_t k = 0; k < slices.size(); ++k)
        for (int y = 0; y < volume.dims.y; ++y)
            std::memcpy(volume.voxels.bytes() + (k * perSlice + static_cast<size_t>(y) * volume.dims.x) * width,
                        slices[k].ptr(y), volume.dims.x * width);
    if (!options.spacing) result.warnings.push_back("an image stack carries no spacing: 1 mm assumed (set \"spacing\")");
    volume.indexToLocal = indexToLocalFromSpacing(options.spacing.value_or(glm::dvec3(1.0)));
    return result;
}

}  // namespace dovetail
