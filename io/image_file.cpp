#include "io/image_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>

#include "io/input_error.h"
#include "io/whole_file.h"

namespace dovetail {
namespace {

std::string lowerExtension(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return extension;
}

std::string pfmBytes(const Image& image) {
    // A negative scale marks little-endian data; PFM rows run bottom to top.
    std::string bytes = "PF\n" + std::to_string(image.width) + " " + std::to_string(image.height) + "\n-1.0\n";
    std::vector<float> row(static_cast<size_t>(image.width) * 3);
    for (int y = image.height - 1; y >= 0; --y) {
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) row[3 * x + c] = image.at(x, y)[c];
        bytes.append(reinterpret_cast<const char*>(row.data()), row.size() * sizeof(float));
    }
    return bytes;
}

std::string pngBytes(const Image& image, const std::string& path) {
    cv::Mat mat(image.height, image.width, CV_8UC3);
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const glm::vec4& p = image.at(x, y);
            cv::Vec3b& out = mat.at<cv::Vec3b>(y, x);
            for (int c = 0; c < 3; ++c)  // OpenCV stores BGR
                out[2 - c] = static_cast<uint8_t>(std::lround(std::clamp(p[c], 0.0f, 1.0f) * 255.0f));
        }
    std::vector<uchar> encoded;
    bool ok = false;
    try {
        ok = cv::imencode(".png", mat, encoded);
    } catch (const cv::Exception&) {
        ok = false;
    }
    if (!ok) throw InputError(path, "", "cannot encode the image");
    return std::string(encoded.begin(), encoded.end());
}

Image readPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path, "", "cannot open the image");
    std::string magic;
    int width = 0, height = 0;
    double scale = 0;
    in >> magic >> width >> height >> scale;
    in.get();
    if (!in || (magic != "PF" && magic != "Pf")) throw InputError(path, "header", "not a PFM file");
    if (width <= 0 || height <= 0 || width > 65536 || height > 65536)
        throw InputError(path, "header", "absurd image size");
    int channels = magic == "PF" ? 3 : 1;
    bool littleEndian = scale < 0;
    Image image(width, height);
    std::vector<float> row(static_cast<size_t>(width) * channels);
    for (int y = height - 1; y >= 0; --y) {
        in.read(reinterpret_cast<char*>(row.data()), row.size() * sizeof(float));
        if (!in) throw InputError(path, "pixels", "truncated PFM file");
        for (int x = 0; x < width; ++x) {
            glm::vec4 p(0, 0, 0, 1);
            for (int c = 0; c < 3; ++c) {
                float v = row[x * channels + (channels == 3 ? c : 0)];
                if (!littleEndian) {
                    uint32_t bits;
                    std::memcpy(&bits, &v, 4);
                    bits = __builtin_bswap32(bits);
                    std::memcpy(&v, &bits, 4);
                }
                p[c] = v;
            }
            image.at(x, y) = p;
        }
    }
    return image;
}

}  // namespace

void writeImage(const Image& image, const std::string& path) {
    std::string extension = lowerExtension(path);
    if (extension != ".png" && extension != ".pfm")
        throw InputError(path, "", "unsupported image format '" + extension + "' (expected .png or .pfm)");
    writeWholeFile(path, extension == ".pfm" ? pfmBytes(image) : pngBytes(image, path), "image");
}

Image readImage(const std::string& path) {
    std::string extension = lowerExtension(path);
    if (extension == ".pfm") return readPfm(path);
    cv::Mat mat = cv::imread(path, cv::IMREAD_COLOR);
    if (mat.empty()) throw InputError(path, "", "cannot read the image");
    Image image(mat.cols, mat.rows);
    for (int y = 0; y < mat.rows; ++y)
        for (int x = 0; x < mat.cols; ++x) {
            cv::Vec3b p = mat.at<cv::Vec3b>(y, x);
            image.at(x, y) = glm::vec4(p[2] / 255.0f, p[1] / 255.0f, p[0] / 255.0f, 1.0f);
        }
    return image;
}

}  // namespace dovetail
