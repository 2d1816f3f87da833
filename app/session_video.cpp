#include "app/session_video.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <opencv2/videoio.hpp>

#include "io/input_error.h"

namespace dovetail {

namespace fs = std::filesystem;

SessionVideo::SessionVideo(const std::string& path, double framesPerSecond, int width, int height)
    : path_(path), width_(width), height_(height), writer_(std::make_unique<cv::VideoWriter>()) {
    fs::path target(path);
    // The extension stays last: the writer picks the container by it.
    temporary_ = (target.parent_path() / ("." + target.stem().string() + ".partial" + target.extension().string())).string();
    bool opened = false;
    try {
        opened = writer_->open(temporary_, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), framesPerSecond,
                               cv::Size(width, height), true);
    } catch (const cv::Exception&) {
        opened = false;
    }
    if (!opened) throw InputError(path, "", "cannot open a video writer (OpenCV, fourcc mp4v) for this file");
}

SessionVideo::~SessionVideo() {
    if (writer_) {
        writer_->release();
        std::error_code ignored;
        fs::remove(temporary_, ignored);
    }
}

void SessionVideo::add(const Image& frame) {
    if (frame.width != width_ || frame.height != height_)
        throw InputError(path_, "", "a frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                        " in a video of " + std::to_string(width_) + "x" + std::to_string(height_) +
                                        " (the session changes the image size: give --width and --height)");
    cv::Mat mat(frame.height, frame.width, CV_8UC3);
    // Rounded as the PNG frames are (io/image_file.cpp), BGR for OpenCV.
    for (int y = 0; y < frame.height; ++y)
        for (int x = 0; x < frame.width; ++x) {
            const glm::vec4& p = frame.at(x, y);
            cv::Vec3b& out = mat.at<cv::Vec3b>(y, x);
            for (int c = 0; c < 3; ++c) out[2 - c] = static_cast<uint8_t>(std::lround(std::clamp(p[c], 0.0f, 1.0f) * 255.0f));
        }
    writer_->write(mat);
}

void SessionVideo::finish() {
    writer_->release();
    writer_.reset();
    std::error_code error;
    fs::rename(temporary_, path_, error);
    if (error) {
        fs::remove(temporary_, error);
        throw InputError(path_, "", "cannot move the finished video into place");
    }
}

int videoFrameCount(const std::string& path) {
    cv::VideoCapture capture(path);
    if (!capture.isOpened()) return -1;
    int frames = 0;
    cv::Mat frame;
    while (capture.read(frame)) ++frames;
    return frames;
}

}  // namespace dovetail
